#!/usr/bin/env bash
# Regenerates examples/eval/RESULTS-throughput.md: in one run, on one machine,
#  1. the batch throughput of the same trials on local workers (--jobs 2) and
#     as a Slurm array job on 2 CPUs (a local one-node cluster this script
#     starts and stops; needs root and Debian's slurmctld slurmd slurm-client munge);
#  2. every family's success rate and real-time factor at 2 kHz and at 1 kHz
#     (--dt 0.0005 and 0.001) on ODE and Bullet, and at 1 kHz with the cheaper
#     solver settings (--solver iterative --solver-iterations 20: ODE's QuickStep,
#     Bullet at 20 iterations instead of 50).
#
#   bash examples/eval/make-throughput.sh [BUILD_DIR]     (default: build)
#
# Knobs (environment): SEED (1), ENGINES (ode,bullet), SLURM_TRIALS (16, of the
# kick family; 0 skips part 1), and per family a trial count: WALK_PUSH (20),
# PUSH_BISECT (4 directions), FOOTSTEPS (10), KICK (20), KICK_LONG (10),
# KICK_AIM (20), KICK_DISTANCE (20), DRIBBLE (10), MOVING_BALL (10).
# The trial records stay in BUILD_DIR/throughput-results/.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(realpath -m "${1:-$root/build}")
seed=${SEED:-1}
engines=${ENGINES:-ode,bullet}
slurm_trials=${SLURM_TRIALS:-16}
results=$root/examples/eval/RESULTS-throughput.md
evaluate=$build/examples/soccerbiped-eval
work=$build/throughput-results
rm -rf "$work"
mkdir -p "$work"
[ -x "$evaluate" ] || { echo "$0: $evaluate not built" >&2; exit 2; }

now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
commit=$(git -C "$root" rev-parse --short=12 HEAD 2>/dev/null || echo unknown)

# ---- 1. local workers against Slurm, the same trials -------------------------
launcher_rows=()
if [ "$slurm_trials" -gt 0 ]; then
  cluster=$work/slurm-cluster
  bash "$root/examples/eval/slurm/local-cluster.sh" start "$cluster" >/dev/null
  trap 'bash "$root/examples/eval/slurm/local-cluster.sh" stop "$cluster"' EXIT
  export SLURM_CONF=$cluster/slurm.conf
  args=(run --family kick --trials "$slurm_trials" --backend "$engines" --seed "$seed")
  t0=$(now)
  "$evaluate" "${args[@]}" --jobs 2 --out "$work/launcher-local.jsonl" >/dev/null 2>&1
  local_s=$(seconds "$t0" "$(now)")
  t0=$(now)
  "$evaluate" "${args[@]}" --launcher slurm --slurm-dir "$work/slurm-job" --out "$work/launcher-slurm.jsonl" >/dev/null 2>&1
  slurm_s=$(seconds "$t0" "$(now)")
  n=$(wc -l < "$work/launcher-local.jsonl")
  same=$(python3 - "$work" <<'PY'
import re, sys
untimed = lambda p: re.sub(r'"(wall_time|real_time_factor)":[-+0-9.eE]+,?', '', open(p).read())
print("identical" if untimed(sys.argv[1] + "/launcher-local.jsonl") == untimed(sys.argv[1] + "/launcher-slurm.jsonl") else "DIFFERENT")
PY
)
  launcher_rows+=("| local, --jobs 2 | $n | $local_s | $(awk -v n="$n" -v s="$local_s" 'BEGIN { printf "%.2f", n / s }') | – |")
  launcher_rows+=("| Slurm, $slurm_trials array tasks × 1 CPU on a 2-CPU node | $n | $slurm_s | $(awk -v n="$n" -v s="$slurm_s" 'BEGIN { printf "%.2f", n / s }') | $same |")
fi

