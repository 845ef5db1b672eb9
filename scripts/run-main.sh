#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the reduced brake
# system (thesis fig. 2.8), scenario 1 (open-loop steps), writing out/*.csv and out/*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh hydromech  # the CLI only: the test targets build with scripts/test.sh
mkdir -p out
bash examples/scenario1_open_loop_steps.sh out
