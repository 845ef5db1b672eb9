#!/usr/bin/env bash
# Scenarios of the whole plant (netlists/plant/, docs/plant.md): each runs hydromech report,
# which prints the brake engineer's figures with their limits and writes OUTDIR/<name>.csv,
# <name>.png (unit-labelled panels), <name>.report.md and <name>.report.json.
#   examples/mine_hoist.sh SCENARIO [OUTDIR] [--set NAME=VALUE ...]
# SCENARIO:
#   lowering              emergency stop lowering the loaded skip at 12 m/s, deceleration control at 1.5 m/s^2
#   hoisting              the same while hoisting it
#   lowering_rigid        the lowering stop with rigid ropes (plant.RigidHoist)
#   channel_applied       channel 1's CCU fails: its brake applies fully at the stop, the others regulate
#   channel_not_applying  channel 1 fails to apply (stays released), the other three regulate; the pump
#                         keeps running (with it coasting down the run fails: docs/plant.md, known problems)
#   unregulated           deceleration control off: relief valve 9's level after the prime application
#   holding_2x, holding_3x                 static holding at standstill with 2x / 3x the payload
#   holding_2x_one_lost, holding_3x_one_lost  the same with channel 1's brakes lost (mu1 = 0: no torque)
#   pipes_40m             the lowering stop with 40 m of 20 mm pipe to each stand
# Extra --set arguments pass through; HYDROMECH=... selects the binary.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:?usage: examples/mine_hoist.sh SCENARIO [OUTDIR] [--set NAME=VALUE ...]}
out=${2:-out}
shift $(($# > 1 ? 2 : 1))
hm=${HYDROMECH:-build/bin/hydromech}
plant=netlists/plant/mine_hoist.json
holding=netlists/plant/mine_hoist_holding.json
case $scenario in
  lowering) args=("$plant") ;;
  hoisting) args=("$plant" --set dir=-1) ;;
  lowering_rigid) args=(netlists/plant/mine_hoist_rigid.json) ;;
  channel_applied) args=("$plant" --set ccu1.stuck_applied=1) ;;
  channel_not_applying) args=("$plant" --set ccu1.stuck_released=1 --set pump_stop=0) ;;
  unregulated) args=("$plant" --set decel=0 --t-end 16s) ;;
  holding_2x) args=("$holding" --set k_payload=2) ;;
  holding_3x) args=("$holding" --set k_payload=3) ;;
  holding_2x_one_lost) args=("$holding" --set k_payload=2 --set mu1=0) ;;
  holding_3x_one_lost) args=("$holding" --set k_payload=3 --set mu1=0) ;;
  pipes_40m) args=("$plant" --set L_pipe=40m) ;;
  *) echo "examples/mine_hoist.sh: unknown scenario '$scenario' (see the list at the top of the script)" >&2; exit 2 ;;
esac
mkdir -p "$out"
name=mine_hoist_$scenario
$hm report "${args[@]}" -o "$out/$name.csv" --quiet "$@"
echo "wrote $out/$name.csv, $out/$name.png, $out/$name.report.md, $out/$name.report.json"