# ---- 2. every family at 2 kHz and 1 kHz --------------------------------------
families=("walk-push ${WALK_PUSH:-20}" "push-bisect ${PUSH_BISECT:-4}" "footsteps ${FOOTSTEPS:-10}" "kick ${KICK:-20}"
          "kick-long ${KICK_LONG:-10}" "kick-aim ${KICK_AIM:-20}" "kick-distance ${KICK_DISTANCE:-20}"
          "dribble ${DRIBBLE:-10}" "moving-ball ${MOVING_BALL:-10}")
for f in "${families[@]}"; do
  set -- $f
  for config in "2k --dt 0.0005" "1k --dt 0.001" "1k-cheap --dt 0.001 --solver iterative --solver-iterations 20"; do
    set -- $f $config
    "$evaluate" run --family "$1" --trials "$2" --backend "$engines" --seed "$seed" --jobs 2 "${@:4}" \
      --out "$work/$1-$3.jsonl" >/dev/null 2>&1
  done
done

python3 - "$work" "$results" "$commit" "$seed" "$engines" "${launcher_rows[@]+"${launcher_rows[@]}"}" <<'PY'
import json, statistics, sys, glob, os, platform, datetime
work, results, commit, seed, engines = sys.argv[1:6]
launcher_rows = sys.argv[6:]
engines = engines.split(",")
order = ["walk-push", "push-bisect", "footsteps", "kick", "kick-long", "kick-aim", "kick-distance", "dribble", "moving-ball"]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.machine())
out = ["# Throughput: launchers, and every family at 2 kHz and 1 kHz", "",
       f"Measured {datetime.date.today()} at commit {commit} on {os.cpu_count()} cores ({cpu}), seed {seed}, "
       "by `bash examples/eval/make-throughput.sh`. The real-time factor is simulated over wall time of one trial "
       "on one core (its median over the family's trials); success rates carry no interval here (small samples: "
       "RESULTS.md has the full families).", ""]
if launcher_rows:
    out += ["## Local workers against Slurm (the kick family, the same trials)", "",
            "| launcher | trials | wall [s] | trials/s | records |", "|---|---|---|---|---|", *launcher_rows, "",
            "Slurm's cost over local workers is its start-up per array task (~0.5 s here) and the squeue polling; "
            "the records are those of the local run.", ""]
configs = ("2k", "1k", "1k-cheap")
out += ["## Every family at 2 kHz, 1 kHz, and 1 kHz with the cheaper solvers", "",
        "The cheaper solvers: `--solver iterative --solver-iterations 20` (ODE's QuickStep instead of its "
        "direct solver; Bullet at 20 iterations instead of 50). `footsteps` runs the default walk, SIMBICON, "
        "whose steps miss the 3 cm bar by design (RESULTS.md); it is here for its speed.", "",
        "| family | engine | trials | success 2 kHz / 1 kHz / 1 kHz cheap | falls | real-time 2 kHz / 1 kHz / 1 kHz cheap |",
        "|---|---|---|---|---|---|"]
rate = lambda rs: f"{sum(r['success'] for r in rs)}/{len(rs)}"
falls = lambda rs: str(sum(r["fell"] for r in rs))
rtf = lambda rs: f"{statistics.median(r['sim_time'] / r['wall_time'] for r in rs if r['wall_time'] > 0):.1f}×"
for fam in order:
    runs = {}
    for c in configs:
        path = f"{work}/{fam}-{c}.jsonl"
        runs[c] = [json.loads(l) for l in open(path)] if os.path.exists(path) else []
    for e in engines:
        mine = [[r for r in runs[c] if r["backend"] == e] for c in configs]
        if not all(mine):
            continue
        out.append(f"| {fam} | {e} | {len(mine[0])} | {' / '.join(map(rate, mine))} | {' / '.join(map(falls, mine))} "
                   f"| {' / '.join(map(rtf, mine))} |")
open(results, "w").write("\n".join(out) + "\n")
print("\n".join(out))
PY
