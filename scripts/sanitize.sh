#!/usr/bin/env bash
# Builds the libraries and the test suite with AddressSanitizer and UndefinedBehaviorSanitizer
# (clang, -O1, frame pointers kept, UBSan without recovery so every finding fails its test) in
# build-asan/ and runs ctest there. docs/fuzzing.md describes it; scripts/setup.sh installs
# the libraries, this script only adds clang if it is missing.
#
#   bash scripts/sanitize.sh                 # everything but the Robustness.* tests
#   bash scripts/sanitize.sh -R 'Units|Cli'  # extra arguments go to ctest
#
# Environment:
#   SANITIZE_BUILD_DIR   build folder (default build-asan)
#   SANITIZE_JOBS        parallel compile jobs and ctest -j (default: nproc)
#   SANITIZE_TARGETS     targets to build (default: the CLI and every test binary); the tests
#                        of binaries not built (ctest's <binary>_NOT_BUILT) are skipped
#   SANITIZE_EXCLUDE     ctest -E regex (default '^Robustness\.': the seeded random variations
#                        run thousands of simulations, ~10x slower under ASan; the stress
#                        program and the normal test run cover them)
#   SANITIZE_NICE        prefix for the build and the tests (e.g. "nice -n 19")
#   SANITIZE_FUZZ_SECONDS  when set (e.g. 60): the same build also gets -DHYDROMECH_FUZZ=ON (one
#                        set of instrumented objects for the tests and the harnesses), and after
#                        the tests the loader harness runs that long from fuzz/corpus, the
#                        expression and unit harnesses a sixth of it each (docs/fuzzing.md)
#   CXX, CC              compilers (default clang++-14 / clang-14, else clang++ / clang)
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${SANITIZE_BUILD_DIR:-build-asan}
jobs=${SANITIZE_JOBS:-$(nproc 2>/dev/null || echo 2)}
targets=${SANITIZE_TARGETS:-hydromech core_tests component_tests netlist_tests solver_tests reference_tests}
exclude=${SANITIZE_EXCLUDE-'^Robustness\.'}
read -r -a nice_cmd <<< "${SANITIZE_NICE:-}"

if [ -z "${CXX:-}" ]; then
  if command -v clang++-14 >/dev/null; then CXX=clang++-14 CC=clang-14
  elif command -v clang++ >/dev/null; then CXX=clang++ CC=clang
  else
    echo "sanitize: installing clang" >&2
    sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends clang >/dev/null
    CXX=clang++ CC=clang
  fi
fi
export CXX CC="${CC:-${CXX/clang++/clang}}"

flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -gline-tables-only"
# Not Release: its -O3 -DNDEBUG would replace -O1 and drop the assertions.
fuzz_seconds=${SANITIZE_FUZZ_SECONDS:-}
fuzz=OFF
if [ -n "$fuzz_seconds" ]; then
  fuzz=ON
  targets="$targets hydromech_fuzzers"
fi
# No Python module: an instrumented extension would need the ASan runtime preloaded into python3.
"${nice_cmd[@]}" cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_FLAGS_SANITIZE="$flags" -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" \
  -DHYDROMECH_BUILD_BENCHMARKS=OFF -DHYDROMECH_FUZZ="$fuzz" -DHYDROMECH_PYTHON=OFF >/dev/null
start=$(date +%s)
# shellcheck disable=SC2086
"${nice_cmd[@]}" cmake --build "$build_dir" -j"$jobs" --target $targets
echo "sanitize: build took $(( $(date +%s) - start )) s" >&2

# halt_on_error: the first report fails the test; detect_leaks: leaks are findings too.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
start=$(date +%s)
status=0
"${nice_cmd[@]}" ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 1200 \
  -E "${exclude:+$exclude|}_NOT_BUILT\$" "$@" || status=$?
echo "sanitize: tests took $(( $(date +%s) - start )) s" >&2

if [ -n "$fuzz_seconds" ]; then
  # New inputs go to the build folder's corpus; fuzz/corpus (the seeds) is only read.
  run_fuzzer() {  # harness seconds max_len dict
    mkdir -p "$build_dir/fuzz-corpus/$1" "$build_dir/fuzz-artifacts"
    "${nice_cmd[@]}" "$build_dir/bin/$1_fuzzer" "$build_dir/fuzz-corpus/$1" "fuzz/corpus/$1" \
      -max_total_time="$2" -max_len="$3" -dict="$4" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$build_dir/fuzz-artifacts/$1-" -print_final_stats=1 2>&1 | tail -n 25
    return "${PIPESTATUS[0]}"
  }
  part=$(( fuzz_seconds / 6 > 5 ? fuzz_seconds / 6 : 5 ))
  run_fuzzer netlist_loader "$fuzz_seconds" 10240 fuzz/netlist.dict || status=1
  run_fuzzer expression "$part" 256 fuzz/quantity.dict || status=1
  run_fuzzer units "$part" 256 fuzz/quantity.dict || status=1
fi
exit "$status"
