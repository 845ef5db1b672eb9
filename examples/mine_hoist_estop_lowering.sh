#!/usr/bin/env bash
# The lowering emergency stop of the mine hoist with its report (docs/plant.md):
#   examples/mine_hoist_estop_lowering.sh [OUTDIR] [--set NAME=VALUE ...]
exec "$(dirname "$0")/mine_hoist.sh" lowering "$@"
