"""Tests of theory/linear_floe.py: dispersion, small-floe RAOs and the Stokes drift (Z19 (31))."""

import math
import unittest

import numpy as np

from theory import linear_floe as lf


class DispersionTest(unittest.TestCase):
    def test_project_wave_tank_numbers(self):
        # T = 1.2 s, d = 0.5 m: the project's wave tank (docs/WAVE_TANK_VALIDATION.md)
        w = lf.LinearWave(0.5, period=1.2)
        self.assertAlmostEqual(w.k, 3.0675, places=4)
        self.assertAlmostEqual(w.wavelength, 2.048, places=3)
        self.assertLess(abs(w.omega ** 2 - 9.81 * w.k * math.tanh(w.k * 0.5)), 1e-12)

    def test_round_trip_and_limits(self):
        for d in (0.01, 0.5, 5.0, 500.0):
            for T in (0.3, 1.2, 10.0):
                k = lf.wavenumber(period=T, depth=d)
                self.assertAlmostEqual(lf.omega_from_wavenumber(k, d) / (2 * math.pi / T), 1.0, places=13)
        om = 2 * math.pi / 0.6
        self.assertAlmostEqual(lf.wavenumber(om, 100.0) / (om * om / 9.81), 1.0, places=13)
        self.assertEqual(lf.wavenumber(om, math.inf), om * om / 9.81)
        # shallow water: k -> omega / sqrt(g d) (1 + (kd)^2/6 + O((kd)^4))
        om = 2 * math.pi / 20.0
        k = lf.wavenumber(om, 0.1)
        kd = k * 0.1
        self.assertLess(abs(k / (om / math.sqrt(9.81 * 0.1)) - 1 - kd * kd / 6), kd ** 4)

    def test_wavelength_constructor(self):
        w = lf.LinearWave(0.5, wavelength=1.0)
        self.assertAlmostEqual(w.k, 2 * math.pi, places=13)
        self.assertAlmostEqual(lf.LinearWave(0.5, period=w.period).k, w.k, places=12)


class SmallFloeTest(unittest.TestCase):
    def test_raos(self):
        w = lf.LinearWave(0.5, period=1.2)
        self.assertEqual(w.heave_rao(), 1.0)
        self.assertAlmostEqual(w.surge_rao(), 1 / math.tanh(w.kd), places=14)
        self.assertAlmostEqual(lf.LinearWave(1000.0, period=1.2).surge_rao(), 1.0, places=12)
        # shallow: coth(kd) -> 1/(kd)
        s = lf.LinearWave(0.05, period=30.0)
        self.assertLess(abs(s.surge_rao() * s.kd - 1), 1e-3)


class StokesDriftTest(unittest.TestCase):
    def test_deep_water_limit(self):
        a, om = 0.02, 2 * math.pi / 0.8
        k = lf.wavenumber(om, 50.0)
        self.assertAlmostEqual(lf.stokes_drift(a, om, k, 50.0) / (a * a * om * k), 1.0, places=12)
        kinf = om * om / 9.81
        self.assertAlmostEqual(lf.stokes_drift(a, om, kinf, math.inf) / (a * a * om * kinf), 1.0, places=14)
        # deep-water decay e^{2ky}
        self.assertAlmostEqual(lf.stokes_drift(a, om, k, 50.0, -0.3) / lf.stokes_drift(a, om, k, 50.0),
                               math.exp(-0.6 * k), places=12)

    def test_shallow_water_limit(self):
        d, a, T = 0.1, 0.002, 40.0
        w = lf.LinearWave(d, period=T, amplitude=a)
        self.assertLess(w.kd, 0.05)
        self.assertLess(abs(w.stokes_drift_over_c() / (0.5 * (a / d) ** 2) - 1), 2e-3)
        # nearly uniform over the depth in shallow water
        self.assertLess(abs(w.stokes_drift(-d) / w.stokes_drift(0.0) - 1), 5e-3)

    def test_formula_and_normalisation(self):
        w = lf.LinearWave(0.5, period=1.2, amplitude=0.05)
        k, d, a, om = w.k, 0.5, 0.05, w.omega
        for y in (0.0, -0.1, -0.5):
            direct = a * a * om * k * math.cosh(2 * k * (y + d)) / (2 * math.sinh(k * d) ** 2)
            self.assertAlmostEqual(w.stokes_drift(y) / direct, 1.0, places=13)
            self.assertAlmostEqual(lf.stokes_drift_over_c(w.ka, w.kd, y / d) / (direct / w.celerity), 1.0, places=13)
        ys = np.linspace(-d, 0, 5)
        self.assertEqual(w.stokes_drift(ys).shape, (5,))
        np.testing.assert_allclose(lf.stokes_drift_over_c(np.array([0.1, 0.2]), w.kd),
                                   [lf.stokes_drift_over_c(0.1, w.kd), lf.stokes_drift_over_c(0.2, w.kd)])


class CliTest(unittest.TestCase):
    def test_cli(self):
        import contextlib
        import io
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(lf.main(["--depth", "0.5", "--period", "1.2", "--height", "0.04"]), 0)
        self.assertIn("k = 3.06747", out.getvalue())


if __name__ == "__main__":
    unittest.main()
