"""Tests of theory/floating_plate.py: root finders, energy, limits, convergence in N, and an
independent long-wave (shallow-water) solution of the same plate problem."""

import cmath
import io
import math
import os
import tempfile
import unittest
from contextlib import redirect_stdout

import numpy as np

from theory import floating_plate as fpm
from theory.beam_on_foundation import plate_rigidity

G = 9.81
D_CASE = plate_rigidity(500e6, 0.01, 0.3)  # floe_flexure plate: 45.79 N m
M_CASE = 500.0 * 0.01  # 5 kg/m^2


def omega_of(wavelength, h):
    k = 2 * math.pi / wavelength
    return math.sqrt(G * k * math.tanh(k * h))


def winding_number(f, corners, n=6000):
    """Zeros of the analytic f inside the polygon `corners` (argument principle)."""
    total = 0.0
    for a, b in zip(corners, corners[1:] + corners[:1]):
        z = a + (b - a) * np.linspace(0.0, 1.0, n + 1)
        v = np.array([f(q) for q in z])
        total += np.sum(np.angle(v[1:] / v[:-1]))
    return round(total / (2 * math.pi))


# (alpha, beta, gamma, h): the case at lambda = 1 m and T = 0.6 s, deep, shallow, stiff, soft, heavy
PARAMS = [
    (omega_of(1.0, 0.5) ** 2 / G, D_CASE / (1000 * G), M_CASE / 1000, 0.5),
    ((2 * math.pi / 0.6) ** 2 / G, D_CASE / (1000 * G), M_CASE / 1000, 0.5),
    (omega_of(1.0, 5.0) ** 2 / G, D_CASE / (1000 * G), M_CASE / 1000, 5.0),
    (omega_of(20.0, 0.05) ** 2 / G, D_CASE / (1000 * G), M_CASE / 1000, 0.05),
    (omega_of(1.0, 0.5) ** 2 / G, 1e3 * D_CASE / (1000 * G), M_CASE / 1000, 0.5),
    (omega_of(1.0, 0.5) ** 2 / G, 1e-4 * D_CASE / (1000 * G), 0.0, 0.5),
    (omega_of(2.0, 0.5) ** 2 / G, D_CASE / (1000 * G), 0.1, 0.5),
]


class RootTest(unittest.TestCase):
    def test_open_water_roots(self):
        for alpha, h in ((0.5, 0.5), (11.18, 0.5), (2.0, 0.01), (0.01, 50.0)):
            k = fpm.open_water_roots(alpha, h, 30)
            self.assertAlmostEqual(k[0].real * math.tanh(k[0].real * h) / alpha, 1.0, places=13)
            kap = k[1:].imag
            self.assertTrue(np.all(kap * h > (np.arange(1, 31) - 0.5) * math.pi))
            self.assertTrue(np.all(kap * h < np.arange(1, 31) * math.pi))
            np.testing.assert_allclose(kap * np.tan(kap * h), -alpha, rtol=1e-9)

    def test_plate_roots_solve_the_relation(self):
        for alpha, beta, gamma, h in PARAMS:
            disp = fpm.PlateDispersion(alpha, beta, gamma, h)
            kp = disp.roots(30)
            self.assertTrue(kp[0].imag == 0 and kp[0].real > 0)
            self.assertTrue(kp[1].real > 0 and kp[1].imag > 0)
            self.assertEqual(kp[2], -kp[1].conjugate())
            self.assertTrue(np.all(np.abs(kp[3:].real) == 0) and np.all(kp[3:].imag > 0))
            for k in kp:
                # the Newton correction F/F' that would still move the root, relative to |k|
                # (a residual test would be limited by the conditioning of tanh near the
                # imaginary roots, which sit within ~1e-8 of n pi/h for stiff plates)
                f, df = disp.residual(k)
                self.assertLess(abs(f / df), 1e-12 * abs(k), (alpha, beta, h, k))

    def test_one_complex_root_per_quadrant_argument_principle(self):
        # Zeros of the entire F (PlateDispersion.residual) in a box inside the open first
        # quadrant: exactly one, the complex root found (the real and imaginary roots lie on
        # the axes, outside the box).
        for alpha, beta, gamma, h in PARAMS:
            disp = fpm.PlateDispersion(alpha, beta, gamma, h)
            kc = disp.complex_root()
            d = 0.25 * min(kc.real, kc.imag)
            X = 4.0 * abs(kc) + 2.0 * disp.real_root()
            Y = 4.0 * abs(kc) + 3.0 * math.pi / h
            corners = [complex(d, d), complex(X, d), complex(X, Y), complex(d, Y)]
            n = int(60 * max(X, Y) / d) + 2000
            self.assertEqual(winding_number(lambda z: disp.residual(z)[0], corners, n), 1,
                             (alpha, beta, gamma, h))

    def test_heavy_plate_is_refused(self):
        with self.assertRaises(ValueError):
            fpm.PlateDispersion(20.0, 1e-3, 0.06, 0.5)


