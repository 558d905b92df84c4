"""Finite free-free beam on an elastic (Winkler) foundation under a line load.

Reference: M. Hetenyi (1946), "Beams on Elastic Foundation", University of Michigan Press:
the differential equation EI d4y/dx4 = -k y and its general solution
y = e^{lx}(C1 cos lx + C2 sin lx) + e^{-lx}(C3 cos lx + C4 sin lx), l = (k / 4EI)^(1/4);
the infinite beam under a concentrated load, w = P l / (2k) e^{-l|x|}(cos lx + sin l|x|);
and the finite beam with free ends (equation numbers are not quoted here: the formulas are
restated and each one is checked in the tests). For a floating ice strip (a plane-strain plate per
metre of span) the foundation is the water's buoyancy, k = rho_w g, and EI becomes the plate
rigidity D = E t^3 / (12 (1 - nu^2)).

Problem solved (per metre of span, x along the beam, 0 <= x <= L):

    D w'''' + k w = P delta(x - a),     w'' = w''' = 0 at x = 0 and x = L (free ends),

with w POSITIVE DOWNWARD (into the foundation) and P > 0 a downward line load [N/m], so
w > 0 under the load. [P] = N per metre of span, [k] = Pa/m = N/m^3, [D] = N m.

Method: instead of Hetenyi's closed-form tables, a boundary-value solve that is exact and well
conditioned for any lambda L. On each side of the load the deflection is a combination of the
four homogeneous solutions, written relative to the segment's own ends so that every basis
function is bounded by 1 on its segment (no e^{lambda L} overflow for long beams):

    w = Re/Im[ e^{(-1+i) u} ] and Re/Im[ e^{(-1+i) v} ],   u = lambda (x - x_l), v = lambda (x_r - x),

i.e. e^{-u}(cos u, sin u) decaying away from the left end and e^{-v}(cos v, sin v) away from the
right end. Eight unknowns: two free-end conditions at each end, continuity of w, w', w'' at the
load and the shear jump D (w'''(a+) - w'''(a-)) = P (integrating the equation across the
delta). A load at an end (a = 0 or L) leaves one segment with w''' = +-P/D at that end.

Closed form kept for testing: Hetenyi's centre deflection of the free-free beam under a central
load, w(L/2) = (P lambda / 2k) (cosh lambda L + cos lambda L + 2) / (sinh lambda L + sin lambda L).

Limits (tested in post/tests/test_beam_on_foundation.py): lambda L >> 1 gives the infinite-beam
profile; lambda L << 1 gives the rigid-beam answer w = P/(kL) + 12 P (a - L/2)(x - L/2)/(k L^3);
equilibrium  integral k w dx = P  (computed analytically here).
"""

import argparse
import csv
import math
import sys

import numpy as np

_Q = -1.0 + 1.0j  # the exponent of the decaying homogeneous solution e^{(-1+i) u}


def plate_rigidity(E, t, nu):
    """Plane-strain flexural rigidity per metre of span D = E t^3 / (12 (1 - nu^2)) [N m]."""
    return E * t ** 3 / (12.0 * (1.0 - nu * nu))


def characteristic_lambda(D, k):
    """lambda = (k / (4 D))^(1/4) [1/m]: Hetenyi's l; 1/lambda is the decay length of a load's
    influence."""
    return (k / (4.0 * D)) ** 0.25


def infinite_beam(x, P, D, k, a=0.0):
    """Deflection of an infinite beam under P at x = a (Hetenyi), positive down:
    w = P lambda / (2k) e^{-lambda r}(cos lambda r + sin lambda r), r = |x - a|."""
    lam = characteristic_lambda(D, k)
    r = lam * np.abs(np.asarray(x, dtype=float) - a)
    return P * lam / (2.0 * k) * np.exp(-r) * (np.cos(r) + np.sin(r))


