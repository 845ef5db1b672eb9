#!/usr/bin/env bash
# The complete 5-mass caliper half (thesis 3.4.1, fig. 3.34, netlists/library/caliper_half_full.json)
# against the simplified one (3.144, library/caliper_half.json), docs/full-caliper.md:
#  1. static characteristic, pressure ramped 20 -> 145 -> 20 bar (thesis 4.2, fig. 4.2):
#     full_caliper_static.json vs simplified_caliper_static.json
#  2. servo-valve release/apply steps (scenario 1): full_caliper_step.json vs simplified_caliper_step.json
#   examples/full_caliper.sh [OUTDIR]
# -> OUTDIR/full_caliper_{static,step}_compare.csv, full_caliper_static.png,
#    full_caliper_static_release.png (zoom 95-115 bar), full_caliper_step.png, and the
#    figures on stdout. A run that fails is reported (exit code, message) and left out;
#    the script then exits 3 after doing what it can.
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
failed=0

run() {  # run NAME: examples/NAME.json -> OUTDIR/NAME.csv
  local log="$out/$1.log" start end
  start=$(date +%s.%N)
  if $hm run "examples/$1.json" -o "$out/$1.csv" --stats-json "$out/$1.stats.json" >"$log" 2>&1; then
    end=$(date +%s.%N)
    printf '%-28s ok (%.1f s wall)\n' "$1" "$(echo "$start $end" | awk '{print $2 - $1}')"
    return 0
  fi
  local rc=$?
  printf '%-28s FAILED (exit %d): %s\n' "$1" "$rc" "$(grep -v '^$' "$log" | tail -3 | tr '\n' ' ')"
  failed=1
  rm -f "$out/$1.csv"
  return 1
}
bar() { awk '{ if ($1 == "nan") print "nan"; else printf "%.2f", $1 * 1e-5 }'; }

# 1. Static characteristic.
run simplified_caliper_static
run full_caliper_static
s=$out/simplified_caliper_static.csv f=$out/full_caliper_static.csv
if [ -f "$s" ] && [ -f "$f" ]; then
  m=$out/full_caliper_static_compare.csv
  # columns: time, p_brake, x_simplified, F_simplified, p_full, x_full, F_full, x_rod_full, x_unit, x_plate, x_yoke
  paste -d, <(cut -d, -f1-4 "$s") <(cut -d, -f2-8 "$f") | awk -F, -v OFS=, '
    NR == 1 { print "time,p_brake,x_simplified,F_simplified,p_full,x_full,F_full,x_rod_full,x_unit,x_plate,x_yoke"; next }
    { print $1, $2, $3, $4, $5, $6, $7, $6 - $9, $8, $9, $11 }' >"$m"
  prs=$(scripts/csv_metrics.sh value-when "$m" p_brake F_simplified below 1 0 | bar)
  prf=$(scripts/csv_metrics.sh value-when "$m" p_full F_full below 1 0 | bar)
  pas=$(scripts/csv_metrics.sh value-when "$m" p_brake F_simplified above 1 60 | bar)
  paf=$(scripts/csv_metrics.sh value-when "$m" p_full F_full above 1 60 | bar)
  # The hydraulic unit is pushed inward where gap e opens (its contact force F_e reaches 0).
  ptf=$(scripts/csv_metrics.sh value-when "$f" p_brake F_e below 0.5 0 | bar)
  echo "release pressure pr: simplified $prs bar, full $prf bar (application pa: $pas / $paf bar)"
  echo "full caliper: hydraulic unit pushed inward (gap e opens) from $ptf bar"
  # Up-ramp only (t <= 60 s); "below": under the pressure where the unit starts to move,
  # "between": from there to the full caliper's release, "above": beyond that.
  awk -F, -v pt="$ptf" -v prf="$prf" '
    function abs(v) { return v < 0 ? -v : v }
    function upd(k, v, p) { if (v > mx[k]) { mx[k] = v; at[k] = p } }
    NR > 1 && $1 <= 60 {
      p = $2 * 1e-5; d = abs($6 - $3); r = abs($8 - $3); dF = abs($7 - $4) / 8
      if (p < pt - 1) { upd("xb", d, p); upd("rb", r, p); upd("Fb", dF, p) }
      else if (p < prf + 1) { upd("xm", d, p); upd("rm", r, p) }
      else { upd("xa", d, p); upd("ra", r, p) }
    }
    END {
      printf "below %.1f bar: max |x_full - x_simplified| %.1f um (at %.1f bar), |x_rod - x_simplified| %.1f um (at %.1f bar), |dF_clamp| per half %.0f N (at %.1f bar)\n", pt - 1, mx["xb"] * 1e6, at["xb"], mx["rb"] * 1e6, at["rb"], mx["Fb"], at["Fb"]
      printf "%.1f-%.1f bar: max |x_full - x_simplified| %.1f um (at %.1f bar), |x_rod - x_simplified| %.1f um (at %.1f bar)\n", pt - 1, prf + 1, mx["xm"] * 1e6, at["xm"], mx["rm"] * 1e6, at["rm"]
      printf "above %.1f bar: max |x_full - x_simplified| %.1f um (at %.1f bar), |x_rod - x_simplified| %.1f um (at %.1f bar)\n", prf + 1, mx["xa"] * 1e6, at["xa"], mx["ra"] * 1e6, at["ra"]
    }' "$m"
  $hm plot "$m" -o "$out/full_caliper_static.png" \
    --title "Static characteristic 20-145-20 bar, simplified (3.144) and 5-mass caliper (fig. 3.34)" \
    --x p_brake:bar --y x_simplified:mm+x_full:mm+x_rod_full:mm
  z=$out/full_caliper_static_release.csv
  awk -F, 'NR == 1 || ($1 <= 60 && $2 >= 95e5 && $2 <= 115e5)' "$m" >"$z"
  $hm plot "$z" -o "$out/full_caliper_static_release.png" --title "Around the release pressure (up-ramp)" \
    --x p_brake:bar --y x_simplified:mm+x_full:mm+x_rod_full:mm+x_unit:mm
