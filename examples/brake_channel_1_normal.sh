#!/usr/bin/env bash
# Brake channel, scenario 1: normal closed-loop operation with the pump and the accumulator
# as the supply (netlists/brake_channel.json): set point 20 -> 125 (release) -> 60 -> 125 bar.
# Reports the supply pressure at rest and its dip while the servo valve releases the brake.
#   examples/brake_channel_1_normal.sh [OUTDIR] [--set NAME=VALUE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
shift $(($# > 0 ? 1 : 0))
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
name=${NAME:-brake_channel_1_normal}
csv=$out/$name.csv
$hm run netlists/brake_channel.json -o "$csv" --quiet "$@"
bar() { awk "BEGIN{printf \"%.1f\", $1*1e-5}"; }
rest=$(scripts/csv_metrics.sh at "$csv" p_supply 0.9)
# Lowest supply pressure and largest servo flow during the first release (1..4 s).
read -r pmin tmin qmax < <(awk -F, 'NR==1 { for (i = 1; i <= NF; i++) { sub(/ \[.*\]$/, "", $i); c[$i] = i }; next }
  $1 >= 1 && $1 <= 4 { if (m == "" || $c["p_supply"] < m) { m = $c["p_supply"]; t = $1 }
                       if ($c["q_servo"] > q) q = $c["q_servo"] }
  END { print m, t, q }' "$csv")
echo "supply at rest $(bar "$rest") bar; release at 1 s: supply dips to $(bar "$pmin") bar at ${tmin} s" \
  "(servo valve flow up to $(awk "BEGIN{printf \"%.1f\", $qmax*60000}") l/min, pump 12 l/min)"
$hm plot "$csv" -o "$out/$name.png" --title "Brake channel, normal operation" \
  --y p_brake:bar --y p_supply:bar --y x_piston:mm --y u --y q_servo:L/min --y q_pump:L/min
echo "wrote $csv and $out/$name.png"
