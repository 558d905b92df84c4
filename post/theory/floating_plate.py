"""Linear waves on a finite floating elastic plate in water of finite depth (2-D, plane).

References
  M. H. Meylan & V. A. Squire (1994), "The response of ice floes to ocean waves", J. Geophys.
    Res. 99(C1), 891-900: the thin-plate floe model, its free-edge conditions.
  A. L. Kohout & M. H. Meylan (2008), "An elastic plate model for wave attenuation and ice floe
    breaking in the marginal ice zone", J. Geophys. Res. 113, C09016: the eigenfunction matching
    method in finite depth followed here (open-water and plate-covered eigenfunction
    expansions, matching of potential and horizontal velocity at the edges by projection onto
    the open-water vertical modes, free-edge conditions closing the system).
  Fox & Squire (1994), Phil. Trans. R. Soc. A 347: the plate dispersion relation and its roots.

Problem (time dependence Re{. e^{-i omega t}}, x horizontal, z up, still surface z = 0,
flat bed z = -h, plate of length L on -L/2 <= x <= L/2). With alpha = omega^2/g,
beta = D/(rho_w g), gamma = m/rho_w (m = rho_i t the plate mass per area, D = E t^3/(12(1-nu^2))):

  Laplace in the water, phi_z = 0 on the bed,
  open water (|x| > L/2):   phi_z = alpha phi                              at z = 0,
  under the plate:          (beta d4/dx4 + 1 - gamma alpha) phi_z = alpha phi    at z = 0,
  free edges x = +-L/2:     w'' = 0 (no bending moment), w''' = 0 (no shear force),

where the plate deflection (positive UP) is w = i phi_z / omega at z = 0 (linearised
kinematics; the plate equation D w'''' - m omega^2 w = p, p = i omega rho_w phi - rho_w g w,
gives the condition above). Incident wave from the left, elevation e^{i k0 x} (unit amplitude).

Draft: the plate is taken to lie on the mean surface, z = 0, and the water depth under it is
h (the draft rho_i t / rho_w, 5 mm for the flexure case, is neglected in the water depth and in
the matching interval): the usual linear simplification (Meylan & Squire 1994; Kohout & Meylan
2008).

Eigenfunctions: in every region phi = sum_n c_n e^{+-i k_n x} cosh(k_n (z+h)) / cosh(k_n h).
Open water: k tanh(kh) = alpha, roots k_0 > 0 and k_n = i kappa_n (kappa_n tan(kappa_n h) =
-alpha, kappa_n h in ((n-1/2) pi, n pi)). Plate: (beta k^4 + 1 - gamma alpha) k tanh(kh) = alpha,
roots: one real k_p > 0, one complex k_c in the open first quadrant (with -conj(k_c), both with
Im > 0, so e^{i k x} decays towards +x), and imaginary i kappa_n with kappa_n h in
((n-1/2) pi, n pi). All are taken with Im k >= 0 (real ones positive) so e^{i k x} is the
right-going/decaying and e^{-i k x} the left-going one. Truncation: N evanescent open-water
modes, N + 3 plate modes (real, the complex pair, N imaginary), 4N + 8 unknowns: 2(N+1)
matching projections at each edge and 2 free-edge conditions at each edge. Every exponential
is written relative to the edge it decays away from, so no term overflows for long plates.

The vertical integrals are closed-form (no quadrature): for modes a, b,
  int_{-h}^0 cosh(a(z+h)) cosh(b(z+h)) dz / (cosh(ah) cosh(bh)) = (a tanh ah - b tanh bh)/(a^2 - b^2)
and a tanh(ah) is alpha for an open-water mode and alpha / (beta a^4 + 1 - gamma alpha) for a
plate mode (the dispersion relations), so the projections need no hyperbolic functions at all;
the open-water norms are N_j = [h (k_j^2 - alpha^2) + alpha] / (2 k_j^2).

Outputs (all per unit incident amplitude, phases referenced to the plate centre x = 0):
R, T with eta = e^{i k0 x} + R e^{-i k0 x} (x < -L/2), eta = T e^{i k0 x} (x > L/2);
w(x) the complex plate deflection (positive up): the vertical motion at x is
Re{a w(x) e^{-i omega t}} for an incident amplitude a. split_rigid_flexure() splits w into the
least-squares straight line over the plate (heave + pitch: the rigid motion) and the remainder
(the flexure), as the simulator defines flexure.

Validity: requires 1 - gamma alpha > 0 (m omega^2 < rho_w g, true for any floe of interest)
and the standard root structure above (checked: an error is raised otherwise).

Measured checks: post/tests/test_floating_plate.py and post/theory/README.md.
"""