fi

# 2. Release/apply steps.
run simplified_caliper_step
run full_caliper_step
s=$out/simplified_caliper_step.csv f=$out/full_caliper_step.csv
if [ -f "$s" ] && [ -f "$f" ]; then
  m=$out/full_caliper_step_compare.csv
  paste -d, <(cut -d, -f1-5 "$s") <(cut -d, -f3-7 "$f") | awk -F, -v OFS=, '
    NR == 1 { print "time,u,p_simplified,x_simplified,F_simplified,p_full,x_full,F_full,x_unit,x_plate,x_rod_full"; next }
    { print $0, $7 - $10 }' >"$m"
  for c in simplified full; do
    xr=x_$c; [ $c = full ] && xr=x_rod_full  # the rod relative to the connector plate (the stop)
    lift=$(scripts/csv_metrics.sh when "$m" "F_$c" below 1 1)
    plift=$(scripts/csv_metrics.sh value-when "$m" "p_$c" "F_$c" below 1 1)
    stop=$(scripts/csv_metrics.sh when "$m" "$xr" below -1.9e-3 1)
    touch=$(scripts/csv_metrics.sh when "$m" "F_$c" above 1 12)
    fin=$(scripts/csv_metrics.sh at "$m" "F_$c" 15.9)
    f90=$(scripts/csv_metrics.sh when "$m" "F_$c" above "$(echo "$fin" | awk '{print 0.9 * $1}')" 12)
    p11=$(scripts/csv_metrics.sh at "$m" "p_$c" 11)
    p24=$(scripts/csv_metrics.sh at "$m" "p_$c" 24)
    printf '%-10s lift-off %.3f s at %.2f bar, %s < -1.9 mm %.3f s, p(11 s) %.2f bar; touch %.3f s, 90 %% of %.1f kN at %.3f s; p(24 s) %.2f bar\n' \
      "$c" "$lift" "$(echo "$plift" | awk '{print $1 * 1e-5}')" "$xr" "$stop" "$(echo "$p11" | awk '{print $1 * 1e-5}')" \
      "$touch" "$(echo "$fin" | awk '{print $1 * 1e-3}')" \
      "$f90" "$(echo "$p24" | awk '{print $1 * 1e-5}')"
  done
  $hm plot "$m" -o "$out/full_caliper_step.png" --title "Release/apply steps, simplified and 5-mass caliper" \
    --y p_simplified:bar+p_full:bar --y x_simplified:mm+x_full:mm+x_rod_full:mm --y F_simplified:kN+F_full:kN
fi
echo "wrote $out/full_caliper_*"
[ $failed = 0 ] || exit 3
