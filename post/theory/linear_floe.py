"""Small-floe limits of linear (Airy) wave theory and the Stokes drift.

A floe much shorter than the wavelength and much lighter/thinner than the water column follows
the water surface: it heaves with the wave (heave RAO = 1), surges with the horizontal particle
excursion at the surface, and drifts with the mass-transport (Stokes) velocity. These are the
reference values of Zhang, Zheng & Ma (2019), Computers & Fluids 189, 46-59 (Z19) §5.2 for the
kinematics of the free floe (its Figs. 13-15).

Formulas (y measured up from the still surface, depth d, amplitude a, omega = 2 pi / T):

* Linear dispersion relation, finite depth: omega^2 = g k tanh(k d)
  (e.g. Dean & Dalrymple 1991, ch. 4); celerity c = omega / k.
* Particle excursions at the surface (linear theory): vertical a, horizontal a coth(k d)
  (the orbit ellipse has semi-axes a cosh k(y+d)/sinh kd and a sinh k(y+d)/sinh kd). Hence the
  small-floe surge RAO (horizontal over vertical amplitude) coth(k d) and heave RAO 1.
* Stokes drift, Z19 eq. (31) (its printed form is garbled; the standard second-order Lagrangian
  mean velocity, e.g. Dean & Dalrymple 1991 ch. 7, Longuet-Higgins 1953):
      u_s(y) = a^2 omega k cosh(2 k (y + d)) / (2 sinh^2(k d)),
  normalised by c: u_s / c = (k a)^2 cosh(2k(y+d)) / (2 sinh^2 kd).
  Limits at y = 0: deep water u_s -> a^2 omega k = (ka)^2 c; shallow water
  u_s -> (a/d)^2 c / 2 (with c -> sqrt(g d)).
* Closed tank (a flume with a wall or a piston at each end, Z19's and ours): the waves' mass
  transport Q = integral of u_s over the depth = a^2 omega / (2 tanh kd) cannot leave the tank,
  so once the waves are steady a mean Eulerian return current -Q/d flows back (uniform over the
  depth in inviscid theory: Longuet-Higgins 1953; Dean & Dalrymple 1991 ch. 7). A surface
  particle then drifts at u_s(0) - Q/d, the "closed-tank surface drift".

Units: SI throughout. No dependence on the rest of FloeSPH; numpy only.
"""

import math

import numpy as np

GRAVITY = 9.81


def wavenumber(omega=None, depth=None, gravity=GRAVITY, period=None):
    """Positive real root k of omega^2 = g k tanh(k d) (finite depth d > 0, or d = inf).

    Give omega or period. Newton's method on F(k) = k tanh(kd) - omega^2/g from the explicit
    approximation of Fenton & McKee (1990), k0 = (omega^2/g) / tanh((omega sqrt(d/g))^(3/2))^(2/3),
    which is within ~1 % of the root at every depth, so a few Newton steps reach round-off."""
    if omega is None:
        if period is None:
            raise ValueError("wavenumber: give omega or period")
        omega = 2.0 * math.pi / period
    if omega <= 0.0:
        raise ValueError("wavenumber: omega must be > 0")
    alpha = omega * omega / gravity
    if depth is None or math.isinf(depth):
        return alpha
    if depth <= 0.0:
        raise ValueError("wavenumber: depth must be > 0")
    k = alpha / math.tanh((omega * math.sqrt(depth / gravity)) ** 1.5) ** (2.0 / 3.0)
    for _ in range(50):
        th = math.tanh(k * depth)
        f = k * th - alpha
        df = th + k * depth * (1.0 - th * th)
        step = f / df
        k -= step
        if abs(step) <= 1e-15 * k:
            break
    return k


def omega_from_wavenumber(k, depth, gravity=GRAVITY):
    """omega = sqrt(g k tanh(k d)): the inverse of wavenumber()."""
    return math.sqrt(gravity * k * math.tanh(k * depth))


