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
scripts/plot_csv.sh "$csv" "$out/$name.png" \
  "$title: p_brake, p_supply [bar], x_piston [mm], F_clamp [kN], q_9, q_10, q_8 [l/min], s_17" --multi \
  --scale p_brake=1e-5 --scale p_supply=1e-5 --scale x_piston=1e3 --scale F_clamp=1e-3 \
  --scale q_9=60000 --scale q_10=60000 --scale q_8=60000 p_brake p_supply x_piston F_clamp q_9 q_10 q_8 s_17
# The first second after t0, where the application happens.
awk -F, -v t0="$t0" 'NR == 1 || ($1 >= t0 - 0.05 && $1 <= t0 + 0.8)' "$csv" >"$out/${name}_zoom.csv"
scripts/plot_csv.sh "$out/${name}_zoom.csv" "$out/${name}_zoom.png" \
  "$title, t0 = $t0 s: p_brake [bar], x_piston [mm], F_clamp [kN], q_9, q_10 [l/min], s_14, s_17" --multi \
  --scale p_brake=1e-5 --scale x_piston=1e3 --scale F_clamp=1e-3 --scale q_9=60000 --scale q_10=60000 \
  p_brake x_piston F_clamp q_9 q_10 s_14 s_17
echo "wrote $csv, $out/$name.png and $out/${name}_zoom.png"
