#!/usr/bin/env bash
# Fault campaign on the brake channel's emergency stop (issue 13, item 5; docs/sweeps.md):
# examples/sweeps/brake_channel_faults.json runs the stop without a fault and with each single
# fault (stuck 2/2 valves, weak and broken disc springs, seal leak, pipe burst, accumulator
# lost, controller frozen), prints each run's verdict and key figures, and draws a bar chart
# of the final clamping force and the application time per fault against their limits.
#   examples/brake_channel_faults.sh [OUTDIR] [sweep options, e.g. -j 1 --restart]
#   -> OUTDIR/brake_channel_faults.{h5,csv,png} (+ .gp, the chart's gnuplot script, and .dat, its rows)
# The sweep resumes: run again, it skips the runs it has (--restart runs them all again).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
shift $(($# > 0 ? 1 : 0))
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
name=brake_channel_faults
csv=$out/$name.csv
dat=$out/$name.dat
$hm sweep "examples/sweeps/$name.json" -o "$out/$name.h5" --quiet "$@"

# The table, the CSV's columns found by name (the header reads "F_end [kN]", ...); and the
# chart's rows: index, label with the run's verdict, F_end, t_touch (-1: never).
awk -F, -v dat="$dat" '
  function cell(name) { return (name in col) ? $col[name] : "" }
  function fmt(name, f,  x) {  # "-" for an empty cell (never crossed), "0.0" for "-0.0"
    if (cell(name) == "") return "-"
    x = sprintf(f, cell(name))
    return x ~ /^-0(\.0*)?$/ ? substr(x, 2) : x }
  function row(a, b, c, d, e, g, h, i, j) { printf "%-18s %-7s %8s %8s %8s %8s %8s %11s %11s\n", a, b, c, d, e, g, h, i, j }
  NR == 1 { for (i = 1; i <= NF; ++i) { n = $i; sub(/ \[.*/, "", n); col[n] = i }
            row("fault", "verdict", "t_touch", "t_90", "F_end", "p_hold", "p_min", "supply_min", "supply_end")
            row("", "", "[ms]", "[ms]", "[kN]", "[bar]", "[bar]", "[bar]", "[bar]")
            next }
  { f = cell("fault") == "" ? "nominal" : cell("fault")
    verdict = cell("status") == "ok" ? cell("verdict") : cell("status")
    row(f, verdict, fmt("t_touch", "%.0f"), fmt("t_90", "%.0f"), fmt("F_end", "%.1f"), fmt("p_hold", "%.1f"),
        fmt("p_min", "%.1f"), fmt("p_supply_min", "%.1f"), fmt("p_supply_end", "%.1f"))
    printf "%d,%s (%s),%s,%s\n", NR - 2, f, verdict, cell("F_end") == "" ? 0 : cell("F_end"),
           cell("t_touch") == "" ? -1 : cell("t_touch") > dat }' "$csv"

# The limits of the spec: F_req = N F0 = 302.4 kN, t_touch <= 300 ms.
f_req=302.4
t_max=300
command -v gnuplot >/dev/null || { echo "gnuplot not found: wrote $csv (no chart)"; exit 0; }
cat >"$out/$name.gp" <<EOF
set terminal pngcairo size 1000,820 font 'sans,10' noenhanced
set output '$out/$name.png'
set datafile separator ','
set multiplot layout 2,1 title "Brake channel, emergency stop at 5 s: single faults (a bar beyond its limit is red)"
set style fill solid 0.8 border -1
set boxwidth 0.7
set grid ytics
set xtics rotate by -35 left
set xrange [-0.6:*]
set rmargin 14
set bmargin 8
set key top left opaque
good = 0x2e8b57; bad = 0xcc3333
set ylabel 'final clamping force [kN]'
set yrange [0:700]
plot '$dat' using 1:3:(\$3 >= $f_req ? good : bad):xtic(2) with boxes lc rgb variable notitle, \\
     $f_req with lines lw 2 dt 2 lc rgb 'black' title 'at least F_req = N F0 = $f_req kN'
set ylabel 'linings touch after the stop [ms]'
set yrange [0:450]
plot '$dat' using 1:(\$4 < 0 ? 450 : \$4):(\$4 >= 0 && \$4 <= $t_max ? good : bad):xtic(2) with boxes lc rgb variable notitle, \\
     '' using 1:(\$4 == 0 ? 60 : 1/0):("touching\nalready") with labels notitle, \\
     $t_max with lines lw 2 dt 2 lc rgb 'black' title 'at most $t_max ms'
unset multiplot
EOF
gnuplot "$out/$name.gp"
echo "wrote $out/$name.h5, $csv and $out/$name.png"
