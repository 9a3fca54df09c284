#!/usr/bin/env bash
# Regenerates the golden reports on purpose and prints what changed.
# Usage: tests/golden/regenerate.sh [BUILD_DIR] [NAME_PATTERN]
# (BUILD_DIR defaults to build/; NAME_PATTERN, a grep -E pattern, picks scenarios).
# Commit the result on its own, saying why the behaviour changed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
pattern=${2:-.}
compare="$build/tests/golden/soccerbiped_golden_compare"
[ -x "$compare" ] || { echo "regenerate: build the tests first ($compare missing)" >&2; exit 2; }
backends=()
for b in ode bullet mujoco; do
  "$build/examples/soccerbiped-walk" --backend "$b" --duration 0.001 >/dev/null 2>&1 && backends+=("$b")
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
changed=0
cd "$root"
while read -r name program args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  [[ "$name" =~ $pattern ]] || continue
  for b in "${backends[@]}"; do
    golden="$root/tests/golden/reports/$b/$name.json"
    mkdir -p "$(dirname "$golden")"
    # shellcheck disable=SC2086  # the arguments are split on purpose
    "$build/examples/soccerbiped-$program" $args --backend "$b" --report "$tmp/r.json" 2>/dev/null || [ $? -eq 1 ]
    if [ -f "$golden" ]; then
      if ! "$compare" "$golden" "$tmp/r.json" >"$tmp/diff"; then
        changed=$((changed + 1))
        echo "== $b $name"
        head -n 20 "$tmp/diff"
      fi
    else
      echo "== $b $name: new"
      changed=$((changed + 1))
    fi
    cp "$tmp/r.json" "$golden"
  done
done < "$root/tests/golden/scenarios.txt"
echo "regenerate: $changed report(s) changed"