def hetenyi_centre_deflection(P, D, k, L):
    """Closed-form centre deflection of the free-free beam with a central load (Hetenyi ch. IV),
    positive down. Written with e^{-lambda L} factored out so it stays finite for long beams."""
    lam = characteristic_lambda(D, k)
    z = lam * L
    e = math.exp(-z)
    # (cosh z + cos z + 2) / (sinh z + sin z) with numerator and denominator times 2 e^{-z}
    num = 1.0 + e * e + 2.0 * e * (math.cos(z) + 2.0)
    den = 1.0 - e * e + 2.0 * e * math.sin(z)
    return P * lam / (2.0 * k) * num / den


class FreeBeamOnFoundation:
    """Solution of D w'''' + k w = P delta(x - a) on 0 <= x <= L with free ends (w down positive).

    FreeBeamOnFoundation(L, D, k, P, a=None): a defaults to L/2. Evaluate with .w(x) (and
    .derivative(x, n)); .total_reaction() is integral k w dx (= P)."""

    def __init__(self, L, D, k, P, a=None):
        if L <= 0 or D <= 0 or k <= 0:
            raise ValueError("FreeBeamOnFoundation: L, D and k must be > 0")
        self.L, self.D, self.k, self.P = float(L), float(D), float(k), float(P)
        self.a = 0.5 * self.L if a is None else float(a)
        if not 0.0 <= self.a <= self.L:
            raise ValueError(f"FreeBeamOnFoundation: load position a = {a} outside [0, {L}]")
        self.lam = characteristic_lambda(self.D, self.k)
        # Segments [x_l, x_r] on either side of the load; a load at an end leaves one.
        edges = [0.0, self.a, self.L]
        self.segments = [(edges[i], edges[i + 1]) for i in range(2) if edges[i + 1] > edges[i]]
        self.coef = self._solve()

    # Basis: for a segment, 4 functions b_j(x); the n-th x-derivative of each, as a row.
    def _basis(self, seg, x, n):
        xl, xr = seg
        lam = self.lam
        eu = (lam * _Q) ** n * np.exp(_Q * lam * (x - xl))  # d^n/dx^n e^{Q lam (x - xl)}
        ev = (-lam * _Q) ** n * np.exp(_Q * lam * (xr - x))  # d^n/dx^n e^{Q lam (xr - x)}
        return np.array([eu.real, eu.imag, ev.real, ev.imag])

    def _solve(self):
        nseg = len(self.segments)
        A = np.zeros((4 * nseg, 4 * nseg))
        b = np.zeros(4 * nseg)
        row = 0
        first, last = self.segments[0], self.segments[-1]
        # Free left end: w'' = 0, w''' = 0 (a load right at the end: w''' = P/D there).
        for n in (2, 3):
            A[row, 0:4] = self._basis(first, 0.0, n)
            if n == 3 and self.a == 0.0:
                b[row] = self.P / self.D
            row += 1
        j = 4 * (nseg - 1)
        for n in (2, 3):
            A[row, j:j + 4] = self._basis(last, self.L, n)
            if n == 3 and self.a == self.L:
                b[row] = -self.P / self.D
            row += 1
        if nseg == 2:
            # At the load: w, w', w'' continuous, w''' jumps by P/D.
            for n in range(4):
                A[row, 0:4] = -self._basis(first, self.a, n)
                A[row, 4:8] = self._basis(last, self.a, n)
                if n == 3:
                    b[row] = self.P / self.D
                row += 1
        # Scale rows so each derivative order weighs alike (the n-th derivative carries lam^n).
        scale = np.abs(A).max(axis=1)
        return np.linalg.solve(A / scale[:, None], b / scale)

    def derivative(self, x, n=0):
        """n-th derivative of w at x (array), 0 <= x <= L."""
        scalar = np.ndim(x) == 0
        x = np.atleast_1d(np.asarray(x, dtype=float))
        out = np.zeros_like(x)
        for i, seg in enumerate(self.segments):
            last = i == len(self.segments) - 1
            mask = (x >= seg[0]) & ((x <= seg[1]) if last else (x < seg[1]))
            if np.any(mask):
                out[mask] = self.coef[4 * i:4 * i + 4] @ self._basis(seg, x[mask], n)
        return float(out[0]) if scalar else out

    def w(self, x):
        """Deflection at x, positive downward [m]."""
        return self.derivative(x, 0)

    def total_reaction(self):
        """integral_0^L k w dx, exactly: the antiderivative of e^{Q lam (x - xl)} is itself over
        Q lam (and of e^{Q lam (xr - x)}, minus itself over Q lam)."""
        lam, total = self.lam, 0.0
        for i, (xl, xr) in enumerate(self.segments):
            c = self.coef[4 * i:4 * i + 4]
            iu = (np.exp(_Q * lam * (xr - xl)) - 1.0) / (_Q * lam)
            iv = (1.0 - np.exp(_Q * lam * (xr - xl))) / (-_Q * lam)
            total += c[0] * iu.real + c[1] * iu.imag + c[2] * iv.real + c[3] * iv.imag
        return self.k * total

    def centre_deflection(self):
        return self.w(0.5 * self.L)

    def load_point_deflection(self):
        return self.w(self.a)


