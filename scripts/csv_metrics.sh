#!/usr/bin/env bash
# Figures read off a hydromech CSV (columns by header name), linear interpolation
# between output times:
#   csv_metrics.sh at CSV COL TIME                      value of COL at TIME
#   csv_metrics.sh when CSV COL above|below LEVEL [T0]  first time >= T0 where COL crosses LEVEL
#   csv_metrics.sh value-when CSV OUT COL above|below LEVEL [T0]   OUT at that crossing
#   csv_metrics.sh phase CSV U Y FREQ_HZ T0             phase lag [deg] of Y behind U at FREQ
#                                                       (Fourier projection over whole periods from T0)
#   csv_metrics.sh step CSV Y T0 T1 Y_FROM Y_TO         rise time 10-90 % [s], overshoot [%] of a
#                                                       set-point step at T0 (window T0..T1)
set -euo pipefail
cmd=$1 csv=$2
shift 2
col() {
  head -1 "$csv" | sed 's/ \[[^],]*\]//g' | tr ',' '\n' | grep -nx -- "$1" | cut -d: -f1 | grep . ||
    { echo "csv_metrics: no column '$1' in $csv" >&2; exit 2; }
}
case $cmd in
  at)
    c=$(col "$1")
    awk -F, -v c="$c" -v T="$2" 'NR>1 { if ($1 >= T) { if (NR>2 && $1>T) v=pv+(T-pt)/($1-pt)*($c-pv); else v=$c; print v; exit } pt=$1; pv=$c }' "$csv" ;;
  when|value-when)
    if [ "$cmd" = when ]; then o=1; c=$(col "$1"); dir=$2 level=$3 t0=${4:-0}
    else o=$(col "$1"); c=$(col "$2"); dir=$3 level=$4 t0=${5:-0}; fi
    awk -F, -v c="$c" -v o="$o" -v d="$dir" -v L="$level" -v T0="$t0" '
      NR>1 && $1 >= T0 {
        s = (d == "above") ? ($c - L) : (L - $c)
        if (have && ps < 0 && s >= 0) { w = -ps / (s - ps); print po + w * ($o - po); found=1; exit }
        if (!have && s >= 0) { print $o; found=1; exit }
        have=1; ps=s; po=$o
      }
      END { if (!found) { print "nan"; exit 1 } }' "$csv" ;;
  phase)
    u=$(col "$1"); y=$(col "$2")
    awk -F, -v u="$u" -v y="$y" -v f="$3" -v T0="$4" '
      NR>1 { t[n]=$1; U[n]=$u; Y[n]=$y; n++ }
      END {
        pi = atan2(0, -1); T = 1 / f
        periods = int((t[n-1] - T0) / T + 1e-9); T1 = T0 + periods * T
        for (i = 1; i < n; i++) {
          if (t[i] <= T0 || t[i-1] >= T1) continue
          dt = t[i] - t[i-1]; w = 2 * pi * f
          uc += U[i] * cos(w * t[i]) * dt; us += U[i] * sin(w * t[i]) * dt
          yc += Y[i] * cos(w * t[i]) * dt; ys += Y[i] * sin(w * t[i]) * dt
        }
        lag = (atan2(uc, us) - atan2(yc, ys)) * 180 / pi
        while (lag < -180) lag += 360; while (lag > 180) lag -= 360
        printf "%.2f\n", lag
      }' "$csv" ;;
  step)
    y=$(col "$1")
    awk -F, -v y="$y" -v T0="$2" -v T1="$3" -v A="$4" -v B="$5" '
      NR>1 && $1 >= T0 && $1 <= T1 {
        r = ($y - A) / (B - A)
        if (!t10 && r >= 0.1) t10 = $1
        if (!t90 && r >= 0.9) t90 = $1
        if (r > peak) peak = r
      }
      END { printf "%.4f %.2f\n", t90 - t10, (peak > 1 ? (peak - 1) * 100 : 0) }' "$csv" ;;
  *) echo "csv_metrics: unknown command $cmd" >&2; exit 2 ;;
esac
