"""Tests of theory/beam_on_foundation.py (Hetenyi 1946) on its own limits."""

import io
import math
import os
import tempfile
import unittest
from contextlib import redirect_stdout

import numpy as np
from scipy.integrate import quad

from theory import beam_on_foundation as bf

# The floe_point_load strip: E = 500 MPa, t = 10 mm, nu = 0.3 on water (k = 1000 * 9.81)
D_ICE = bf.plate_rigidity(500e6, 0.01, 0.3)
K_W = 1000.0 * 9.81


class BeamTest(unittest.TestCase):
    def test_rigidity_and_lambda(self):
        self.assertAlmostEqual(D_ICE, 500e6 * 1e-6 / (12 * 0.91), places=9)
        lam = bf.characteristic_lambda(D_ICE, K_W)
        self.assertAlmostEqual(lam ** 4 * 4 * D_ICE / K_W, 1.0, places=13)

    def test_long_beam_is_the_infinite_beam(self):
        lam = bf.characteristic_lambda(D_ICE, K_W)
        L = 40.0 / lam  # lambda L = 40: the ends' influence at the centre ~ e^{-20}
        b = bf.FreeBeamOnFoundation(L, D_ICE, K_W, 10.0)
        w0 = 10.0 * lam / (2 * K_W)
        self.assertLess(abs(b.centre_deflection() / w0 - 1), 1e-8)
        x = np.linspace(L / 2 - 5 / lam, L / 2 + 5 / lam, 101)
        err = np.max(np.abs(b.w(x) - bf.infinite_beam(x, 10.0, D_ICE, K_W, L / 2)))
        self.assertLess(err / w0, 1e-8)

    def test_stiff_beam_is_rigid(self):
        # lambda L = 0.01: w = rigid sinkage + rotation, corrections O((lambda L)^4)
        for a_frac in (0.5, 0.2, 0.0):
            D = D_ICE * 1e8
            lam = bf.characteristic_lambda(D, K_W)
            L = 0.01 / lam
            a = a_frac * L
            b = bf.FreeBeamOnFoundation(L, D, K_W, 3.0, a)
            x = np.linspace(0, L, 51)
            rigid = 3.0 / (K_W * L) + 12 * 3.0 * (a - L / 2) * (x - L / 2) / (K_W * L ** 3)
            self.assertLess(np.max(np.abs(b.w(x) - rigid)) / (3.0 / (K_W * L)), 1e-7)

    def test_equilibrium(self):
        for lamL in (0.05, 1.0, 2.7, 10.0, 100.0):
            for a_frac in (0.5, 0.3, 0.0, 1.0):
                lam = bf.characteristic_lambda(D_ICE, K_W)
                L = lamL / lam
                b = bf.FreeBeamOnFoundation(L, D_ICE, K_W, 7.0, a_frac * L)
                self.assertLess(abs(b.total_reaction() / 7.0 - 1), 1e-12)
                # and by quadrature of the profile, split at the load (w''' jumps there)
                pts = sorted({0.0, b.a, L})
                q = sum(quad(lambda x: K_W * b.w(x), pts[i], pts[i + 1], epsabs=0, epsrel=1e-12, limit=200)[0]
                        for i in range(len(pts) - 1))
                self.assertLess(abs(q / 7.0 - 1), 1e-8)

    def test_boundary_and_load_conditions(self):
        L = 1.3
        b = bf.FreeBeamOnFoundation(L, D_ICE, K_W, 5.0, 0.4)
        scale = 5.0 / D_ICE
        for n in (2, 3):
            self.assertLess(abs(b.derivative(0.0, n)), 1e-10 * scale)
            self.assertLess(abs(b.derivative(L, n)), 1e-10 * scale)
        eps = 1e-9
        jump = b.derivative(0.4 + eps, 3) - b.derivative(0.4 - eps, 3)
        self.assertAlmostEqual(jump / scale, 1.0, places=6)
        for n in (0, 1, 2):
            self.assertLess(abs(b.derivative(0.4 + eps, n) - b.derivative(0.4 - eps, n)),
                            1e-6 * abs(b.derivative(0.4, n)) + 1e-12)
        # the equation itself away from the load: D w'''' + k w = 0 (w'''' = -4 lambda^4 w)
        x = np.array([0.1, 0.9, 1.2])
        lam = b.lam
        np.testing.assert_allclose(b.derivative(x, 4), -4 * lam ** 4 * b.w(x), rtol=1e-10)

    def test_symmetry_of_a_centred_load(self):
        for lamL in (0.5, 2.7, 30.0):
            L = lamL / bf.characteristic_lambda(D_ICE, K_W)
            b = bf.FreeBeamOnFoundation(L, D_ICE, K_W, 1.0)
            x = np.linspace(0, L / 2, 41)
            np.testing.assert_allclose(b.w(x), b.w(L - x), rtol=1e-12, atol=1e-16)

    def test_hetenyi_closed_form(self):
        for lamL in (0.01, 0.5, 3.0, 8.0, 50.0, 500.0):
            L = lamL / bf.characteristic_lambda(D_ICE, K_W)
            b = bf.FreeBeamOnFoundation(L, D_ICE, K_W, 2.0)
            self.assertLess(abs(b.centre_deflection() / bf.hetenyi_centre_deflection(2.0, D_ICE, K_W, L) - 1), 1e-12)

    def test_load_at_an_end_is_a_semi_infinite_beam(self):
        # semi-infinite beam with a load at its end: w(0) = 2 P lambda / k
        lam = bf.characteristic_lambda(D_ICE, K_W)
        b = bf.FreeBeamOnFoundation(30.0 / lam, D_ICE, K_W, 1.0, 0.0)
        self.assertLess(abs(b.w(0.0) / (2 * lam / K_W) - 1), 1e-10)

    def test_cli(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "w.csv")
            out = io.StringIO()
            with redirect_stdout(out):
                rc = bf.main(["--E", "500e6", "--nu", "0.3", "--t", "0.01", "--L", "1", "--P", "10",
                              "--csv", path, "--points", "11"])
            self.assertEqual(rc, 0)
            self.assertIn("centre deflection", out.getvalue())
            data = np.loadtxt(path, delimiter=",", skiprows=1)
            self.assertEqual(data.shape, (11, 2))
            self.assertAlmostEqual(data[5, 1], bf.floating_strip(500e6, 0.3, 0.01, 1.0, 10.0).centre_deflection(), places=12)


if __name__ == "__main__":
    unittest.main()
