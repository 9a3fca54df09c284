"""One run of a program as the CLI fuzzers judge it: it must end in exit 0, 1
or 2 within the timeout, with no signal, sanitizer or std::terminate text."""
import re
import subprocess

BAD_OUTPUT = re.compile(r"terminate called|Sanitizer|runtime error:|Segmentation|Aborted|core dumped")


def failure_of(command, timeout, cwd):
    """Why the run failed, or None when it passed."""
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout, cwd=cwd, errors="replace")
    except subprocess.TimeoutExpired:
        return f"no exit within {timeout} s"
    if done.returncode not in (0, 1, 2) or BAD_OUTPUT.search(done.stderr):
        return f"exit {done.returncode}: {done.stderr.strip()[-300:]}"
    return None
