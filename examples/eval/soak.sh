#!/usr/bin/env bash
# The soak: 1,000 randomised trials across every evaluation family on every
# built engine (500 per engine with both), then `soccerbiped-eval check` over
# all of them. Passes (exit 0) only when every batch ran to its end (no trial
# crashed), no trial's physics blew up and no record holds a NaN or infinite
# number. Prints the soundness table and each family's success table.
#
#   bash examples/eval/soak.sh [BUILD_DIR] [OUT_DIR]   (defaults: build, BUILD_DIR/soak)
#
# Knobs (environment): SEED (2026), JOBS (nproc), BACKEND (all).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(realpath -m "${1:-$root/build}")
out=$(realpath -m "${2:-$build/soak}")
seed=${SEED:-2026}
jobs=${JOBS:-$(nproc)}
backend=${BACKEND:-all}
evaluate=$build/examples/soccerbiped-eval
[[ -x $evaluate ]] || { echo "soak.sh: $evaluate not built" >&2; exit 2; }
mkdir -p "$out"
rm -f "$out"/*.jsonl

# family, trials per engine, extra options. 500 per engine in all.
plan=(
  "walk-push 122"
  "push-bisect 4"
  "footsteps 16"
  "footsteps-width 10"
  "footsteps-turn 10"
  "footsteps-fresh 18 --balance capture-point"
  "kick 100"
  "kick-long 30"
  "kick-aim 30"
  "kick-distance 40"
  "dribble 80"
  "moving-ball 40"
)

crashed=0
start=$(date +%s)
for entry in "${plan[@]}"; do
  read -r family trials extra <<<"$entry"
  # shellcheck disable=SC2086  # $extra is a word list on purpose
  if ! "$evaluate" run --family "$family" --trials "$trials" --backend "$backend" --seed "$seed" \
      --jobs "$jobs" --out "$out/$family.jsonl" $extra >"$out/$family.md" 2>"$out/$family.log"; then
    echo "soak.sh: $family: the batch did not finish (see $out/$family.log):" >&2
    tail -n 3 "$out/$family.log" >&2
    crashed=$((crashed + 1))
  fi
  echo "soak.sh: $family done ($(($(date +%s) - start)) s)" >&2
done

echo "## Soak: seed $seed, $(date -u +%F), commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, --jobs $jobs"
echo
echo "Batches that did not finish (crashes): $crashed; wall time $(($(date +%s) - start)) s."
echo
status=0
"$evaluate" check "$out"/*.jsonl || status=1
echo
cat "$out"/*.md
[[ $crashed -eq 0 ]] || status=1
exit $status
