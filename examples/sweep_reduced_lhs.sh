#!/usr/bin/env bash
# A 200-run Latin hypercube of the reduced brake system (examples/sweeps/reduced_lhs.json):
# scenario 1's release and application times, held pressure and final clamping force over
# supply pressure, air content, spring preload and viscosity; a scatter of each figure
# against the parameter that moves it most (docs/sweeps.md).
#   examples/sweep_reduced_lhs.sh [OUTDIR] -> OUTDIR/reduced_lhs.{h5,csv,png}
# Started again after an interruption, it runs only the runs not yet recorded.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
$hm sweep examples/sweeps/reduced_lhs.json -o "$out/reduced_lhs.h5"
# Columns of the summary: 6 PS [bar], 7 R [%], 8 F0 [kN], 9 nu [cSt], 10 t_release [s],
# 11 p_released [bar], 12 t_apply [s], 13 F_end [kN].
gnuplot <<GP
set terminal pngcairo size 1100,800 font ",10" noenhanced
set output "$out/reduced_lhs.png"
set datafile separator ","
set key off
set grid
set multiplot layout 2,2 title "Reduced brake system, scenario 1: 200-run Latin hypercube"
set xlabel "F0 [kN]"; set ylabel "t_release [s]"
plot "$out/reduced_lhs.csv" skip 1 using 8:10 with points pt 7 ps 0.6
set xlabel "nu [cSt]"; set ylabel "t_apply [s]"; set logscale x
plot "$out/reduced_lhs.csv" skip 1 using 9:12 with points pt 7 ps 0.6
unset logscale x
set xlabel "PS [bar]"; set ylabel "p_released [bar]"
plot "$out/reduced_lhs.csv" skip 1 using 6:11 with points pt 7 ps 0.6
set xlabel "F0 [kN]"; set ylabel "F_end [kN]"
plot "$out/reduced_lhs.csv" skip 1 using 8:13 with points pt 7 ps 0.6
unset multiplot
GP
echo "wrote $out/reduced_lhs.h5, $out/reduced_lhs.csv and $out/reduced_lhs.png"