import argparse
import cmath
import csv
import math
import sys

import numpy as np
from scipy.optimize import brentq

try:  # imported as part of the package (post/ on sys.path) ...
    from .linear_floe import wavenumber
    from .beam_on_foundation import plate_rigidity
except ImportError:  # ... or run as a script from post/theory/
    from linear_floe import wavenumber
    from beam_on_foundation import plate_rigidity

GRAVITY = 9.81


# ---------------------------------------------------------------------------------------------
# Dispersion relations and their roots
# ---------------------------------------------------------------------------------------------

def _imaginary_roots(s_of, h, N):
    """kappa_1..kappa_N of kappa tan(kappa h) = -s(kappa) with s > 0, one in each interval
    ((n - 1/2) pi/h, n pi/h). Written for the offset from the interval's right end,
    kappa h = n pi - delta, delta in (0, pi/2]: the equation becomes
    G(delta) = kappa sin(delta) - s(kappa) cos(delta) = 0, kappa = (n pi - delta)/h,
    with G(0) = -s < 0 and G(pi/2) = kappa > 0. In this form the root stays resolved when it
    lies within round-off of n pi/h (stiff plates: s ~ alpha/(beta kappa^4) -> 0), where the
    plain kappa sin(kappa h) + s cos(kappa h) would lose its sign change."""
    out = []
    for n in range(1, N + 1):
        def G(d, n=n):
            q = (n * math.pi - d) / h
            return q * math.sin(d) - s_of(q) * math.cos(d)
        d = brentq(G, 0.0, 0.5 * math.pi, xtol=1e-300, rtol=1e-15, maxiter=500)
        out.append((n * math.pi - d) / h)
    return np.array(out)


def open_water_roots(alpha, h, N):
    """[k_0, i kappa_1, ..., i kappa_N] of k tanh(kh) = alpha (alpha = omega^2/g).

    kappa_n solves kappa tan(kappa h) = -alpha in ((n - 1/2) pi/h, n pi/h), where kappa tan
    increases monotonically from -inf to 0: exactly one root per interval (_imaginary_roots)."""
    k0 = wavenumber(math.sqrt(alpha * GRAVITY), h, GRAVITY)
    return np.concatenate(([complex(k0)], 1j * _imaginary_roots(lambda q: alpha, h, N)))


