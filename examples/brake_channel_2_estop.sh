#!/usr/bin/env bash
# Brake channel, scenario 2: emergency stop (unregulated braking) from the released state
# (examples/brake_channel_estop.json, t0 = t_estop = 5 s). Reports the initial application
# time from t0 until the linings touch the disc (clamping force > 1 N) and until 90 % of
# the final clamping force, and the final clamping force and brake pressure.
#   examples/brake_channel_2_estop.sh [OUTDIR] [--set NAME=VALUE ...]
# Scenario 3 (no prime application) is this script with --set prime=0.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
shift $(($# > 0 ? 1 : 0))
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
name=${NAME:-brake_channel_2_estop}
title=${TITLE:-"Brake channel, emergency stop with prime application"}
csv=$out/$name.csv
t0=5
$hm run "${NETLIST:-examples/brake_channel_estop.json}" -o "$csv" --quiet "$@"
final=$(scripts/csv_metrics.sh at "$csv" F_clamp 10.9)
p_final=$(scripts/csv_metrics.sh at "$csv" p_brake 10.9)
t_touch=$(scripts/csv_metrics.sh when "$csv" F_clamp above 1 "$t0")
t_90=$(scripts/csv_metrics.sh when "$csv" F_clamp above "$(awk "BEGIN{print 0.9*$final}")" "$t0")
awk -v a="$t_touch" -v b="$t_90" -v t0="$t0" -v f="$final" -v p="$p_final" 'BEGIN {
  printf "linings touch the disc %.0f ms after t0; 90 %% of the final clamping force after %.0f ms\n", (a - t0) * 1e3, (b - t0) * 1e3
  printf "final clamping force %.1f kN (all 8 caliper halves), brake pressure %.2f bar\n", f * 1e-3, p * 1e-5 }'
$hm plot "$csv" -o "$out/$name.png" --title "$title" --y p_brake:bar --y p_supply:bar --y x_piston:mm \
  --y F_clamp:kN --y q_9:L/min --y q_10:L/min --y q_8:L/min --y s_17
# The first second after t0, where the application happens.
awk -F, -v t0="$t0" 'NR == 1 || ($1 >= t0 - 0.05 && $1 <= t0 + 0.8)' "$csv" >"$out/${name}_zoom.csv"
$hm plot "$out/${name}_zoom.csv" -o "$out/${name}_zoom.png" --title "$title, t0 = $t0 s" --y p_brake:bar \
  --y x_piston:mm --y F_clamp:kN --y q_9:L/min --y q_10:L/min --y s_14 --y s_17
echo "wrote $csv, $out/$name.png and $out/${name}_zoom.png"
