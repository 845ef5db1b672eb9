#!/usr/bin/env bash
# Scenario 1 of the reduced brake system (figs. 4.1b/4.4): open-loop current steps.
# From applied (u = 0: spool at u0 = -0.02, 21.9 bar), release past the rear stop
# (u = +0.05 from 1 s), hold, re-apply (u = -0.15 from 12 s), back to u = 0 at 16 s.
#   examples/scenario1_open_loop_steps.sh [OUTDIR]  -> OUTDIR/scenario1_open_loop_steps.{csv,png}
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mkdir -p "$out"
hm=${HYDROMECH:-build/bin/hydromech}
name=scenario1_open_loop_steps
$hm run netlists/reduced_brake_system.json -o "$out/$name.csv" --stats-json "$out/$name.stats.json"
$hm plot "$out/$name.csv" -o "$out/$name.png" --title "Reduced brake system, open-loop steps" \
  --y u --y p_brake:bar --y x_piston:mm --y F_clamp:kN
echo "wrote $out/$name.csv and $out/$name.png"
