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


class ClosedTankTest(unittest.TestCase):
    def test_transport_is_the_depth_integral_of_the_drift(self):
        for d, T in ((0.5, 1.10685), (0.5, 1.5688), (2.0, 0.8)):
            w = lf.LinearWave(d, period=T, amplitude=0.03)
            ys = np.linspace(-d, 0.0, 20001)
            integral = np.trapz(w.stokes_drift(ys), ys)
            # trapezoid rule on 20 000 intervals: O(h^2) error of about 1e-7
            self.assertLess(abs(integral / w.mass_transport() - 1), 1e-6)
            # the closed tank's Lagrangian mean carries no net volume
            self.assertLess(abs(np.trapz(w.closed_tank_drift(ys), ys)) / w.mass_transport(), 1e-6)

    def test_surface_value_and_normalisation(self):
        # the floe_kinematics wave, lambda = 1.8 m, ka = 0.1: the return current is 28 % of the
        # surface Stokes drift
        w = lf.LinearWave(0.5, period=1.10685, amplitude=0.02865)
        self.assertAlmostEqual(w.closed_tank_drift() / w.stokes_drift(), 0.7141, places=3)
        self.assertAlmostEqual(lf.closed_tank_drift_over_c(w.ka, w.kd),
                               w.closed_tank_drift() / w.celerity, places=14)
        with self.assertRaises(ValueError):
            lf.closed_tank_drift(0.01, 5.0, 2.5, math.inf)

    def test_depth_mean_drift_is_the_mean_of_the_profile(self):
        w = lf.LinearWave(0.5, period=1.10685, amplitude=0.02865)
        for draft in (0.01, 0.0445, 0.5):
            ys = np.linspace(-draft, 0.0, 20001)
            for closed in (False, True):
                if closed and draft == 0.5:
                    continue  # zero: checked below
                prof = w.closed_tank_drift(ys) if closed else w.stokes_drift(ys)
                mean = np.trapz(prof, ys) / draft
                got = lf.depth_mean_drift(w.amplitude, w.omega, w.k, w.depth, draft, closed)
                self.assertLess(abs(got / mean - 1), 1e-6, (draft, closed))
        # over the whole depth the closed tank carries nothing
        self.assertLess(abs(lf.depth_mean_drift(w.amplitude, w.omega, w.k, 0.5, 0.5)), 1e-15)
        with self.assertRaises(ValueError):
            lf.depth_mean_drift(0.01, 5.0, 3.0, 0.5, 0.0)

    def test_deep_tank_return_current_is_one_over_2kd_of_the_drift(self):
        # deep water: u_s(0) -> a^2 omega k and Q -> a^2 omega / 2, so (Q/d) / u_s(0) -> 1/(2kd)
        w = lf.LinearWave(50.0, period=1.0, amplitude=0.01)
        self.assertGreater(w.kd, 100)
        ratio = 1.0 - w.closed_tank_drift() / w.stokes_drift()
        self.assertLess(abs(ratio * 2.0 * w.kd - 1), 1e-9)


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
