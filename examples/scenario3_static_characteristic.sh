#!/usr/bin/env bash
# Scenario 3 (figs. 3.43b-c, 4.2): static characteristic x_piston(p_brake), pressure
# ramped 0 -> 145 bar -> 0 in 120 s with a pressure source in place of the valve,
# without and with disc-spring edge friction (DIN 2092, wR); reports the release
# pressure pr (the lining leaves the disc on the way up) and the application
# pressure pa (it touches again on the way down).
#   examples/scenario3_static_characteristic.sh [OUTDIR] [WR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
wr=${2:-0.04}
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
for case in "nofriction 0" "friction $wr"; do
  set -- $case
  name=scenario3_static_$1
  $hm run examples/static_characteristic.json -o "$out/$name.csv" --set wR="$2" --quiet
  pr=$(scripts/csv_metrics.sh value-when "$out/$name.csv" p_brake F_clamp below 1 0)
  pa=$(scripts/csv_metrics.sh value-when "$out/$name.csv" p_brake F_clamp above 1 60)
  printf '%s (wR = %s): release pressure pr = %.2f bar, application pressure pa = %.2f bar\n' \
    "$1" "$2" "$(echo "$pr" | awk '{print $1*1e-5}')" "$(echo "$pa" | awk '{print $1*1e-5}')"
done
paste -d, "$out/scenario3_static_nofriction.csv" <(cut -d, -f2,3 "$out/scenario3_static_friction.csv" |
  sed '1s/.*/p_friction,x_friction/') > "$out/scenario3_static_both.csv"
$hm plot "$out/scenario3_static_both.csv" -o "$out/scenario3_static_characteristic.png" \
  --title "Static characteristic without and with disc-spring friction" --x p_brake:bar --y x_piston:mm+x_friction:mm
echo "wrote $out/scenario3_static_*.csv and $out/scenario3_static_characteristic.png"
