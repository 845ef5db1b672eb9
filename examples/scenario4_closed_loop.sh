#!/usr/bin/env bash
# Scenario 4: closed-loop pressure control with a PI controller on p_brake;
# set point 0 -> 60 -> 100 -> 20 bar; reports rise time (10-90 %) and overshoot per step.
#   examples/scenario4_closed_loop.sh [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
name=scenario4_closed_loop
$hm run examples/closed_loop_pressure.json -o "$out/$name.csv" --quiet
for s in "1 6 0 6e6" "6 11 6e6 10e6" "11 16 10e6 2e6"; do
  set -- $s
  read -r rise over < <(scripts/csv_metrics.sh step "$out/$name.csv" p_brake "$1" "$2" "$3" "$4")
  printf 'step at %4s s, %3.0f -> %3.0f bar: rise time %s s, overshoot %s %%\n' "$1" \
    "$(awk "BEGIN{print $3*1e-5}")" "$(awk "BEGIN{print $4*1e-5}")" "$rise" "$over"
done
$hm plot "$out/$name.csv" -o "$out/$name.png" --title "Scenario 4, PI pressure control" \
  --y p_brake:bar --y u --y x_piston:mm
echo "wrote $out/$name.csv and $out/$name.png"
