#!/usr/bin/env python3
"""Fuzz the programs' command-line values: every option a program lists in
--help (but those naming files) gets hostile values -- NaN, infinities,
numbers at the edges of double and of the integer types, malformed and
random strings, comma lists of the wrong length -- one option at a time, on
top of a short run. Each run must end with exit status 0, 1 or 2 (never 3,
an internal error, nor a signal, nor a sanitizer's or std::terminate's
message) within the timeout. Run under xvfb-run, the viewer renders what it
accepts; without a display it exits 1 after checking its options.

  fuzz_options.py --seed 1 --values 6 walk=PATH kick=PATH ... eval=PATH

Exit status: 0 every run passed, 1 one did not (each is printed).
"""
import argparse
import random
import re
import subprocess
import sys
import tempfile

from program_run import failure_of

# Options whose value is a file: fuzzing them tests the file system.
FILE_OPTIONS = {"--character", "--controller", "--walk-controller", "--report", "--trace", "--svg",
                "--fel-load", "--fel-save", "--out", "--ranges", "--record", "--screenshot", "--replay",
                "--trace-in", "--view-file"}
HOSTILE = ["nan", "-nan", "inf", "-inf", "1e308", "-1e308", "1e-308", "4.9e-324", "-0", "0", "1e999", "-1e999",
           "", " ", "abc", "0x1p3", "1,2", "1,,2", ",,,", "9999999999999999999999", "-1", "2147483648",
           "-2147483649", "18446744073709551616", "1e6,1e6", "nan,1", "1,nan,2,3,4", "inf,0,0,0,1",
           "1e308,1e308,1e308,1e308,1e308", "1,2,3,4,5,6,7", "-1e308,-1e308", "0,0", "1;2", "1 2", "\u00e9",
           "--", "-", "%s%n", "0.1.2"]


def options_of(command):
    """The options --help lists: (name, takes a value)."""
    out = subprocess.run(command + ["--help"], capture_output=True, text=True, timeout=60).stdout
    found = []
    for line in out.splitlines():
        m = re.match(r"\s+(?:-\w,)?(--[\w-]+)(?:\s+(\w+))?", line)
        if m and m.group(1) != "--help":
            found.append((m.group(1), m.group(2) is not None and m.group(2).isupper()))
    return found


def random_value(rng):
    kind = rng.randrange(4)
    if kind == 0:
        return rng.choice(HOSTILE)
    if kind == 1:  # a comma list of hostile numbers
        return ",".join(rng.choice(HOSTILE[:12] + ["1", "0.5", "-3"]) for _ in range(rng.randint(1, 7)))
    if kind == 2:  # printable noise
        return "".join(chr(rng.randint(33, 126)) for _ in range(rng.randint(1, 12)))
    return repr(rng.uniform(-1e6, 1e6)) if rng.randrange(2) else str(rng.randint(-2**70, 2**70))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--values", type=int, default=6, help="values tried per option")
    parser.add_argument("--timeout", type=float, default=60.0, help="per run [s]")
    parser.add_argument("programs", nargs="+", help="NAME=PATH, NAME one of walk, kick, dribble, view, eval")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    work = tempfile.mkdtemp(prefix="sb-fuzz-options-")
    # A short run of each program, so that a value that is accepted costs little.
    base = {"walk": ["--duration", "0.2"], "kick": ["--duration", "0.2"], "dribble": ["--duration", "0.2"],
            "view": ["--duration", "0.2", "--screenshot", "0.1", f"{work}/shot.png"],
            "eval": ["run", "--family", "kick", "--trials", "1", "--jobs", "1", "--duration", "0.2"]}
    runs, failures = 0, []
    for spec in args.programs:
        name, path = spec.split("=", 1)
        prefix = [path] + (["run"] if name == "eval" else [])
        for option, takes_value in options_of(prefix):
            if option in FILE_OPTIONS:
                continue
            values = [random_value(rng) for _ in range(args.values)] if takes_value else [None]
            for value in values:
                command = [path] + base[name] + ([option] if value is None else [option, value])
                runs += 1
                why = failure_of(command, args.timeout, work)
                if why:
                    failures.append((command, why))
    for command, why in failures:
        print("FAIL", " ".join(repr(c) for c in command), "->", why, file=sys.stderr)
    print(f"{runs} runs of {len(args.programs)} programs (seed {args.seed}): {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
