#!/usr/bin/env bash
# The reduced brake system with 25 m of 20 mm pipe (hydraulic.ModalLine, 8 modes) between
# the servo valve and the stand (examples/brake_with_line.json), at the working point
# u = 0.02 (spool centred, p_brake = PS/2 = 72.5 bar):
#   - Bode u -> p_brake with the line, without it (netlists/reduced_brake_system.json as is),
#     and with the line replaced by its volume (V0 + A L): the line acts as a pure volume at
#     low frequency and adds its resonances above (the first near 16 Hz);
#   - the response of p_brake to a step of u by 0.01 at t = 1 s, with and without the line.
#   examples/brake_with_line.sh [OUTDIR]  -> OUTDIR/brake_with_line_{bode,step}.png and the CSVs
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
base=netlists/reduced_brake_system.json
line=examples/brake_with_line.json
work='u.points=[[0,0.02]]'
step='u.points=[[0,0.02],[1,0.03]]'
# The line's volume: pi/4 (20 mm)^2 25 m = 7.854 L, added to V0 = 4.44 L.
v_equiv=12.294L
range=(--f-min 0.001 --f-max 200 --points 800)

$hm freqresp $line --input u.y --output p_brake "${range[@]}" -o "$out/bode_with_line.csv"
$hm freqresp $base --set "$work" --input u.y --output p_brake "${range[@]}" -o "$out/bode_without_line.csv"
$hm freqresp $base --set "$work" --set V0=$v_equiv --input u.y --output p_brake "${range[@]}" \
  -o "$out/bode_line_as_volume.csv"
$hm linearize $line --input u.y --output p_brake -o "$out/brake_with_line_linear.json"

$hm run $line -o "$out/step_with_line.csv" --quiet
$hm run $base --set "$step" --t-end 10 -o "$out/step_without_line.csv" --quiet

gnuplot <<GP
set terminal pngcairo size 1100,850 font 'sans,10' noenhanced
set output '$out/brake_with_line_bode.png'
set datafile separator ','
set grid
set logscale x
set key left bottom
set multiplot layout 2,1 title 'Reduced brake system, u -> p_brake at u = 0.02 (p = 72.5 bar): 25 m, 20 mm line (ModalLine, N = 8, QP)'
set ylabel 'magnitude [dB re 1 Pa per unit of u.y]'
plot '$out/bode_with_line.csv' every ::1 using 1:3 with lines lw 2 title 'with the line', \
     '$out/bode_without_line.csv' every ::1 using 1:3 with lines lw 1.5 dt 2 title 'without the line (V0 = 4.44 L)', \
     '$out/bode_line_as_volume.csv' every ::1 using 1:3 with lines lw 2 dt 3 title 'line as a volume (V0 + A L = 12.29 L)'
set ylabel 'phase [deg]'
set xlabel 'f [Hz]'
plot '$out/bode_with_line.csv' every ::1 using 1:4 with lines lw 2 title 'with the line', \
     '$out/bode_without_line.csv' every ::1 using 1:4 with lines lw 1.5 dt 2 title 'without the line', \
     '$out/bode_line_as_volume.csv' every ::1 using 1:4 with lines lw 2 dt 3 title 'line as a volume'
unset multiplot
GP

gnuplot <<GP
set terminal pngcairo size 1100,850 font 'sans,10' noenhanced
set output '$out/brake_with_line_step.png'
set datafile separator ','
set grid
set key right bottom
set multiplot layout 2,1 title 'Reduced brake system: step of u from 0.02 to 0.03 at t = 1 s'
set ylabel 'p [bar]'
plot '$out/step_with_line.csv' every ::1 using 1:(\$3*1e-5) with lines lw 2 title 'p_brake, with the line', \
     '$out/step_without_line.csv' every ::1 using 1:(\$3*1e-5) with lines lw 1.5 dt 2 title 'p_brake, without the line'
set xrange [0.95:1.6]
set xlabel 't [s]'
set ylabel 'p [bar] (first 0.6 s after the step)'
set key right top
plot '$out/step_with_line.csv' every ::1 using 1:(\$3*1e-5) with lines lw 2 title 'p_brake (stand end)', \
     '$out/step_with_line.csv' every ::1 using 1:(\$4*1e-5) with lines lw 1.5 title 'p_valve (valve end of the line)', \
     '$out/step_without_line.csv' every ::1 using 1:(\$3*1e-5) with lines lw 1.5 dt 2 title 'p_brake, without the line'
unset multiplot
GP
echo "wrote $out/brake_with_line_bode.png, $out/brake_with_line_step.png and the CSVs in $out"
