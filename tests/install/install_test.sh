#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the prefix moved elsewhere: the installed
# binary lists the installed subcircuit library (one subcircuit added to it proves it is that
# copy and not the source tree's), $HYDROMECH_LIBRARY overrides it, an installed netlist runs
# and gives the build tree's result, and the installed Python module imports and runs.
#   install_test.sh BUILD_DIR SOURCE_DIR [PYTHON]     (no PYTHON: no Python module built)
set -euo pipefail
build=$1
source=$2
python=${3:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/hydromech-install-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

"${CMAKE:-cmake}" --install "$build" --prefix "$work/prefix" >/dev/null
share=$work/prefix/share/hydromech/netlists
[ -f "$share/reduced_brake_system.json" ] && [ -f "$share/plant/mine_hoist.json" ] || fail "netlists not installed"
[ -f "$work/prefix/share/doc/hydromech/architecture.md" ] || fail "docs not installed"
sed 's/"name": *"brake.CaliperHalf"/"name": "test.InstalledOnly"/' "$share/library/caliper_half.json" \
  > "$share/library/installed_only.json"
mv "$work/prefix" "$work/moved"   # relocatable: nothing may point at the install-time prefix
bin=$work/moved/bin/hydromech
share=$work/moved/share/hydromech/netlists

out=$(env -u HYDROMECH_LIBRARY "$bin" components)
grep -q "^test.InstalledOnly  (subcircuit, netlists/library/installed_only.json)" <<<"$out" \
  || fail "the installed binary does not list its installed library"
grep -q "^brake.CaliperHalf  (subcircuit" <<<"$out" || fail "brake.CaliperHalf missing"
mkdir "$work/lib"
cp "$share/library/caliper_half.json" "$work/lib/"
out=$(HYDROMECH_LIBRARY=$work/lib "$bin" components)
grep -q "^brake.CaliperHalf  (subcircuit" <<<"$out" || fail "HYDROMECH_LIBRARY: brake.CaliperHalf missing"
! grep -q "test.InstalledOnly" <<<"$out" || fail "HYDROMECH_LIBRARY is not used first"

args=(--set PS=150bar --t-end 1.2 --output-interval 10ms --quiet)
"$bin" run "$share/reduced_brake_system.json" -o "$work/installed.csv" "${args[@]}"
"$build/bin/hydromech" run "$source/netlists/reduced_brake_system.json" -o "$work/built.csv" "${args[@]}"
cmp -s "$work/installed.csv" "$work/built.csv" || fail "the installed netlist gives another result"
[ "$(wc -l < "$work/installed.csv")" -eq 122 ] || fail "expected 121 rows"

if [ -n "$python" ]; then
  site=$(echo "$work"/moved/lib/python3*/site-packages)
  PYTHONPATH=$site env -u HYDROMECH_LIBRARY "$python" - "$site" "$share" "$work/installed.csv" <<'PY'
import csv, sys
import numpy as np
import hydromech
site, share, installed = sys.argv[1:]
assert hydromech.__file__.startswith(site), hydromech.__file__
types = [c["type"] for c in hydromech.components()]
assert "test.InstalledOnly" in types, "the installed module does not list its installed library"
r = hydromech.load(share + "/reduced_brake_system.json", set={"PS": "150 bar"}).run(t_end=1.2, output_interval="10 ms")
with open(installed) as f:
    rows = list(csv.reader(f))
assert rows[0][2] == "p_brake [Pa]", rows[0]
np.testing.assert_allclose(r["p_brake"], [float(x[2]) for x in rows[1:]], rtol=1e-10)
PY
fi
echo "install_test: ok ($work)"