def floating_strip(E, nu, t, L, P, rho_w=1000.0, g=9.81, a=None):
    """A floating elastic strip of thickness t, length L under a line load P (N/m, downward
    positive) at x = a: the beam with D = E t^3/(12(1-nu^2)) and k = rho_w g."""
    return FreeBeamOnFoundation(L, plate_rigidity(E, t, nu), rho_w * g, P, a)


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Free-free beam on a Winkler foundation (Hetenyi 1946): a floating strip "
                    "under a line load. Prints the deflection and writes a CSV profile "
                    "(x from the strip's left end, w positive downward).")
    parser.add_argument("--E", type=float, required=True, help="Young's modulus [Pa]")
    parser.add_argument("--nu", type=float, required=True, help="Poisson ratio")
    parser.add_argument("--t", type=float, required=True, help="thickness [m]")
    parser.add_argument("--L", type=float, required=True, help="length [m]")
    parser.add_argument("--P", type=float, required=True,
                        help="line load [N per metre of span], positive downward")
    parser.add_argument("--a", type=float, default=None,
                        help="load position from the left end [m] (default L/2)")
    parser.add_argument("--rho-w", type=float, default=1000.0, help="water density [kg/m^3]")
    parser.add_argument("--g", type=float, default=9.81, help="gravity [m/s^2]")
    parser.add_argument("--points", type=int, default=201, help="profile points")
    parser.add_argument("--csv", default="beam_on_foundation.csv", help="profile CSV to write")
    args = parser.parse_args(argv)
    beam = floating_strip(args.E, args.nu, args.t, args.L, args.P, args.rho_w, args.g, args.a)
    x = np.linspace(0.0, args.L, args.points)
    w = beam.w(x)
    print(f"D = {beam.D:.6g} N m, k = {beam.k:.6g} Pa/m, lambda = {beam.lam:.6g} 1/m, "
          f"lambda L = {beam.lam * beam.L:.6g}")
    print(f"centre deflection w(L/2) = {beam.centre_deflection():.6e} m (positive down)")
    print(f"deflection under the load w(a = {beam.a:g}) = {beam.load_point_deflection():.6e} m")
    print(f"ends: w(0) = {w[0]:.6e} m, w(L) = {w[-1]:.6e} m; rigid sinkage P/(kL) = "
          f"{beam.P / (beam.k * beam.L):.6e} m; infinite beam P lambda/(2k) = "
          f"{beam.P * beam.lam / (2 * beam.k):.6e} m")
    print(f"equilibrium: integral k w dx / P - 1 = {beam.total_reaction() / beam.P - 1:.2e}")
    with open(args.csv, "w", newline="", encoding="utf-8") as f:
        out = csv.writer(f)
        out.writerow(["x", "w_down"])
        for xi, wi in zip(x, w):
            out.writerow([f"{xi:.9g}", f"{wi:.9e}"])
    print(f"wrote {args.csv}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
