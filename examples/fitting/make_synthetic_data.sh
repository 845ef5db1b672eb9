#!/usr/bin/env bash
# The "measurements" of the fitting examples (docs/fitting.md): the netlists simulated at
# known parameter values (the thesis's tables 4.1-4.6; each spec's "truth"), sampled like a
# data logger (10 ms; 100 ms for the static characteristic) with Gaussian noise of the
# columns' sigma, seeded, so that the files in data/ are reproducible. The simulations run at
# rtol = atol = 1e-10: a measurement is the plant's exact response plus noise, not a run with the
# tolerance error of the fits' own simulations (which would be a model error the fit cannot see).
#   examples/fitting/make_synthetic_data.sh [SEED]   -> examples/fitting/data/*.csv
set -euo pipefail
cd "$(dirname "$0")/../.."
hm=${HYDROMECH:-build/bin/hydromech}
exact="--rtol 1e-10 --atol 1e-10"
seed=${1:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
data=examples/fitting/data
reduced=netlists/reduced_brake_system.json
# Scenario-1-like open-loop current steps: a large release and re-application, and small
# steps around the applied state (where the entrained air shows).
$hm run $reduced -q $exact --t-end 10 --output-interval 10ms --output p_brake:bar,x_piston:mm \
  --set 'u.points=[[0,0],[1,0.05],[6,-0.15],[8,0]]' -o "$tmp/steps.csv"
$hm run $reduced -q $exact --t-end 10 --output-interval 10ms --output p_brake:bar,x_piston:mm \
  --set 'u.points=[[0,0],[1,0.025],[3,-0.03],[5,0.01],[7,-0.01],[9,0]]' -o "$tmp/small_steps.csv"
$hm run $reduced -q $exact --t-end 10 --output-interval 10ms --output p_brake:bar,x_piston:mm \
  --set 'u.points=[[0,0],[0.5,0.03],[2,-0.02],[4,0.015],[6,-0.04],[7,0.005],[9,-0.01]]' -o "$tmp/small_steps_b.csv"
# The static characteristic (scenario 3) with disc-spring edge friction: a 30 s ramp to 145 bar and back.
$hm run examples/static_characteristic.json -q $exact --t-end 60 --output-interval 100ms --output p_brake:bar,x_piston:mm \
  --set wR=0.04 --set T_ramp=30s -o "$tmp/static.csv"
/usr/bin/python3 - "$tmp" "$data" "$seed" <<'PY'
import sys
import numpy as np
tmp, data, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
sigma = {"p_brake": 0.1, "x_piston": 0.01}  # bar, mm: a pressure transducer and an LVDT
for k, name in enumerate(["steps", "small_steps", "static", "small_steps_b"]):
    rng = np.random.default_rng(seed * 100 + k)
    lines = open(f"{tmp}/{name}.csv").read().splitlines()
    header = lines[0].split(",")
    out = [lines[0]]
    for line in lines[1:]:
        v = [float(x) for x in line.split(",")]
        noisy = [v[0]] + [x + rng.normal(0.0, sigma[h.split(" [")[0]]) for x, h in zip(v[1:], header[1:])]
        out.append(",".join("%.10g" % x for x in noisy))
    open(f"{data}/{name}.csv", "w").write("\n".join(out) + "\n")
PY
echo "wrote $data/steps.csv, $data/small_steps.csv, $data/small_steps_b.csv, $data/static.csv (seed $seed)"
