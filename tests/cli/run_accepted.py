#!/usr/bin/env python3
"""The programs on the data files the loader fuzzer accepted: a file a loader
lets through must not make a program crash on any engine either (an accepted
1e-300 kg pelvis once made ODE abort). Runs the fuzz harness to keep accepted
mutations of every kind of file, then each program that reads such a file on
each engine for a short run. Each must end in 0, 1 or 2 (never 3, a signal, a
sanitizer's or std::terminate's message) within the timeout.

  run_accepted.py --harness PATH --seed 5 --per-target 10 --backends ode,bullet \\
      walk=PATH kick=PATH dribble=PATH eval=PATH [view=PATH]

Exit status: 0 every run passed, 1 one did not (each is printed).
"""
import argparse
import os
import subprocess
import sys
import tempfile

from program_run import failure_of

SHORT = ["--duration", "0.3"]


def commands(target, path, programs, backend):
    """The runs that read a `target` file at `path`."""
    on = ["--backend", backend]
    if target == "character":
        return [[programs["walk"], *on, *SHORT, "--character", path],
                [programs["walk"], *on, *SHORT, "--contact", "penalty", "--character", path],
                [programs["kick"], *on, *SHORT, "--character", path]]
    if target == "walk":
        return [[programs["walk"], *on, *SHORT, "--controller", path],
                [programs["dribble"], *on, *SHORT, "--walk-controller", path]]
    if target == "walk-capture-point":
        return [[programs["walk"], *on, *SHORT, "--balance", "capture-point", "--controller", path]]
    if target == "skill":
        return [[programs["kick"], *on, *SHORT, "--controller", path],
                [programs["dribble"], *on, *SHORT, "--controller", path]]
    if target == "fel":
        return [[programs["walk"], *on, *SHORT, "--fel", "on", "--fel-load", path]]
    if target == "ranges":
        return [[programs["eval"], "run", "--family", "kick", "--trials", "1", "--jobs", "1", "--backend", backend,
                 "--duration", "0.3", "--ranges", path]]
    if target == "trial-record":
        return [[programs["eval"], "merge", path]] if backend == "ode" else []
    if target == "trace" and "view" in programs:
        return [[programs["view"], "--replay", path, "--screenshot", "0.05", os.path.join(os.path.dirname(path), "replay.png")]]
    return []


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--harness", required=True, help="soccerbiped_fuzz_loaders")
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--inputs", type=int, default=4000, help="fuzz inputs to pick the accepted ones from")
    parser.add_argument("--per-target", type=int, default=10)
    parser.add_argument("--backends", default="ode,bullet")
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("programs", nargs="+", help="NAME=PATH for walk, kick, dribble, eval (and view)")
    args = parser.parse_args()
    programs = dict(spec.split("=", 1) for spec in args.programs)
    work = tempfile.mkdtemp(prefix="sb-accepted-")
    subprocess.run([args.harness, "--inputs", str(args.inputs), "--seed", str(args.seed), "--keep-accepted", work,
                    "--keep-per-target", str(args.per_target)], check=True, capture_output=True)
    runs, failures = 0, []
    for name in sorted(os.listdir(work)):
        target = name.split("--")[0]
        for backend in args.backends.split(","):
            for command in commands(target, os.path.join(work, name), programs, backend):
                runs += 1
                why = failure_of(command, args.timeout, work)
                if why:
                    failures.append((command, why))
    for command, why in failures:
        print("FAIL", " ".join(command), "->", why, file=sys.stderr)
    print(f"{runs} runs on {len(os.listdir(work))} accepted files (seed {args.seed}): {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
