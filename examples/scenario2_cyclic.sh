#!/usr/bin/env bash
# Scenario 2 (fig. 4.3): sinusoidal, triangular and square current around a working
# point of about 65 bar; reports the phase lag of p_brake behind u at the excitation
# frequency (Fourier projection over whole periods after the start-up transient).
#   examples/scenario2_cyclic.sh [OUTDIR] [--set f_exc=1Hz ...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
shift || true
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
f=0.5
for arg in "$@"; do case $arg in f_exc=*) f=$(echo "${arg#f_exc=}" | sed 's/ *Hz$//');; esac; done
for w in sine triangle square; do
  name=scenario2_cyclic_$w
  sets=()
  for a in "$@"; do sets+=(--set "$a"); done
  $hm run examples/cyclic_$w.json -o "$out/$name.csv" --quiet "${sets[@]}"
  lag=$(scripts/csv_metrics.sh phase "$out/$name.csv" u p_brake "$f" 4)
  $hm plot "$out/$name.csv" -o "$out/$name.png" --title "Scenario 2, $w input at $f Hz: p_brake lags u by $lag deg" \
    --y u --y p_brake:bar --y q_valve:L/min
  echo "$w: phase lag of p_brake behind u at $f Hz = $lag deg  ($out/$name.csv, $out/$name.png)"
done
