"""post/compare_gate_load.py on synthetic loads: SPHinXsys's units and mirrored side, the
window average, the impulse, and the errors for bad input."""

import contextlib
import io
import os
import tempfile
import unittest

import numpy as np

import compare_gate_load as cgl
from tests import synthetic as syn


def run(argv):
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        try:
            code = cgl.main(argv)
        except SystemExit as e:
            code = e.code
    return code, out.getvalue()


class CompareGateLoadTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def write_sphinxsys(self, name, t_ms, fx, fy):
        path = os.path.join(self.dir, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write('"run_time"   "TotalPressureForceFromFluid[0]"   '
                    '"TotalPressureForceFromFluid[1]"   \n')
            for row in zip(t_ms, fx, fy):
                f.write("   ".join(f"{v:.9g}" for v in row) + "\n")
        return path

    def test_sphinxsys_units_and_mirror(self):
        path = self.write_sphinxsys("f.dat", [0.0, 200.0, 400.0], [-10.0, -20.0, -30.0],
                                    [1.0, 2.0, 3.0])
        t, fx, fy = cgl.read_sphinxsys_force(path)
        np.testing.assert_allclose(t, [0.0, 0.2, 0.4])
        np.testing.assert_allclose(fx, [10.0, 20.0, 30.0])
        np.testing.assert_allclose(fy, [1.0, 2.0, 3.0])

    def test_average_keeps_a_ramp_and_flattens_noise(self):
        t = np.linspace(0.0, 0.4, 4001)
        ramp = 100.0 * t
        grid, a = cgl.averaged(t, ramp, 5e-3, 0.4)
        inner = (grid > 0.01) & (grid < 0.39)
        np.testing.assert_allclose(a[inner], 100.0 * grid[inner], atol=1e-6)
        noisy = 50.0 + 20.0 * np.where(np.arange(t.size) % 2 == 0, 1.0, -1.0)
        _, b = cgl.averaged(t, noisy, 5e-3, 0.4)
        self.assertLess(np.max(np.abs(b[inner] - 50.0)), 1.0)

    def test_summary_of_a_constant_and_a_pulse(self):
        t = np.linspace(0.0, 0.4, 801)
        fx = 40.0 + 60.0 * np.exp(-(((t - 0.1) / 0.01) ** 2))
        s = cgl.summary(t, fx, 5e-3)
        self.assertAlmostEqual(s["peak_time"], 0.1, delta=1e-3)
        self.assertGreater(s["peak_fx"], 95.0)
        pulse = 60.0 * 0.01 * np.sqrt(np.pi)
        self.assertAlmostEqual(s["impulse_0_0.4"], 40.0 * 0.4 + pulse, delta=1e-3)
        self.assertAlmostEqual(s["late_mean_fx"], 40.0, delta=1e-6)
        short = cgl.summary(t[t <= 0.2], fx[t <= 0.2], 5e-3)
        self.assertIsNone(short["impulse_0_0.4"])
        self.assertIsNone(short["late_mean_fx"])

    def test_both_codes_in_one_figure(self):
        t = np.linspace(0.0, 0.4, 201)
        syn.write_probes(os.path.join(self.dir, "run"), {
            "t": t, "tip_dx": 0 * t, "load_x": 50 + 0 * t, "load_y": 5 + 0 * t})
        dat = self.write_sphinxsys("GateBelow85.dat", t * 1e3, -52 + 0 * t, 4 + 0 * t)
        code, out = run([os.path.join(self.dir, "run"), dat])
        self.assertEqual(code, 0, out)
        self.assertIn("| FloeSPH run | 50.00 |", out)
        self.assertIn("| SPHinXsys GateBelow85 | 52.00 |", out)
        self.assertTrue(os.path.isfile(os.path.join(self.dir, "run", "gate_load.png")))

    def test_bad_input_names_the_file(self):
        t = np.linspace(0.0, 0.4, 11)
        syn.write_probes(os.path.join(self.dir, "fluid"), {"t": t, "h": 0 * t})
        dat = self.write_sphinxsys("f.dat", t, t, t)
        code, out = run([os.path.join(self.dir, "fluid"), dat])
        self.assertEqual(code, 2)
        self.assertIn("no load_x column", out)
        bad = os.path.join(self.dir, "bad.dat")
        with open(bad, "w", encoding="utf-8") as f:
            f.write("time fx\n0 1\n")
        syn.write_probes(os.path.join(self.dir, "run"), {"t": t, "load_x": t, "load_y": t})
        code, out = run([os.path.join(self.dir, "run"), bad])
        self.assertEqual(code, 2)
        self.assertIn("bad.dat", out)
        code, out = run([os.path.join(self.dir, "run"), os.path.join(self.dir, "missing.dat")])
        self.assertEqual(code, 2)
        self.assertIn("missing.dat", out)


if __name__ == "__main__":
    unittest.main()