class ScatteringTest(unittest.TestCase):
    def test_energy_and_symmetry(self):
        worst = 0.0
        for wavelength in (0.3, 0.562, 1.0, 2.0, 8.0):
            for D in (1e-2, D_CASE, 1e3 * D_CASE):
                for m in (0.0, M_CASE):
                    p = fpm.FloatingPlate(1.0, 0.5, omega_of(wavelength, 0.5), D, m, N=30)
                    e = abs(p.R) ** 2 + abs(p.T) ** 2 - 1
                    worst = max(worst, abs(e))
                    self.assertLess(abs(e), 1e-6)
                    # a symmetric lossless scatterer, coefficients referenced to its centre:
                    # R conj(T) is purely imaginary
                    self.assertLess(abs((p.R * p.T.conjugate()).real), 1e-8)
        self.assertLess(worst, 1e-10)

    def test_transparent_plate(self):
        # D -> 0, m -> 0: no reflection, full transmission, the plate moves with the wave
        p = fpm.FloatingPlate(1.0, 0.5, omega_of(1.0, 0.5), D_CASE * 1e-7, 0.0, N=40)
        self.assertLess(abs(p.R), 1e-6)
        self.assertLess(abs(abs(p.T) - 1.0), 1e-10)
        # T = e^{i (k_p - k0) L}: the only change is the phase from the (slightly) different
        # plate wavenumber
        self.assertLess(abs(p.T - cmath.exp(1j * (p.kp[0].real - p.k0) * p.L)), 1e-6)
        # away from the edge boundary layer of the complex modes (width 1/|k_c| ~ 7 mm)
        x = np.linspace(-0.45, 0.45, 91)
        self.assertLess(np.max(np.abs(p.w(x) - np.exp(1j * p.k0 * x))), 1e-4)

    def test_rigid_plate(self):
        for wavelength in (1.0, 10.0, 100.0):
            p = fpm.FloatingPlate(1.0, 0.5, omega_of(wavelength, 0.5), 1e7, M_CASE, N=30)
            x, w, rigid, flex = p.split_rigid_flexure()
            self.assertLess(np.max(np.abs(flex)) / np.max(np.abs(rigid)), 1e-5)
        # long waves: the rigid plate heaves with the wave
        heave, pitch = p.heave_pitch()
        self.assertLess(abs(abs(heave) - 1), 1e-3)
        self.assertLess(abs(pitch), 2 * p.k0)

    def test_edge_conditions(self):
        p = fpm.FloatingPlate(1.0, 0.5, omega_of(1.0, 0.5), D_CASE, M_CASE, N=40)
        for n, scale in ((2, p.kp[0].real ** 2), (3, p.kp[0].real ** 3)):
            self.assertLess(np.max(np.abs(p.wx(np.array([-0.5, 0.5]), n))), 1e-10 * scale)
        # the plate condition (beta d4/dx4 + c) phi_z = alpha phi holds mode by mode:
        # s_m (beta k_m^4 + c) = alpha with s_m = k_m tanh(k_m h) the mode's phi_z / phi
        np.testing.assert_allclose(p._s * (p.beta * p.kp ** 4 + p.disp.c), p.alpha, rtol=1e-12)

    def test_convergence_in_N(self):
        make = lambda N: fpm.FloatingPlate(1.0, 0.5, omega_of(1.0, 0.5), D_CASE, M_CASE, N=N)
        rows = fpm.convergence_table(make, (10, 20, 40, 80))
        d1 = abs(rows[1][1] - rows[0][1])
        d2 = abs(rows[2][1] - rows[1][1])
        d3 = abs(rows[3][1] - rows[2][1])
        # algebraic convergence, about N^-2 (differences shrink ~4x per doubling)
        self.assertGreater(d1 / d2, 2.5)
        self.assertGreater(d2 / d3, 2.5)
        self.assertLess(d3, 5e-5)  # N = 40 is converged to ~2e-5 in R
        self.assertLess(abs(rows[3][2] - rows[2][2]), 1e-4)
        self.assertLess(abs(rows[3][4] / rows[2][4] - 1), 1e-3)  # mid-plate flexure

    def test_long_wave_limit_independent_solution(self):
        # Shallow water (kh << 1): the plate problem reduces to the ODE
        #   D w'''''' + (rho g - m omega^2) w'' + rho omega^2 w / h = 0 under the plate,
        #   eta'' + omega^2/(g h) eta = 0 outside, pressure and flux continuous at the edges,
        # solved here directly (8x8). The eigenfunction solution must approach it as (kh)^2.
        errs = []
        for h in (0.01, 0.005):
            omega = math.sqrt(G * 4.0 * math.tanh(4.0 * h))
            R, T, w = long_wave_plate(1.0, h, omega, D_CASE, M_CASE)
            p = fpm.FloatingPlate(1.0, h, omega, D_CASE, M_CASE, N=40)
            x = p.plate_grid(50)
            self.assertGreater(abs(R), 0.15)  # a real scatterer, not a transparent one
            errs.append((abs(p.R - R), abs(p.T - T), np.max(np.abs(p.w(x) - w(x)))))
        self.assertLess(errs[1][0], 1e-4)
        self.assertLess(errs[1][1], 1e-4)
        self.assertLess(errs[1][2], 1e-4)
        self.assertGreater(errs[0][0] / errs[1][0], 3.5)  # second order in h

    def test_floe_flexure_reference_numbers(self):
        # pins the numbers quoted in post/theory/README.md (N = 40)
        s = fpm.FloatingPlate.ice(1.0, 0.01, 0.5, 500e6, 0.3, 500.0, wavelength=1.0, N=40).summary()
        self.assertAlmostEqual(s["absR"], 0.5609, places=4)
        self.assertAlmostEqual(s["absT"], 0.8279, places=4)
        self.assertAlmostEqual(s["max_abs_w"], 0.9842, places=3)
        self.assertAlmostEqual(s["abs_mid_flexure"], 0.1036, places=3)

    def test_split_rigid_flexure(self):
        x = np.linspace(-0.5, 0.5, 101)
        w = (0.3 + 0.1j) + (0.2 - 0.4j) * x + 0.05 * np.cos(2 * math.pi * x)
        rigid, flex, (c0, c1) = fpm.split_rigid_flexure(x, w)
        # the remainder is orthogonal to 1 and x
        self.assertLess(abs(np.sum(flex)), 1e-12)
        self.assertLess(abs(np.sum(flex * x)), 1e-12)
        # fitting the complex amplitude = fitting every phase
        for ph in (0.0, 1.0, 2.5):
            real = (w * np.exp(-1j * ph)).real
            r2, f2, _ = fpm.split_rigid_flexure(x, real)
            np.testing.assert_allclose(f2, (flex * np.exp(-1j * ph)).real, atol=1e-14)

    def test_cli(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "p.csv")
            out = io.StringIO()
            with redirect_stdout(out):
                rc = fpm.main(["--N", "20", "--csv", path, "--points", "21"])
            self.assertEqual(rc, 0)
            self.assertIn("R = ", out.getvalue())
            data = np.loadtxt(path, delimiter=",", skiprows=1)
            self.assertEqual(data.shape, (21, 5))