class LinearWave:
    """A regular linear wave of amplitude a, angular frequency omega in depth d.

    Build from the period or the wavelength: LinearWave(depth, period=T) or
    LinearWave(depth, wavelength=lam)."""

    def __init__(self, depth, period=None, wavelength=None, amplitude=1.0, gravity=GRAVITY):
        if (period is None) == (wavelength is None):
            raise ValueError("LinearWave: give exactly one of period, wavelength")
        self.depth = float(depth)
        self.gravity = float(gravity)
        self.amplitude = float(amplitude)
        if period is not None:
            self.omega = 2.0 * math.pi / period
            self.k = wavenumber(self.omega, depth, gravity)
        else:
            self.k = 2.0 * math.pi / wavelength
            self.omega = omega_from_wavenumber(self.k, depth, gravity)

    @property
    def period(self):
        return 2.0 * math.pi / self.omega

    @property
    def wavelength(self):
        return 2.0 * math.pi / self.k

    @property
    def celerity(self):
        return self.omega / self.k

    @property
    def kd(self):
        return self.k * self.depth

    @property
    def ka(self):
        return self.k * self.amplitude

    def heave_rao(self):
        """Heave amplitude / wave amplitude of a floe that follows the surface: 1."""
        return 1.0

    def surge_rao(self):
        return surge_rao(self.k, self.depth)

    def stokes_drift(self, y=0.0):
        return stokes_drift(self.amplitude, self.omega, self.k, self.depth, y)

    def stokes_drift_over_c(self, y=0.0):
        return self.stokes_drift(y) / self.celerity

    def mass_transport(self):
        return mass_transport(self.amplitude, self.omega, self.k, self.depth)

    def closed_tank_drift(self, y=0.0):
        return closed_tank_drift(self.amplitude, self.omega, self.k, self.depth, y)


def surge_rao(k, depth):
    """coth(k d): horizontal over vertical particle excursion at the still surface."""
    return 1.0 / math.tanh(k * depth)


def stokes_drift(a, omega, k, depth, y=0.0):
    """Z19 (31): u_s(y) = a^2 omega k cosh(2k(y+d)) / (2 sinh^2 kd), y up from the still surface
    (y = 0 at the surface, y = -d at the bed). Accepts an array y.

    Written as a ratio of exponentials so that it neither overflows nor loses accuracy in deep
    water: cosh(2k(y+d))/(2 sinh^2 kd) = e^{2ky} (1 + e^{-4k(y+d)}) / (1 - e^{-2kd})^2."""
    y = np.asarray(y, dtype=float)
    if math.isinf(depth):
        ratio = np.exp(2.0 * k * y)
    else:
        ratio = (np.exp(2.0 * k * y) * (1.0 + np.exp(-4.0 * k * (y + depth)))
                 / (-math.expm1(-2.0 * k * depth)) ** 2)
    out = a * a * omega * k * ratio
    return float(out) if out.ndim == 0 else out


def mass_transport(a, omega, k, depth):
    """Volume flux of the Stokes drift per unit span, Q = integral_{-d}^{0} u_s dy
    = a^2 omega / (2 tanh kd) (m^2/s)."""
    return a * a * omega / (2.0 * math.tanh(k * depth))


def closed_tank_drift(a, omega, k, depth, y=0.0):
    """Lagrangian mean velocity at depth y in a closed tank: the Stokes drift plus the uniform
    return current that carries the mass transport back, u_s(y) - Q/d. Its depth integral is
    zero. Finite depth only (an infinitely deep tank has no return current)."""
    if math.isinf(depth):
        raise ValueError("closed_tank_drift: a closed tank has a finite depth")
    return stokes_drift(a, omega, k, depth, y) - mass_transport(a, omega, k, depth) / depth


