#!/usr/bin/env bash
# The sweep's parallel speed-up and per-run cost (issue 13, docs/performance.md "Sweeps"),
# side by side in one go on this machine:
#   1. the same 64-run Latin hypercube of the reduced brake system (scenario 1, 8 s) with
#      1 thread, 2 threads and 2 MPI ranks (1 thread each);
#   2. the per-run cost in the sweep against the same runs as single `hydromech run`
#      processes (the shell loop a sweep replaces), with the same --set values.
#   bash benchmarks/sweep_speedup.sh [BUILD_DIR]     (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
hm=$build/bin/hydromech
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/spec.json" <<JSON
{"name": "speedup", "netlist": "$PWD/netlists/reduced_brake_system.json", "simulation": {"t_end": "8 s"},
 "parameters": {"PS": {"uniform": ["135 bar", "155 bar"]}, "R": {"uniform": ["0 %", "3 %"]}},
 "sampling": {"method": "latin-hypercube", "runs": 64, "seed": 1},
 "metrics": {"p_max": {"kind": "max", "of": "p_brake", "unit": "bar"}}}
JSON
seconds() { local s; s=$(date +%s.%N); "$@" >/dev/null 2>&1; awk -v a="$s" -v b="$(date +%s.%N)" 'BEGIN { print b - a }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { print a / b }'; }
t1=$(seconds "$hm" sweep "$work/spec.json" -o "$work/a.h5" -q -j 1 --restart)
t2=$(seconds "$hm" sweep "$work/spec.json" -o "$work/b.h5" -q -j 2 --restart)
tm="n/a"
if command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  tm=$(seconds mpirun -n 2 --oversubscribe "$hm" sweep "$work/spec.json" -o "$work/c.h5" -q --restart)
fi
# The same runs one process each, with the sweep's own --set values (from its table).
loop() {
  tail -n +2 "$work/a.csv" | while IFS=, read -r _ _ _ _ _ ps r _; do
    "$hm" run netlists/reduced_brake_system.json -o "$work/one.csv" -q --t-end 8 --set "PS=$ps bar" --set "R=$r %"
  done
}
tl=$(seconds loop)
printf "64 runs of the reduced brake system (8 s each), %s cores, load %s\n" "$(nproc)" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf "  sweep, 1 thread      %7.2f s   1.00x\n" "$t1"
printf "  sweep, 2 threads     %7.2f s   %.2fx\n" "$t2" "$(ratio "$t1" "$t2")"
if [ "$tm" != "n/a" ]; then
  printf "  sweep, 2 MPI ranks   %7.2f s   %.2fx\n" "$tm" "$(ratio "$t1" "$tm")"
fi
printf "  64 x hydromech run   %7.2f s   per run: sweep %.3f s, single run %.3f s (%.2fx)\n" "$tl" \
  "$(ratio "$t1" 64)" "$(ratio "$tl" 64)" "$(ratio "$tl" "$t1")"