class PlateDispersion:
    """(beta k^4 + c) k tanh(kh) = alpha, c = 1 - gamma alpha, and its roots."""

    def __init__(self, alpha, beta, gamma, h):
        self.alpha, self.beta, self.gamma, self.h = alpha, beta, gamma, h
        self.c = 1.0 - gamma * alpha
        if self.c <= 0.0:
            raise ValueError(f"plate too heavy for this frequency: 1 - m omega^2/(rho_w g) = "
                             f"{self.c:.3g} <= 0 (not supported)")

    def s(self, k):
        """k tanh(kh) of a plate root, from the dispersion relation: alpha / (beta k^4 + c)."""
        return self.alpha / (self.beta * k ** 4 + self.c)

    def residual(self, k):
        """Entire, overflow-free form for Re k >= 0: the relation times 2 cosh(kh) e^{-kh},
        F(k) = (beta k^4 + c) k (1 - E) - alpha (1 + E), E = e^{-2kh}; and F'(k)."""
        b, c, a, h = self.beta, self.c, self.alpha, self.h
        E = cmath.exp(-2.0 * k * self.h)
        p = b * k ** 4 + c
        f = p * k * (1.0 - E) - a * (1.0 + E)
        df = (5.0 * b * k ** 4 + c) * (1.0 - E) + 2.0 * h * E * (p * k + a)
        return f, df

    def scale(self, k):
        """Size of the terms of F, to judge a residual."""
        return abs(self.beta * k ** 4 + self.c) * abs(k) + self.alpha

    def real_root(self):
        """The positive real root: F is -2 alpha at k = 0 and grows without bound; it is the
        only sign change (k tanh kh increases, alpha/(beta k^4 + c) decreases)."""
        f = lambda k: self.residual(k)[0].real
        hi = max(self.alpha, 1.0 / self.h)
        while f(hi) <= 0.0:
            hi *= 2.0
        return brentq(f, 0.0, hi, xtol=1e-15 * hi, rtol=1e-15, maxiter=200)

    def newton(self, k, iters=100):
        """Damped Newton from k; returns (k, converged). Steps longer than |k|/2 are shortened
        (keeps iterates from jumping across the plane), and an iterate that strays into
        Re k < 0 is reflected (-k is a root whenever k is: the relation is even in k)."""
        for _ in range(iters):
            f, df = self.residual(k)
            if df == 0:
                return k, False
            step = f / df
            if abs(step) > 0.5 * abs(k):
                step *= 0.5 * abs(k) / abs(step)
            k = k - step
            if k.real < 0:
                k = complex(-k.real, k.imag)
            if abs(step) <= 1e-13 * abs(k):
                break
        f, _ = self.residual(k)
        return k, abs(f) <= 1e-10 * self.scale(k)

    def _converged_complex(self, seeds, found):
        for s in seeds:
            k, ok = self.newton(s)
            if not ok:
                continue
            # the quartet +-k_c, +-conj(k_c) all map to the first-quadrant member
            k = complex(abs(k.real), abs(k.imag))
            if k.real <= 1e-8 * abs(k) or k.imag <= 1e-8 * abs(k):
                continue  # converged onto the real or the imaginary axis
            if all(abs(k - q) > 1e-8 * abs(k) for q in found):
                found.append(k)
        return found

    def complex_root(self):
        """The root in the open first quadrant (one of the quartet +-k_c, +-conj(k_c)).

        Starting points: the deep-water limit (tanh -> 1) gives the quintic
        beta k^5 + c k - alpha = 0, the shallow limit (tanh kh -> kh) the cubic in k^2
        beta h q^3 + c h q - alpha = 0; their complex roots seed Newton's method. Only if they
        do not give exactly one distinct root off both axes, a coarse grid search of |F| over
        the first quadrant adds seeds. Exactly one root is expected (post/tests check it with
        the argument principle); anything else raises."""
        b, c, a, h = self.beta, self.c, self.alpha, self.h
        seeds = list(np.roots([b, 0, 0, 0, c, -a]))
        seeds += [cmath.sqrt(q) for q in np.roots([b * h, 0, c * h, -a])]
        seeds = [complex(abs(s.real), abs(s.imag)) for s in seeds if abs(s.imag) > 1e-9 * abs(s)]
        found = self._converged_complex(seeds, [])
        if len(found) != 1:
            rmax = 3.0 * max([abs(s) for s in seeds] + [self.real_root(), 1.0 / h])
            xs = np.linspace(0.02, 1.0, 40) * rmax
            grid = [complex(x, y) for x in xs for y in xs]
            vals = [abs(self.residual(z)[0]) / self.scale(z) for z in grid]
            found = self._converged_complex([grid[i] for i in np.argsort(vals)[:8]], found)
        if len(found) != 1:
            raise RuntimeError(f"plate dispersion: expected one complex root in the first "
                               f"quadrant, found {found} (alpha={a}, beta={b}, gamma="
                               f"{self.gamma}, h={h}): unsupported root structure")
        return found[0]

    def imaginary_roots(self, N):
        """kappa_1..kappa_N with i kappa a root: kappa tan(kappa h) = -s, s = alpha /
        (beta kappa^4 + c) > 0, a sign change in each ((n - 1/2) pi/h, n pi/h)
        (_imaginary_roots). A sampled sign count in the first intervals guards against extra
        roots there (which would mean the complex quartet had reached the imaginary axis)."""
        h = self.h
        s_of = lambda q: self.alpha / (self.beta * q ** 4 + self.c)
        for n in range(1, min(N, 3) + 1):
            d = np.linspace(0.0, 0.5 * math.pi, 401)[1:-1]
            q = (n * math.pi - d) / h
            v = q * np.sin(d) - s_of(q) * np.cos(d)
            if np.count_nonzero(np.diff(np.sign(v))) > 1:
                raise RuntimeError(f"plate dispersion: more than one imaginary root in "
                                   f"interval {n}: unsupported root structure")
        return _imaginary_roots(s_of, h, N)

    def roots(self, N):
        """[k_p, k_c, -conj(k_c), i kappa_1, ..., i kappa_N], all with Im >= 0."""
        kc = self.complex_root()
        return np.concatenate(([complex(self.real_root()), kc, -kc.conjugate()],
                               1j * self.imaginary_roots(N)))


