#!/usr/bin/env bash
# Plots columns of a hydromech CSV into a PNG with gnuplot (Debian's gnuplot-nox).
#   scripts/plot_csv.sh IN.csv OUT.png "title" [--x COLUMN] [--scale COLUMN=FACTOR]... [--ylabel TEXT]
#                       [--logx] [--multi] COLUMN...
# COLUMNs are header names; --scale multiplies one (e.g. p_brake=1e-5 for bar);
# --multi draws each column in its own panel, stacked; COLUMN+COLUMN shares a panel.
set -euo pipefail
in=$1 out=$2 title=$3
shift 3
x=time ylabel="" logx=0 multi=0
declare -A scale=()
cols=()
while [ $# -gt 0 ]; do
  case $1 in
    --x) x=$2; shift 2 ;;
    --scale) scale[${2%%=*}]=${2#*=}; shift 2 ;;
    --ylabel) ylabel=$2; shift 2 ;;
    --logx) logx=1; shift ;;
    --multi) multi=1; shift ;;
    *) cols+=("$1"); shift ;;
  esac
done
header=$(head -1 "$in" | sed 's/ \[[^],]*\]//g')  # names without their "[unit]"
index_of() {
  local i=1
  IFS=, read -ra names <<<"$header"
  for n in "${names[@]}"; do
    [ "$n" = "$1" ] && { echo $i; return; }
    i=$((i + 1))
  done
  echo "plot_csv: no column '$1' in $in (columns: $header)" >&2
  exit 2
}
xi=$(index_of "$x")
xf=${scale[$x]:-1}
xlabel=$x
[ "$xf" != 1 ] && xlabel="$x x $xf"
n=${#cols[@]}
height=$((multi == 1 ? 260 * n + 80 : 600))
{
  echo "set terminal pngcairo size 1000,$height font 'sans,10' noenhanced"
  echo "set output '$out'"
  echo "set datafile separator ','"
  echo "set grid"
  echo "set key left top"
  [ $logx = 1 ] && echo "set logscale x"
  if [ $multi = 1 ]; then
    echo "set multiplot layout $n,1 title '$title'"
  else
    echo "set title '$title'"
    [ -n "$ylabel" ] && echo "set ylabel '$ylabel'"
  fi
  echo "set xlabel '$xlabel'"
  plots=()
  for group in "${cols[@]}"; do
    panel=()
    IFS=+ read -ra members <<<"$group"
    for c in "${members[@]}"; do
      ci=$(index_of "$c")
      f=${scale[$c]:-1}
      label=$c
      [ "$f" != 1 ] && label="$c x $f"
      panel+=("'$in' every ::1 using (\$$xi*$xf):(\$$ci*$f) with lines lw 1.5 title '$label'")
    done
    if [ $multi = 1 ]; then (IFS=,; echo "plot ${panel[*]}"); else plots+=("${panel[@]}"); fi
  done
  if [ $multi = 1 ]; then
    echo "unset multiplot"
  else
    (IFS=,; echo "plot ${plots[*]}")
  fi
} | gnuplot
