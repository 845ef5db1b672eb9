#!/usr/bin/env bash
# The fitting examples (docs/fitting.md): the reduced brake system's R, x0, PA_x0, u0, V0 from
# two current-step experiments, and a brake stand's preload F0, lining modulus E0 and
# disc-spring friction wR from its static characteristic.
#   examples/fitting/fit_examples.sh [OUTDIR]
#     -> OUTDIR/identification/ and OUTDIR/static_fit/: fit.json, fit.md, fitted.json, CSV + PNG
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out}
hm=${HYDROMECH:-build/bin/hydromech}
$hm fit examples/fitting/reduced_brake_identification.json -o "$out/identification" -j 2 -q
$hm fit examples/fitting/static_characteristic_fit.json -o "$out/static_fit" -q
echo "reports: $out/identification/fit.md, $out/static_fit/fit.md"