def depth_mean_drift(a, omega, k, depth, draft, closed_tank=True):
    """Mean over -draft <= y <= 0 of the Stokes drift (closed_tank=False) or of the closed-tank
    drift u_s(y) - Q/d: what a body spanning that depth meets on average. Closed form:
    (1/D) integral u_s dy = a^2 omega (sinh 2kd - sinh 2k(d - D)) / (4 D sinh^2 kd)."""
    if not 0.0 < draft <= depth:
        raise ValueError("depth_mean_drift: need 0 < draft <= depth")
    if math.isinf(depth):
        mean = a * a * omega * (-math.expm1(-2.0 * k * draft)) / (2.0 * draft)
    else:
        mean = (a * a * omega * (math.sinh(2 * k * depth) - math.sinh(2 * k * (depth - draft)))
                / (4.0 * draft * math.sinh(k * depth) ** 2))
    return mean - (mass_transport(a, omega, k, depth) / depth if closed_tank else 0.0)


def stokes_drift_over_c(ka, kd, y_over_d=0.0):
    """Surface (or depth y = y_over_d * d) Stokes drift normalised by the celerity, as a function
    of the steepness ka and the relative depth kd alone: (ka)^2 cosh(2kd(1 + y/d))/(2 sinh^2 kd).
    This is the curve of Z19 Fig. 15 (drift velocity / c against ka)."""
    ka = np.asarray(ka, dtype=float)
    y = y_over_d * kd  # k y
    ratio = (math.exp(2.0 * y) * (1.0 + math.exp(-4.0 * (y + kd)))
             / (-math.expm1(-2.0 * kd)) ** 2)
    out = ka * ka * ratio
    return float(out) if out.ndim == 0 else out


def closed_tank_drift_over_c(ka, kd, y_over_d=0.0):
    """closed_tank_drift / c as a function of ka and kd alone: the Stokes drift over c minus
    (ka)^2 / (2 kd tanh kd)."""
    ka = np.asarray(ka, dtype=float)
    out = stokes_drift_over_c(ka, kd, y_over_d) - ka * ka / (2.0 * kd * math.tanh(kd))
    return float(out) if np.ndim(out) == 0 else out


def main(argv=None):
    import argparse

    parser = argparse.ArgumentParser(
        description="Small-floe linear-wave references: k, c, heave RAO 1, surge RAO coth(kd), "
                    "surface Stokes drift (Z19 (31)).")
    parser.add_argument("--depth", type=float, required=True, help="still-water depth d [m]")
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--period", type=float, help="wave period [s]")
    group.add_argument("--wavelength", type=float, help="wavelength [m]")
    parser.add_argument("--amplitude", type=float, default=None, help="wave amplitude a [m]")
    parser.add_argument("--height", type=float, default=None, help="wave height H = 2a [m]")
    parser.add_argument("--g", type=float, default=GRAVITY, help="gravity [m/s^2]")
    args = parser.parse_args(argv)
    a = args.amplitude if args.amplitude is not None else (
        0.5 * args.height if args.height is not None else 1.0)
    w = LinearWave(args.depth, period=args.period, wavelength=args.wavelength, amplitude=a,
                   gravity=args.g)
    print(f"T = {w.period:.6g} s, omega = {w.omega:.6g} rad/s, k = {w.k:.6g} 1/m, "
          f"wavelength = {w.wavelength:.6g} m, c = {w.celerity:.6g} m/s, kd = {w.kd:.5g}")
    print(f"heave RAO = 1, surge RAO = coth(kd) = {w.surge_rao():.6g}")
    print(f"a = {a:.6g} m, ka = {w.ka:.5g}: surface Stokes drift u_s(0) = {w.stokes_drift():.6g} "
          f"m/s, u_s(0)/c = {w.stokes_drift_over_c():.6g}")
    print(f"closed tank: mass transport Q = {w.mass_transport():.6g} m^2/s, return current "
          f"-Q/d = {-w.mass_transport() / w.depth:.6g} m/s, surface drift u_s(0) - Q/d = "
          f"{w.closed_tank_drift():.6g} m/s ({w.closed_tank_drift() / w.celerity:.6g} c)")
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
