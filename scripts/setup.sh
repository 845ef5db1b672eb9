#!/usr/bin/env bash
# Installs the Debian 12 packages hydromech needs (only those missing) and
# configures + builds it in ./build (all targets, or the targets given: setup.sh hydromech). Safe to run again: it does nothing that is done.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config libsundials-dev libsuitesparse-dev libeigen3-dev nlohmann-json3-dev
          libgtest-dev libbenchmark-dev gnuplot-nox libhdf5-dev libmatio-dev pybind11-dev python3-dev
          python3-numpy python3-h5py python3-jsonschema libopenmpi-dev openmpi-bin libceres-dev libgoogle-perftools-dev
          openssh-client)  # mpirun looks for an rsh agent even on one machine
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
# Targets given (scripts/run-main.sh: hydromech): only those; else everything (tests, benchmarks).
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j"$jobs" "${targets[@]}"
