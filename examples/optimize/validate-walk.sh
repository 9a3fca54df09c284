#!/usr/bin/env bash
# Validates a walk controller file against the shipped one on what a push
# study cannot see while it searches: at the shipped step (2 kHz, exact
# solver), on every engine named,
#  1. push-bisect: per direction the largest torso push survived at all four
#     stride phases; the 8 directions of RESULTS.md, and 8 held-out ones
#     between them (offset by 22.5°); the figure is the smallest over them;
#  2. speed tracking: the walk-speed family, the COM's mean speed over
#     40–60 s when asked for 0.5, 1.0 and 1.3 m/s (the scenario test's window).
#
#   bash examples/optimize/validate-walk.sh CANDIDATE.json OUT.md [BUILD_DIR]
#
# Knobs (environment): BASE (the shipped walk.json), ENGINES (ode,bullet),
# SEED (302), JOBS (2), BASE_FROM (the OUT.md.d of an earlier run with the same
# base, engines, seed and build: its base push records are taken instead of rerun).
# The records stay beside OUT.md in OUT.md.d/.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
[ $# -ge 2 ] || { echo "usage: $0 CANDIDATE.json OUT.md [BUILD_DIR]" >&2; exit 2; }
candidate=$(realpath "$1")
out=$(realpath -m "$2")
build=$(realpath -m "${3:-$root/build}")
base=$(realpath "${BASE:-$root/libsoccerbiped/data/controllers/walk.json}")
engines=${ENGINES:-ode,bullet}
seed=${SEED:-302}
jobs=${JOBS:-2}
evaluate=$build/examples/soccerbiped-eval
for p in "$evaluate"; do [ -x "$p" ] || { echo "$0: $p not built" >&2; exit 2; }; done
for f in "$candidate" "$base"; do [ -r "$f" ] || { echo "$0: $f: cannot read the walk file" >&2; exit 2; }; done
work=$out.d
rm -rf "$work"
mkdir -p "$work"

# The held-out directions: the built-in ranges with the first direction turned by 22.5°.
jq '."push-bisect".first_direction_deg = 22.5' "$root/examples/eval/ranges.json" > "$work/ranges-offset.json"

runs=(base candidate)
if [ -n "${BASE_FROM:-}" ]; then
  cp "$BASE_FROM"/base-bisect*.jsonl "$work"/
  runs=(candidate)
fi
for who in base candidate; do
  file=$base; [ $who = candidate ] && file=$candidate
  if [[ " ${runs[*]} " == *" $who "* ]]; then
    "$evaluate" run --family push-bisect --trials 8 --backend "$engines" --seed "$seed" --jobs "$jobs" \
      --walk-controller "$file" --out "$work/$who-bisect.jsonl" >/dev/null
    "$evaluate" run --family push-bisect --trials 8 --backend "$engines" --seed "$seed" --jobs "$jobs" \
      --walk-controller "$file" --ranges "$work/ranges-offset.json" --out "$work/$who-bisect-offset.jsonl" >/dev/null
  fi
  "$evaluate" run --family walk-speed --trials 3 --backend "$engines" --seed "$seed" --jobs "$jobs" \
    --walk-controller "$file" --out "$work/$who-speed.jsonl" >/dev/null
done

python3 - "$work" "$out" "$engines" "$seed" "$candidate" "$base" <<'PY'
import json, sys
work, out, engines, seed, candidate, base = sys.argv[1:7]
engines = engines.split(",")

def bisect(who, engine):
    thresholds = {}
    for part in ("bisect", "bisect-offset"):
        for line in open(f"{work}/{who}-{part}.jsonl"):
            r = json.loads(line)
            if r["backend"] == engine:
                thresholds[r["params"]["direction_deg"]] = r["metrics"]["survived_force"]
    return thresholds

def speed(who, engine, v):
    for line in open(f"{work}/{who}-speed.jsonl"):
        r = json.loads(line)
        if r["backend"] == engine and r["params"]["speed"] == v:
            return None if r["fell"] else r["metrics"]["speed"]
    raise SystemExit(f"{who} on {engine}: no walk-speed record at {v} m/s")

lines = [f"Push-bisect and speed tracking at 2 kHz, seed {seed}: the shipped walk (`{base}`) against `{candidate}`.", "",
         "| engine | walk | smallest survived [N], 8 directions | 8 held-out directions | all 16 | weakest direction [deg] | "
         "speed at 0.5 / 1.0 / 1.3 m/s (error) |", "|---|---|---|---|---|---|---|"]
for engine in engines:
    smallest, smallest8 = {}, {}
    for who in ("base", "candidate"):
        t = bisect(who, engine)
        if any(v is None for v in t.values()):
            raise SystemExit(f"{who} on {engine}: a direction without a survived push")
        main = {d: v for d, v in t.items() if abs(d / 45.0 - round(d / 45.0)) < 1e-6}
        held = {d: v for d, v in t.items() if d not in main}
        weakest = min(t, key=t.get)
        smallest[who] = min(t.values())
        smallest8[who] = min(main.values())
        cells = []
        for v in (0.5, 1.0, 1.3):
            s = speed(who, engine, v)
            cells.append("fell" if s is None else f"{s:.3f} ({100 * (s - v) / v:+.1f}%)")
        lines.append(f"| {engine} | {who} | {min(main.values()):.0f} | {min(held.values()):.0f} | {smallest[who]:.0f} | "
                     f"{weakest:.1f} | {' / '.join(cells)} |")
    change = lambda m: f"{100 * (m['candidate'] / m['base'] - 1):+.1f}%"
    lines.append(f"| {engine} | change | {change(smallest8)} | | {change(smallest)} | | |")
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
