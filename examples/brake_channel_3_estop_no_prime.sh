#!/usr/bin/env bash
# Brake channel, scenario 3: the emergency stop of scenario 2 with the prime-application
# valve disabled (valve 17 stays closed): only relief valve 9 lets the oil out.
#   examples/brake_channel_3_estop_no_prime.sh [OUTDIR] [--set NAME=VALUE ...]
set -euo pipefail
out=${1:-out}
shift $(($# > 0 ? 1 : 0))
NAME=brake_channel_3_estop_no_prime TITLE="Brake channel, emergency stop without prime application" \
  exec "$(dirname "$0")/brake_channel_2_estop.sh" "$out" --set prime=0 "$@"
