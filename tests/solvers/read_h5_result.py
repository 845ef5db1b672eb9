"""Reads a hydromech HDF5 result with h5py and checks it against the CSV of the same run.

    /usr/bin/python3 read_h5_result.py RUN.h5 RUN.csv NETLIST.json [OVERRIDE]...

Checks (docs/results.md, "HDF5"): the columns in meta/variables are datasets holding the CSV's
values, with the CSV's names and units in their attributes; time is in seconds; meta holds
the netlist's path and text and the overrides; meta/solver the statistics (integer counts).
Prints "h5 result ok: N columns" and exits 0, or exits 1 with what differs.
Run by tests/solvers/result_files_test.cpp (Debian's python3-h5py and python3-numpy).
"""
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:
    sys.exit(f"{e}: install python3-h5py and python3-numpy (scripts/setup.sh)")


def read_csv(path):
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
    cells = []
    for cell in header:
        if cell.endswith("]") and " [" in cell:
            name, unit = cell[:-1].rsplit(" [", 1)
        else:
            name, unit = cell, ""
        cells.append((name, unit))
    return cells, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def check(h5_path, csv_path, netlist, overrides):
    errors = []

    def expect(ok, what):
        if not ok:
            errors.append(what)

    header, values = read_csv(csv_path)
    with h5py.File(h5_path, "r") as f:
        meta = f["meta"]
        variables = list(meta.attrs["variables"])
        expect(list(meta.attrs["names"]) == [n for n, _ in header[1:]], f"meta names {list(meta.attrs['names'])}")
        expect(list(meta.attrs["units"]) == [u for _, u in header[1:]], f"meta units {list(meta.attrs['units'])}")
        t = f["time"]
        expect(t.attrs["unit"] == "s" and t.attrs["name"] == "time", f"time attributes {dict(t.attrs)}")
        expect(np.allclose(t[()], values[:, 0], rtol=1e-9, atol=0), "time values differ from the CSV")
        for k, ((name, unit), var) in enumerate(zip(header[1:], variables)):
            d = f[var]
            expect(d.dtype == np.float64 and d.shape == (values.shape[0],), f"{var}: {d.dtype} {d.shape}")
            expect(d.attrs["name"] == name, f"{var}: name {d.attrs['name']!r}, the CSV says {name!r}")
            expect(d.attrs["unit"] == unit, f"{var}: unit {d.attrs['unit']!r}, the CSV says {unit!r}")
            expect(d.attrs["description"] == meta.attrs["descriptions"][k], f"{var}: description")
            expect(np.allclose(d[()], values[:, k + 1], rtol=1e-11, atol=1e-300), f"{var}: values differ from the CSV")
        with open(netlist) as n:
            expect(meta.attrs["netlist_text"] == n.read(), "meta netlist_text is not the netlist's text")
        expect(meta.attrs["netlist"] == netlist, f"meta netlist {meta.attrs['netlist']!r}")
        expect(list(meta.attrs["overrides"]) == overrides, f"meta overrides {list(meta.attrs['overrides'])}")
        expect(meta.attrs["format"] == "hydromech result 1", f"meta format {meta.attrs['format']!r}")
        solver = meta["solver"].attrs
        expect(solver["steps"].dtype == np.int64 and solver["steps"] > 10, f"solver steps {solver['steps']!r}")
        expect(solver["wall_seconds"] > 0, f"solver wall_seconds {solver['wall_seconds']!r}")
        expect(list(solver["warnings"]) == [], f"solver warnings {list(solver['warnings'])}")
    return len(header) - 1, errors


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    columns, errors = check(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:])
    for e in errors:
        print("error:", e)
    if errors:
        return 1
    print(f"h5 result ok: {columns} columns")
    return 0


if __name__ == "__main__":
    sys.exit(main())
