"""The Python module against the CLI (docs/python.md): the same netlist and overrides give the
same columns, units, errors, linear model and catalogue. Run by ctest with Debian's python3
and PYTHONPATH at the module's build folder; no pytest (unittest from the standard library).

  HYDROMECH_CLI=build/bin/hydromech HYDROMECH_SOURCE_DIR=. PYTHONPATH=build/python \\
      /usr/bin/python3 tests/python/test_module.py
"""
import csv
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import hydromech

CLI = os.environ["HYDROMECH_CLI"]
SOURCE = os.environ["HYDROMECH_SOURCE_DIR"]
BRAKE = os.path.join(SOURCE, "netlists", "reduced_brake_system.json")
# A short piece of scenario 1: the release step at t = 1 s, in 5 ms rows.
SET = {"PS": "150 bar"}
RUN = {"t_end": 1.5, "output_interval": "5 ms"}
CLI_RUN = ["--set", "PS=150 bar", "--t-end", "1.5", "--output-interval", "5ms"]


def cli(*args, check=True):
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"hydromech {' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p


def read_csv(path):
    """Header cells 'name [unit]' -> (names, units, columns)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, units = [], []
    for cell in rows[0]:
        name, _, unit = cell.partition(" [")
        names.append(name)
        units.append(unit.rstrip("]"))
    data = np.array(rows[1:], dtype=float)
    return names, units, {n: data[:, k] for k, n in enumerate(names)}


class RunAgainstCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.csv = os.path.join(cls.tmp.name, "brake.csv")
        cli("run", BRAKE, "-o", cls.csv, "--quiet", *CLI_RUN)
        cls.names, cls.units, cls.columns = read_csv(cls.csv)
        cls.net = hydromech.load(BRAKE, set=SET)
        cls.r = cls.net.run(**RUN)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_columns_equal_the_cli_csv(self):
        self.assertEqual(["time"] + self.r.names, self.names)
        np.testing.assert_allclose(self.r.time, self.columns["time"], rtol=1e-9, atol=0)
        for name in self.r.names:
            a = self.r[name]
            self.assertIsInstance(a, np.ndarray)
            self.assertEqual(a.shape, self.r.time.shape)
            np.testing.assert_allclose(a, self.columns[name], rtol=1e-10, atol=1e-12 * np.abs(a).max(), err_msg=name)

    def test_the_override_took_and_the_release_step_shows(self):
        self.assertAlmostEqual(self.net.parameters["PS"], 150e5)
        p = self.r["p_brake"]
        self.assertEqual(len(self.r.time), 301)
        # applied at 22.64 bar with 150 bar supply (21.89 bar at the netlist's 145 bar) until
        # the step to +5 % at 1 s releases: 61.8 bar half a second later
        self.assertAlmostEqual(p[0] / 1e5, 22.64, delta=0.01)
        self.assertAlmostEqual(p[200] / 1e5, 22.64, delta=0.01)
        self.assertAlmostEqual(p[-1] / 1e5, 61.8, delta=0.1)

    def test_units_are_the_csv_header_units(self):
        self.assertEqual([self.r.units[n] for n in ["time"] + self.r.names], self.units)
        self.assertEqual(self.r.units["p_brake"], "Pa")
        self.assertEqual(self.r.units["time"], "s")

    def test_stats(self):
        self.assertGreater(self.r.stats["steps"], 10)
        self.assertEqual(self.r.stats["unknowns"], 8)  # integrated: 9 of 17 settled by the reduction
        self.assertEqual(self.r.stats["events"], 1)
        self.assertIsInstance(self.r.stats["wall_seconds"], float)

    def test_display_unit_and_derivative_outputs(self):
        r = self.net.run(outputs=["p_brake:bar", "der(V0.a.p)", "x_piston:mm"], **RUN)
        self.assertEqual(r.names, ["p_brake", "der(V0.a.p)", "x_piston"])
        self.assertEqual(r.units["p_brake"], "bar")
        self.assertEqual(r.units["x_piston"], "mm")
        self.assertEqual(r.units["der(V0.a.p)"], "Pa/s")
        np.testing.assert_allclose(r["p_brake"], self.columns["p_brake"] / 1e5, rtol=1e-10)
        np.testing.assert_allclose(r["x_piston"], self.columns["x_piston"] * 1e3, rtol=1e-9, atol=1e-12)
        # the derivative agrees with the difference quotient of the pressure
        dp = np.gradient(self.columns["p_brake"], self.columns["time"])
        self.assertLess(np.abs(r["der(V0.a.p)"] - dp)[50:].max(), 0.05 * np.abs(dp).max())

    def test_missing_column_is_a_key_error(self):
        with self.assertRaises(KeyError) as e:
            self.r["p_brak"]
        self.assertIn("p_brake", str(e.exception))


class Errors(unittest.TestCase):
    def cli_message(self, *args):
        p = cli(*args, check=False)
        self.assertEqual(p.returncode, 2, p.stderr)
        return p.stderr.strip().removeprefix("error: ")

    def test_bad_set_is_an_input_error_with_the_cli_message(self):
        want = self.cli_message("run", BRAKE, "--set", "PS=150 m", "-o", os.devnull)
        with self.assertRaises(hydromech.InputError) as e:
            hydromech.load(BRAKE, set={"PS": "150 m"})
        self.assertEqual(str(e.exception), want)
        self.assertTrue(want.startswith("components.supply.params.p: expected pressure [Pa]"), want)
        self.assertIsInstance(e.exception, ValueError)

    def test_bad_output_and_setting(self):
        net = hydromech.load(BRAKE)
        want = self.cli_message("run", BRAKE, "--output", "p_brake:m", "-o", os.devnull)
        with self.assertRaises(hydromech.InputError) as e:
            net.run(outputs=["p_brake:m"], t_end=0.1)
        self.assertEqual(str(e.exception), want)
        with self.assertRaisesRegex(hydromech.InputError, r"^rtoll: not a simulation setting \(t0, t_end"):
            net.run(rtoll=1e-4)
        with self.assertRaisesRegex(hydromech.InputError, r"^t_end: expected time \[s\], got pressure"):
            net.run(t_end="3 bar")

    def test_solver_error_is_a_runtime_error(self):
        self.assertTrue(issubclass(hydromech.SolverError, RuntimeError))
        self.assertTrue(issubclass(hydromech.InputError, ValueError))


class Linear(unittest.TestCase):
    def test_linearize_matches_the_cli(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "lin.json")
            cli("linearize", BRAKE, "--input", "u.y", "--output", "p_brake", "--set", "PS=150 bar", "-o", out)
            with open(out) as f:
                want = json.load(f)
            bode = os.path.join(tmp, "bode.csv")
            cli("freqresp", BRAKE, "--input", "u.y", "--output", "p_brake", "--set", "PS=150 bar",
                "--f-min", "0.1", "--f-max", "100", "--points", "20", "-o", bode)
            with open(bode) as f:
                rows = np.array(list(csv.reader(f))[1:], dtype=float)
        net = hydromech.load(BRAKE, set=SET)
        lin = net.linearize(input="u.y", output="p_brake")
        n = want["n"]
        self.assertEqual(lin.A.shape, (n, n))
        self.assertEqual(lin.B.shape, (n, 1))
        self.assertEqual(lin.C.shape, (1, n))
        self.assertEqual(lin.states, [s["name"] for s in want["states"]])
        self.assertEqual(lin.input_kind, "signal")
        dense = np.zeros((n, n))
        for r, c, v in want["A"]["triplets"]:
            dense[r, c] = v
        np.testing.assert_allclose(lin.A, dense, rtol=1e-12)
        poles = np.array([complex(p["re"], p["im"]) for p in want["poles"]])
        np.testing.assert_allclose(lin.poles, poles, rtol=1e-9)
        # the poles are those of the pencil: det(p E - A) = 0 at each
        for p in lin.poles[:3]:
            s = np.linalg.svd(p * lin.E - lin.A, compute_uv=False)
            self.assertLess(s[-1], 1e-8 * s[0])

        fr = net.freqresp("u.y", "p_brake", f_min="0.1 Hz", f_max=100, points=20)
        np.testing.assert_allclose(fr.f, rows[:, 0], rtol=1e-9)
        np.testing.assert_allclose(fr.magnitude, rows[:, 1], rtol=1e-9)
        np.testing.assert_allclose(fr.phase_deg, rows[:, 3], rtol=1e-8, atol=1e-8)
        # G = C (jw E - A)^-1 B + D from the returned matrices, at one frequency
        w = 2 * np.pi * fr.f[5]
        g = (lin.C + 1j * w * lin.C_dot) @ np.linalg.solve(1j * w * lin.E - lin.A, lin.B) + lin.D
        self.assertAlmostEqual(abs(g[0, 0] - fr.response[5]) / abs(g[0, 0]), 0, places=8)

    def test_bad_input_name(self):
        net = hydromech.load(BRAKE)
        with self.assertRaisesRegex(hydromech.InputError, r"^--input 'nope': expected a signal"):
            net.linearize(input="nope", output="p_brake")


class Catalogue(unittest.TestCase):
    def test_components_equal_the_cli_json(self):
        comps = hydromech.components()
        self.assertEqual(comps, json.loads(cli("components", "--json").stdout))
        by_type = {c["type"]: c for c in comps}
        volume = by_type["hydraulic.Volume"]
        self.assertIn("a", [p["name"] for p in volume["ports"]])
        self.assertIn("V", [p["name"] for p in volume["parameters"]])
        self.assertEqual(by_type["brake.CaliperHalf"]["subcircuit"], "netlists/library/caliper_half.json")

    def test_settings_and_probes(self):
        keys = [s["key"] for s in hydromech.simulation_settings()]
        self.assertIn("t_end", keys)
        net = hydromech.load(BRAKE)
        self.assertEqual(net.simulation["t_end"], 24.0)
        probes = {p["name"]: p for p in net.probes()}
        self.assertEqual(probes["V0.a.p"]["unit"], "Pa")
        self.assertEqual(net.outputs[:2], ["u", "p_brake"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
