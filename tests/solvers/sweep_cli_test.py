"""hydromech sweep through the CLI (issue 13, docs/sweeps.md): a sweep killed with SIGKILL
after a few runs and started again ends with the same table as an uninterrupted one; two MPI
ranks (mpirun -n 2 --oversubscribe) give the same metrics as threads; the HDF5 file reads
back with h5py (table, parameters and metrics with their units, kept traces under /runs/<id>).

usage: sweep_cli_test.py HYDROMECH_CLI SOURCE_DIR   (Debian's python3: h5py, numpy)
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

CLI, SOURCE = sys.argv[1], sys.argv[2]
FAILURES = []

SPEC = """{
  "name": "resume_check",
  "netlist": "%s/netlists/reduced_brake_system.json",
  "simulation": {"t_end": "6 s"},
  "parameters": {"PS": {"uniform": ["130 bar", "160 bar"]}, "R": {"uniform": ["0 %%", "3 %%"]}},
  "sampling": {"method": "sobol", "runs": 16, "seed": 5},
  "metrics": {"p_max": {"kind": "max", "of": "p_brake", "unit": "bar"},
              "x_end": {"kind": "final", "of": "x_piston", "unit": "mm"}},
  "traces": {"every": 20},
  "outputs": ["p_brake:bar", "x_piston:mm"]
}""" % SOURCE


def check(ok, what):
    if not ok:
        FAILURES.append(what)
        print("FAIL:", what)


def table(path):
    """The summary CSV without its wall-time column (the only one that differs between runs)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    wall = rows[0].index("wall_seconds")
    return [r[:wall] + r[wall + 1:] for r in rows]


def journal_lines(out):
    total = 0
    for name in os.listdir(out + ".journal"):
        if name.endswith(".tsv"):
            with open(os.path.join(out + ".journal", name), "rb") as f:
                total += f.read().count(b"\n")
    return total


def sweep(spec, out, *extra, launcher=()):
    return subprocess.run([*launcher, CLI, "sweep", spec, "-o", out, "-q", *extra], capture_output=True, text=True)


def kill_and_resume(tmp, spec, reference):
    out = os.path.join(tmp, "killed.h5")
    proc = subprocess.Popen([CLI, "sweep", spec, "-o", out, "-q", "-j", "1"])
    deadline = time.time() + 60
    while time.time() < deadline and proc.poll() is None:
        if os.path.isdir(out + ".journal") and journal_lines(out) >= 4:
            break
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done = journal_lines(out)
    check(4 <= done < 16, "the kill came after 4 runs and before the end (%d recorded)" % done)
    check(not os.path.exists(out), "a killed sweep leaves no result file")
    again = sweep(spec, out, "-j", "2")
    check(again.returncode == 0, "the resumed sweep succeeds: " + again.stderr)
    check(table(out[:-3] + ".csv") == table(reference[:-3] + ".csv"), "resumed table == uninterrupted table")
    with h5py.File(out) as a, h5py.File(reference) as b:
        check(np.array_equal(a["metrics/p_max"][:], b["metrics/p_max"][:]), "resumed HDF5 metrics == uninterrupted")
        check(sorted(a["runs"].keys(), key=int) == [str(i) for i in range(16)], "every run's trace is there")


def read_back(reference):
    with h5py.File(reference) as f:
        check(f.attrs["format"] == "hydromech sweep 1", "format attribute")
        check("resume_check" in f.attrs["spec"], "the spec's text is stored")
        check(list(f["table/run"][:]) == list(range(16)), "table/run")
        check(all(s == b"ok" for s in f["table/status"][:]), "every run ok")
        ps = f["parameters/PS"]
        check(ps.attrs["unit"] == "bar" and ps.shape == (16,), "parameters/PS in bar")
        check(130 <= ps[:].min() and ps[:].max() <= 160, "PS inside its bounds")
        check(f["metrics/p_max"].attrs["unit"] == "bar", "metrics/p_max in bar")
        check(f["metrics/x_end"].attrs["unit"] == "mm", "metrics/x_end in mm")
        check(f["solver/steps"][:].min() > 100, "solver/steps per run")
        run = f["runs/3"]
        check(run["p_brake"].attrs["unit"] == "bar" and run["time"].attrs["unit"] == "s", "trace units")
        check(abs(run["time"][-1] - 6.0) < 1e-9, "a decimated trace ends at t_end")
        check(abs(run["p_brake"][:].max() - f["metrics/p_max"][3]) < 0.5, "the trace agrees with its metric")
        overrides = [o.decode() if isinstance(o, bytes) else o for o in run["meta"].attrs["overrides"]]
        check(any(o.startswith("PS=") and o.endswith(" bar") for o in overrides), "the run's --set values")


def mpi(tmp, spec, reference):
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        check(False, "mpirun not found (scripts/setup.sh installs openmpi-bin)")
        return
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    # Under scripts/sanitize.sh: Open MPI's own allocations at MPI_Finalize are not our leaks.
    os.environ["ASAN_OPTIONS"] = os.environ.get("ASAN_OPTIONS", "halt_on_error=1") + ":detect_leaks=0"
    out = os.path.join(tmp, "mpi.h5")
    r = sweep(spec, out, launcher=(mpirun, "-n", "2", "--oversubscribe"))
    check(r.returncode == 0, "mpirun -n 2 sweep succeeds: " + r.stdout + r.stderr)
    if r.returncode != 0:
        return
    check(table(out[:-3] + ".csv") == table(reference[:-3] + ".csv"), "two MPI ranks give the same table as threads")
    parts = [n for n in os.listdir(out + ".journal") if n.endswith(".tsv")]
    check(len(parts) == 2, "one journal part per rank: %s" % parts)


def main():
    tmp = tempfile.mkdtemp(prefix="hydromech_sweep_cli_")
    try:
        spec = os.path.join(tmp, "spec.json")
        with open(spec, "w") as f:
            f.write(SPEC)
        reference = os.path.join(tmp, "reference.h5")
        r = sweep(spec, reference, "-j", "2")
        check(r.returncode == 0, "the uninterrupted sweep succeeds: " + r.stderr)
        read_back(reference)
        kill_and_resume(tmp, spec, reference)
        mpi(tmp, spec, reference)
        bad = sweep(spec, os.path.join(tmp, "bad.csv"))
        check(bad.returncode == 2 and "-o: a sweep writes HDF5" in bad.stderr, "-o x.csv is bad input: " + bad.stderr)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if FAILURES:
        print("%d checks failed" % len(FAILURES))
        return 1
    print("sweep CLI checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