# ---------------------------------------------------------------------------------------------
# The scattering problem
# ---------------------------------------------------------------------------------------------

class FloatingPlate:
    """Finite floating elastic plate, length L, in depth h, regular wave of angular frequency
    omega from the left. Build with FloatingPlate(L, h, omega, D, m) or FloatingPlate.ice(...).

    Attributes after construction: R, T (complex, per unit incident amplitude, referenced to
    the plate centre), k0 (open-water wavenumber), kp (plate roots), N. Methods: w(x) (x from the
    plate centre, -L/2 <= x <= L/2), split_rigid_flexure(x), summary()."""

    def __init__(self, L, h, omega, D, m, N=40, rho_w=1000.0, g=GRAVITY):
        self.L, self.h, self.omega, self.D, self.m = float(L), float(h), float(omega), float(D), float(m)
        self.N, self.rho_w, self.g = int(N), float(rho_w), float(g)
        self.alpha = omega * omega / g
        self.beta = D / (rho_w * g)
        self.gamma = m / rho_w
        self.disp = PlateDispersion(self.alpha, self.beta, self.gamma, self.h)
        self.k = open_water_roots(self.alpha, self.h, self.N)  # open water, N + 1
        self.kp = self.disp.roots(self.N)  # plate, N + 3
        self.k0 = self.k[0].real
        self._solve()

    @classmethod
    def ice(cls, L, t, h, E, nu, rho_i, omega=None, period=None, wavelength=None, N=40,
            rho_w=1000.0, g=GRAVITY):
        """A plate of thickness t [m], Young's modulus E [Pa], Poisson ratio nu and density
        rho_i: D = E t^3/(12(1 - nu^2)), m = rho_i t. Give omega, period or wavelength (the
        open-water wavelength in depth h)."""
        if omega is None:
            if period is not None:
                omega = 2.0 * math.pi / period
            elif wavelength is not None:
                k = 2.0 * math.pi / wavelength
                omega = math.sqrt(g * k * math.tanh(k * h))
            else:
                raise ValueError("FloatingPlate.ice: give omega, period or wavelength")
        return cls(L, h, omega, plate_rigidity(E, t, nu), rho_i * t, N, rho_w, g)

    def _solve(self):
        N, h, a = self.N, self.h, self.alpha
        k = self.k  # open water, M0 = N + 1
        kp = self.kp  # plate, M = N + 3
        M0, M = len(k), len(kp)
        s = self.disp.s(kp)  # kp tanh(kp h)
        # (s_m - alpha) without cancellation when the plate modes approach the open-water ones
        s_minus_a = a * (self.gamma * a - self.beta * kp ** 4) / (self.beta * kp ** 4 + self.disp.c)
        C = s_minus_a[:, None] / (kp[:, None] ** 2 - k[None, :] ** 2)  # C[m, j] = <g_m, f_j>
        Nj = (h * (k ** 2 - a * a) + a) / (2.0 * k ** 2)  # <f_j, f_j>
        E = np.exp(1j * kp * self.L)  # |E| <= 1: a mode across the whole plate
        A = np.zeros((2 * M, 2 * M), dtype=complex)
        rhs = np.zeros(2 * M, dtype=complex)
        # Left edge (x = -L/2): potential and velocity matched, reflected amplitudes eliminated
        #   sum_m C_mj [(k_j + kp_m) A_m + (k_j - kp_m) E_m B_m] = 2 k_0 N_0 delta_j0
        for j in range(M0):
            A[j, :M] = C[:, j] * (k[j] + kp)
            A[j, M:] = C[:, j] * (k[j] - kp) * E
        rhs[0] = 2.0 * k[0] * Nj[0]
        # Right edge (x = +L/2), transmitted amplitudes eliminated
        #   sum_m C_mj [(kp_m - k_j) E_m A_m - (kp_m + k_j) B_m] = 0
        for j in range(M0):
            A[M0 + j, :M] = C[:, j] * (kp - k[j]) * E
            A[M0 + j, M:] = -C[:, j] * (kp + k[j])
        # Free edges: w'' = 0, w''' = 0 with w ~ sum s_m (A_m e^{i kp (x + L/2)} + B_m e^{-i kp (x - L/2)})
        r = 2 * M0
        A[r, :M], A[r, M:] = s * kp ** 2, s * kp ** 2 * E          # w''(-L/2)
        A[r + 1, :M], A[r + 1, M:] = s * kp ** 3, -s * kp ** 3 * E  # w'''(-L/2)
        A[r + 2, :M], A[r + 2, M:] = s * kp ** 2 * E, s * kp ** 2   # w''(+L/2)
        A[r + 3, :M], A[r + 3, M:] = s * kp ** 3 * E, -s * kp ** 3  # w'''(+L/2)
        scale = np.abs(A).max(axis=1)
        sol = np.linalg.solve(A / scale[:, None], rhs / scale)
        self.cond = np.linalg.cond(A / scale[:, None])
        self.A_coef, self.B_coef = sol[:M], sol[M:]
        self._s = s
        # Reflected / transmitted amplitudes of every open-water mode (edge-referenced)
        R_edge = (C.T @ (self.A_coef + self.B_coef * E)) / Nj
        R_edge[0] -= 1.0
        T_edge = (C.T @ (self.A_coef * E + self.B_coef)) / Nj
        self.R_modes, self.T_modes = R_edge, T_edge
        # Centre-referenced: incident e^{i k0 (x + L/2)} at the left edge is e^{i k0 L/2} e^{i k0 x}
        shift = np.exp(-1j * self.k0 * self.L)
        self.R = complex(R_edge[0] * shift)
        self.T = complex(T_edge[0] * shift)

    def w(self, x):
        """Complex deflection (positive up) per unit incident amplitude at x (from the plate
        centre, array), phase referenced to the incident wave crest at the centre at t = 0:
        vertical motion Re{a w(x) e^{-i omega t}}. w = phi_z/alpha in elevation units."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        l = 0.5 * self.L
        if np.any(np.abs(x) > l * (1 + 1e-12)):
            raise ValueError("FloatingPlate.w: x outside the plate [-L/2, L/2]")
        kp = self.kp[None, :]
        X = x[:, None]
        modes = (self.A_coef[None, :] * np.exp(1j * kp * (X + l))
                 + self.B_coef[None, :] * np.exp(-1j * kp * (X - l)))
        return (modes @ self._s) / self.alpha * np.exp(-1j * self.k0 * l)

    def wx(self, x, n=1):
        """n-th x-derivative of w (for the edge conditions and the curvature)."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        l = 0.5 * self.L
        kp = self.kp[None, :]
        X = x[:, None]
        modes = (self.A_coef[None, :] * (1j * kp) ** n * np.exp(1j * kp * (X + l))
                 + self.B_coef[None, :] * (-1j * kp) ** n * np.exp(-1j * kp * (X - l)))
        return (modes @ self._s) / self.alpha * np.exp(-1j * self.k0 * l)

    def eta_open(self, x):
        """Free-surface elevation in open water (|x| >= L/2), propagating plus evanescent."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        l = 0.5 * self.L
        out = np.zeros(x.shape, dtype=complex)
        left, right = x <= -l, x >= l
        ref = np.exp(-1j * self.k0 * l)
        out[left] = (np.exp(1j * self.k0 * (x[left] + l))
                     + np.exp(-1j * np.outer(x[left] + l, self.k)) @ self.R_modes) * ref
        out[right] = (np.exp(1j * np.outer(x[right] - l, self.k)) @ self.T_modes) * ref
        return out

    def plate_grid(self, n=1000):
        """n uniformly spaced points at the centres of n equal cells of the plate (like a row of
        particles): the sampling for least-squares fits over the whole plate."""
        return (np.arange(n) + 0.5) / n * self.L - 0.5 * self.L

    def split_rigid_flexure(self, x=None):
        """(x, w, rigid, flexure) with rigid the least-squares line over the samples x (default
        plate_grid()), flexure = w - rigid. See split_rigid_flexure()."""
        x = self.plate_grid() if x is None else np.asarray(x, dtype=float)
        w = self.w(x)
        rigid, flex, _ = split_rigid_flexure(x, w)
        return x, w, rigid, flex

    def heave_pitch(self, n=1000):
        """Complex heave (rigid vertical motion at the centre) and pitch (slope, rad, positive
        counter-clockwise = w increasing with x) of the best-fit line, per unit amplitude."""
        x = self.plate_grid(n)
        _, _, (c0, c1) = split_rigid_flexure(x, self.w(x))
        return c0, c1

    def summary(self, n=1000):
        x, w, rigid, flex = self.split_rigid_flexure(self.plate_grid(n))
        heave, pitch = self.heave_pitch(n)
        # flexure at the centre: the fitted line's value at x = xbar = 0 is the heave
        mid = complex(self.w(0.0)[0] - heave)
        return {
            "R": self.R, "T": self.T, "absR": abs(self.R), "absT": abs(self.T),
            "energy_error": abs(self.R) ** 2 + abs(self.T) ** 2 - 1.0,
            "max_abs_w": float(np.max(np.abs(self.w(np.linspace(-self.L / 2, self.L / 2, 2001))))),
            "heave": heave, "pitch": pitch,
            "mid_flexure": mid, "abs_mid_flexure": abs(mid),
            "max_abs_flexure": float(np.max(np.abs(flex))),
            "k0": self.k0, "wavelength": 2 * math.pi / self.k0, "period": 2 * math.pi / self.omega,
            "kp": complex(self.kp[0]), "kc": complex(self.kp[1]), "N": self.N, "cond": self.cond,
        }


def split_rigid_flexure(x, w, weights=None):
    """Least-squares split of a (complex, or real) vertical displacement w(x) sampled at x into
    the rigid part c0 + c1 (x - xbar) and the remainder (the flexure).

    Fitting the complex amplitudes is the same as fitting Re{w e^{-i omega t}} at every phase,
    because least squares is linear: the rigid line of the complex w is the rigid line at each
    instant. xbar is the (weighted) mean of x, so c0 is the rigid motion there (for a uniform
    plate the centre: heave) and c1 the slope (pitch). Returns (rigid, flexure, (c0, c1))."""
    x = np.asarray(x, dtype=float)
    w = np.asarray(w)
    wt = np.ones_like(x) if weights is None else np.asarray(weights, dtype=float)
    xbar = np.sum(wt * x) / np.sum(wt)
    d = x - xbar
    c0 = np.sum(wt * w) / np.sum(wt)
    c1 = np.sum(wt * d * w) / np.sum(wt * d * d)
    rigid = c0 + c1 * d
    return rigid, w - rigid, (c0, c1)


def convergence_table(make, Ns=(5, 10, 20, 40, 80)):
    """[(N, R, T, |w(0)|, |mid flexure|)] for plates make(N): shows convergence in N."""
    rows = []
    for N in Ns:
        p = make(N)
        s = p.summary(400)
        rows.append((N, p.R, p.T, abs(p.w(0.0)[0]), s["abs_mid_flexure"]))
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Finite floating elastic plate in finite depth (Kohout & Meylan 2008 "
                    "eigenfunction matching): R, T, plate motion and flexure per unit incident "
                    "amplitude; writes a CSV of x, |w|, phase, |flexure|.")
    parser.add_argument("--L", type=float, default=1.0, help="plate length [m] (default 1)")
    parser.add_argument("--t", type=float, default=0.01, help="thickness [m] (default 0.01)")
    parser.add_argument("--E", type=float, default=500e6, help="Young's modulus [Pa]")
    parser.add_argument("--nu", type=float, default=0.3, help="Poisson ratio (default 0.3)")
    parser.add_argument("--rho-i", type=float, default=500.0, help="plate density [kg/m^3]")
    parser.add_argument("--rho-w", type=float, default=1000.0, help="water density [kg/m^3]")
    parser.add_argument("--g", type=float, default=GRAVITY, help="gravity [m/s^2]")
    parser.add_argument("--h", type=float, default=0.5, help="water depth [m] (default 0.5)")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--period", type=float, help="wave period [s]")
    group.add_argument("--wavelength", type=float,
                       help="open-water wavelength [m] (default 1 if no period is given)")
    parser.add_argument("--N", type=int, default=40, help="evanescent modes (default 40)")
    parser.add_argument("--points", type=int, default=201, help="CSV points along the plate")
    parser.add_argument("--csv", default="floating_plate.csv", help="CSV file to write")
    parser.add_argument("--convergence", action="store_true", help="also print R, T against N")
    args = parser.parse_args(argv)
    wavelength = args.wavelength if (args.wavelength or args.period) else 1.0
    make = lambda N: FloatingPlate.ice(args.L, args.t, args.h, args.E, args.nu, args.rho_i,
                                       period=args.period, wavelength=wavelength if not args.period else None,
                                       N=N, rho_w=args.rho_w, g=args.g)
    plate = make(args.N)
    s = plate.summary()
    print(f"plate L = {args.L} m, t = {args.t} m, E = {args.E:g} Pa, nu = {args.nu}, rho_i = "
          f"{args.rho_i}; D = {plate.D:.6g} N m, m = {plate.m:.6g} kg/m^2; depth h = {args.h} m")
    print(f"wave: period {s['period']:.6g} s, omega {plate.omega:.6g} rad/s, open-water k0 = "
          f"{plate.k0:.6g} 1/m (wavelength {s['wavelength']:.6g} m), k0 L = {plate.k0 * args.L:.4g}")
    print(f"plate roots: real {s['kp'].real:.6g} 1/m, complex {s['kc']:.6g} 1/m; N = {args.N}, "
          f"cond = {s['cond']:.3g}")
    print(f"R = {s['R']:.6f}  |R| = {s['absR']:.6f}")
    print(f"T = {s['T']:.6f}  |T| = {s['absT']:.6f}")
    print(f"|R|^2 + |T|^2 - 1 = {s['energy_error']:.2e}")
    print(f"max |w| along the plate = {s['max_abs_w']:.6f} (per unit incident amplitude)")
    print(f"heave |w_rigid(0)| = {abs(s['heave']):.6f}, pitch |slope| = {abs(s['pitch']):.6f} "
          f"rad/m of amplitude (k0 = {plate.k0:.4g})")
    print(f"mid-plate flexure amplitude = {s['abs_mid_flexure']:.6e}, max |flexure| = "
          f"{s['max_abs_flexure']:.6e} (per unit incident amplitude)")
    if args.convergence:
        print("convergence in N:  N, R, T, |w(0)|, |flexure(0)|")
        for N, R, T, w0, f0 in convergence_table(make, (5, 10, 20, 40, 80)):
            print(f"  {N:3d}  {R:.8f}  {T:.8f}  {w0:.8f}  {f0:.8e}")
    x = np.linspace(-args.L / 2, args.L / 2, args.points)
    w = plate.w(x)
    _, flex, _ = split_rigid_flexure(x, w)
    # the flexure on the CSV points uses the fit over the same points (uniform, end points
    # included); the mid-plate value printed above uses the dense cell-centred grid.
    with open(args.csv, "w", newline="", encoding="utf-8") as f:
        out = csv.writer(f)
        out.writerow(["x", "abs_w", "phase_w", "abs_flexure", "phase_flexure"])
        for xi, wi, fi in zip(x, w, flex):
            out.writerow([f"{xi:.9g}", f"{abs(wi):.9e}", f"{cmath.phase(wi):.9f}",
                          f"{abs(fi):.9e}", f"{cmath.phase(fi):.9f}"])
    print(f"wrote {args.csv} (x from the plate centre [m], |w|, phase [rad], |flexure|, phase)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