def long_wave_plate(L, h, omega, D, m, rho=1000.0, g=G):
    """(R, T, w(x)) of the long-wave plate model (see the test above), x from the centre."""
    k0 = omega / math.sqrt(g * h)
    q = np.roots([D, 0, 0, 0, rho * g - m * omega ** 2, 0, -rho * omega ** 2 / h])
    P = D * q ** 4 + rho * g - m * omega ** 2  # pressure per unit w of each mode
    A = np.zeros((8, 8), dtype=complex)
    b = np.zeros(8, dtype=complex)
    for e, xe in enumerate((-L / 2, L / 2)):
        ex = np.exp(1j * q * xe)
        r = 4 * e
        A[r, :6] = (1j * q) ** 2 * ex  # w'' = 0
        A[r + 1, :6] = (1j * q) ** 3 * ex  # w''' = 0
        A[r + 2, :6] = P * ex  # pressure continuous: p = rho g eta outside
        A[r + 3, :6] = 1j * q * P * ex  # flux continuous: u ~ dp/dx
        if e == 0:  # eta = e^{i k0 x} + R e^{-i k0 x}
            A[r + 2, 6] = -rho * g * np.exp(-1j * k0 * xe)
            A[r + 3, 6] = 1j * k0 * rho * g * np.exp(-1j * k0 * xe)
            b[r + 2] = rho * g * np.exp(1j * k0 * xe)
            b[r + 3] = 1j * k0 * rho * g * np.exp(1j * k0 * xe)
        else:  # eta = T e^{i k0 x}
            A[r + 2, 7] = -rho * g * np.exp(1j * k0 * xe)
            A[r + 3, 7] = -1j * k0 * rho * g * np.exp(1j * k0 * xe)
    c = np.linalg.solve(A, b)
    return c[6], c[7], lambda x: np.exp(1j * np.outer(x, q)) @ c[:6]


if __name__ == "__main__":
    unittest.main()
