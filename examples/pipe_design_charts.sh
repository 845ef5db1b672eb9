#!/usr/bin/env bash
# The pipe design charts (issue 13 item 4, docs/design-charts.md): for the brake channel's
# emergency stop, the time until the linings touch, until 90 % of the clamping force, and
# the line's first resonance against pipe length (5-80 m) for bores of 10-25 mm
# (examples/sweeps/pipe_design.json, 40 runs); and the worst-case envelope of the
# application time over viscosity, air and +-10 % spring force (pipe_worst_case.json, 100 runs).
#   examples/pipe_design_charts.sh [OUTDIR] [sweep options, e.g. -j 2]
#   -> OUTDIR/pipe_design.{h5,csv,png}, OUTDIR/pipe_worst_case.{h5,csv,png}
# Interrupted, it resumes: the sweeps skip the runs they have recorded.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
shift || true
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
$hm sweep examples/sweeps/pipe_design.json -o "$out/pipe_design.h5" "$@"
$hm sweep examples/sweeps/pipe_worst_case.json -o "$out/pipe_worst_case.h5" "$@"

# columns FILE NAME... -> the rows' values of the named columns (header "name [unit]"), space-separated
columns() {
  local file=$1
  shift
  awk -F, -v want="$*" 'NR == 1 {
      n = split(want, w, " ")
      for (i = 1; i <= NF; i++) { h = $i; sub(/ \[.*$/, "", h); col[h] = i }
      for (k = 1; k <= n; k++) if (!(w[k] in col)) { print "no column " w[k] > "/dev/stderr"; exit 1 }
      next }
    $5 == "pass" { line = ""; for (k = 1; k <= n; k++) line = line (k > 1 ? " " : "") ($(col[w[k]]) == "" ? "NaN" : $(col[w[k]])); print line }' "$file"
}
columns "$out/pipe_design.csv" L_pipe d_pipe t_touch t_90 f_line | sort -k2,2n -k1,1n > "$out/pipe_design.dat"
# The envelope: per length, min and max of t_90 and t_touch over the 20 runs.
columns "$out/pipe_worst_case.csv" L_pipe t_touch t_90 | awk '
  { L = $1; if (!(L in n)) { lo90[L] = hi90[L] = $3; lot[L] = hit[L] = $2 }
    n[L]++; if ($3 < lo90[L]) lo90[L] = $3; if ($3 > hi90[L]) hi90[L] = $3
    if ($2 < lot[L]) lot[L] = $2; if ($2 > hit[L]) hit[L] = $2 }
  END { for (L in n) print L, lo90[L], hi90[L], lot[L], hit[L], n[L] }' | sort -n > "$out/pipe_worst_case.dat"

gnuplot <<GP
set terminal pngcairo size 1200,420 font ",10" noenhanced
set output "$out/pipe_design.png"
set grid
set key top left
set xlabel "pipe length L_pipe [m]"
set multiplot layout 1,3 title "Emergency stop of one brake channel through a pipe: design chart"
set ylabel "t_touch [ms] (linings on the disc)"
plot for [d in "10 13 16 20 25"] "$out/pipe_design.dat" using (\$2 == d ? \$1 : 1/0):3 with linespoints pt 7 title d." mm"
set ylabel "t_90 [ms] (90 % of the clamping force)"
plot for [d in "10 13 16 20 25"] "$out/pipe_design.dat" using (\$2 == d ? \$1 : 1/0):4 with linespoints pt 7 title d." mm"
set ylabel "f_line [Hz] (first resonance, released)"
set key top right
set logscale y
plot for [d in "10 13 16 20 25"] "$out/pipe_design.dat" using (\$2 == d ? \$1 : 1/0):5 with linespoints pt 7 title d." mm"
unset multiplot
set output "$out/pipe_worst_case.png"
set terminal pngcairo size 800,500 font ",10" noenhanced
unset logscale y
set title "16 mm pipe: worst case over 25-150 cSt, 0-3 % air, +-10 % spring force (20 runs per length)"
set ylabel "time from the emergency stop [ms]"
plot "$out/pipe_worst_case.dat" using 1:2:3 with filledcurves fs transparent solid 0.3 title "t_90, range", \
     "$out/pipe_design.dat" using (\$2 == 16 ? \$1 : 1/0):4 with linespoints pt 7 title "t_90, nominal oil (46 cSt, 0.5 % air)", \
     "$out/pipe_worst_case.dat" using 1:4:5 with filledcurves fs transparent solid 0.3 title "t_touch, range", \
     "$out/pipe_design.dat" using (\$2 == 16 ? \$1 : 1/0):3 with linespoints pt 5 title "t_touch, nominal"
GP
echo "wrote $out/pipe_design.{h5,csv,png} and $out/pipe_worst_case.{h5,csv,png}"
