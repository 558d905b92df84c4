#!/usr/bin/python3
"""The wave travelling towards a floe, separated from the wave it reflects (Goda & Suzuki 1976),
from the snapshots of a run.

    /usr/bin/python3 post/incident_wave.py OUTDIR --gauges X1 X2 [--periods 5] [--end T]
        [--window 2]

Why: a floe that reflects much of the wave (the 1 m plate of cases/floe_flexure reflects
|R| = 0.56 in linear theory) sends its reflection back to the piston, which reflects it again,
so the wave reaching the floe is the piston's wave plus re-reflections. Linear theory's response
per unit incident amplitude applies to the right-going wave at the floe, whatever made it; this
script measures that wave. (Upstream of the floe the elevation is the sum of the right- and
left-going waves, so one gauge cannot give it.)

A run whose snapshots are not kept is read from its snapshot_gauges.csv (the elevations at the
gauges at every snapshot, written by write_gauge_record; the Fig. 20 sweep's archive keeps it).

How: at each snapshot in the window the free-surface elevation at x = X1 and X2 is found as the
level where the fluid's kernel sum sum_j V_j W(|x - x_j|) falls to 1/2, searched down the column
of particles within the kernel's support (as the simulator's `elevation` probes do,
apps/Probes.cpp); its first harmonic at the wave's omega at each gauge (least squares with the
mean) gives B1, B2; with k from run.json ("wave": "wavenumber", linear dispersion) and
D = X2 - X1, the right-going (incident) and left-going (reflected) complex amplitudes at X1 are
    A+ = (B2 - B1 e^{-ikD}) / (2i sin kD),   A- = (B1 e^{ikD} - B2) / (2i sin kD)
(Goda & Suzuki 1976, for oscillations written Re{B e^{-i omega t}} as floe_analysis.harmonic_fit
gives them; post/plot_wave_tank.py writes them Re{B e^{+i omega t}}, which swaps the two). Requires 0.05 < D/lambda < 0.45 (no sin kD near 0).
--window W also fits each run of W consecutive periods in the window, to show whether the
incident wave was steady.

Writes OUTDIR/incident_wave.md and OUTDIR/incident_wave.csv (one row per fitted window).
"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import floe_analysis as fa  # noqa: E402
import floesph_post as fp  # noqa: E402


def wendland_c2(r, h):
    """Wendland C2 kernel in 2-D (core/Kernel.hpp): 7/(4 pi h^2) (1 - q/2)^4 (2q + 1)."""
    q = np.asarray(r, dtype=float) / h
    t = np.clip(1.0 - 0.5 * q, 0.0, None)
    return 7.0 / (4.0 * math.pi * h * h) * t ** 4 * (2.0 * q + 1.0)


def surface_level(position, volume, x, h, dx):
    """Level y where sum_j V_j W(|(x, y) - x_j|) = 1/2 in the column of particles within 2h of
    x, searched downwards from above the column in steps of dx/8 and then bisected (the
    simulator's elevation probe). NaN if the column is empty or never reaches 1/2."""
    R = 2.0 * h
    col = np.abs(position[:, 0] - x) < R
    if not np.any(col):
        return math.nan
    p, v = position[col], volume[col]

    def fraction(y):
        r = np.hypot(p[:, 0] - x, p[:, 1] - y)
        return float(np.sum(v * wendland_c2(r, h)))

    above = float(p[:, 1].max()) + R
    below = above - dx / 8.0
    low = float(p[:, 1].min()) - R
    while fraction(below) < 0.5:
        above, below = below, below - dx / 8.0
        if below < low:
            return math.nan
    while above - below > 1e-4 * dx:
        mid = 0.5 * (above + below)
        if fraction(mid) < 0.5:
            above = mid
        else:
            below = mid
    return 0.5 * (above + below)


def read_fluid(path):
    """(positions (n, 2), volumes m/rho) of the water in a snapshot, from its restart datasets
    (which carry the masses) or, failing them, from the fluid set with the mass given by the
    caller's spacing (then volume = None)."""
    import h5py

    with h5py.File(path, "r") as f:
        if "restart_fluid_position" in f and "restart_fluid_mass" in f:
            pos = np.asarray(f["restart_fluid_position"], dtype=float).reshape(-1, 2)
            mass = np.asarray(f["restart_fluid_mass"], dtype=float)
            rho = np.asarray(f["restart_fluid_density"], dtype=float)
            return pos, mass / rho
        pos = np.asarray(f["fluid/position"], dtype=float)[:, :2]
        return pos, None


def goda_suzuki(b1, b2, k, spacing):
    """Right-going (incident) and left-going (reflected) complex amplitudes at gauge 1 from the
    first harmonics b1, b2 at gauges 1 and 2 (x2 = x1 + spacing)."""
    # With oscillations Re{B e^{-i omega t}}, a right-going wave a cos(kx - omega t) has
    # B = a e^{ikx}: B1 = P + M, B2 = P e^{ikD} + M e^{-ikD}.
    s = 2j * math.sin(k * spacing)
    return (b2 - b1 * np.exp(-1j * k * spacing)) / s, (b1 * np.exp(1j * k * spacing) - b2) / s


def elevation_series(outdir, xs, t0, t1, whole=True, run=None):
    """(times, elevations (n, len(xs))) from every snapshot with t0 <= t <= t1: the free-surface
    elevation above the still level at each x. whole: also the snapshots of the runs a resumed
    run continues (floesph_post.list_snapshots)."""
    run = fp.read_run(outdir) if run is None else run
    wave = fa.wave_of(run)
    still = float(wave.get("still_level", wave["depth"]))
    h = float(run["smoothing_length"])
    dx = fa.case_float(run, "case.dx")
    times, rows = [], []
    for t, path in fp.list_snapshots(outdir, whole=whole):
        if t < t0 - 1e-9 or t > t1 + 1e-9:
            continue
        pos, vol = read_fluid(path)
        if vol is None:
            vol = np.full(len(pos), dx * dx)  # the lattice volume at rest
        times.append(t)
        rows.append([surface_level(pos, vol, x, h, dx) - still for x in xs])
    return np.array(times), np.array(rows)


GAUGE_RECORD = "snapshot_gauges.csv"


def write_gauge_record(outdir, xs, target, run=None):
    """The free-surface elevation at each x in `xs` at every snapshot of `outdir`, as
    elevation_series finds it, into the CSV `target` (columns t, eta@X...): what separate()
    reads of a run whose snapshots are not kept (the Fig. 20 sweep's archive)."""
    # this run's own snapshots: the record of a run it continues is kept beside that run's,
    # and read_gauge_record joins them as read_probes joins probes
    times, eta = elevation_series(outdir, xs, -math.inf, math.inf, whole=False, run=run)
    with open(target, "w", encoding="utf-8") as f:
        f.write(",".join(["t"] + [f"eta@{x:.9g}" for x in xs]) + "\n")
        for t, row in zip(times, eta):
            f.write(",".join(f"{v:.17g}" for v in (t, *row)) + "\n")


def read_gauge_record(outdir, xs):
    """(times, elevations (n, len(xs))) from outdir's GAUGE_RECORD, or None when it has none or
    none at every x in `xs`."""
    path = os.path.join(outdir, GAUGE_RECORD)
    if not os.path.isfile(path):
        return None
    record = fp.read_probes(path)
    columns = {round(float(n[4:]), 9): n for n in record if n.startswith("eta@")}
    names = [columns.get(round(x, 9)) for x in xs]
    if None in names:
        return None
    return record["t"], np.column_stack([record[n] for n in names])


def separate(outdir, x1, x2, periods=5, t_end=None, window=None):
    """Incident and reflected first-harmonic amplitudes between the gauges x1 < x2 over the last
    `periods` wave periods before t_end (default: the last snapshot), and, if `window` is given,
    over each run of `window` consecutive periods in it. Returns a dict."""
    run = fp.read_run(outdir)
    wave = fa.wave_of(run)
    T, omega, k = float(wave["period"]), float(wave["omega"]), float(wave["wavenumber"])
    lam = 2.0 * math.pi / k
    D = x2 - x1
    if not (0.05 < D / lam < 0.45):
        raise fa.PostError(f"gauge spacing {D:.4g} m is {D / lam:.3g} wavelengths: use "
                           f"0.05 to 0.45 (lambda = {lam:.4g} m)")
    snaps = fp.list_snapshots(outdir, whole=True)
    record = None if snaps else read_gauge_record(outdir, (x1, x2))
    if not snaps and record is None:
        raise fa.PostError(f"no snapshots in {outdir} (nor a {GAUGE_RECORD} at x = {x1:g} "
                           f"and {x2:g})")
    t_all = np.array([t for t, _ in snaps]) if snaps else record[0]
    t0, t1, _ = fa.last_periods(t_all, T, periods, t_end)
    if snaps:
        times, eta = elevation_series(outdir, (x1, x2), t0, t1)
    else:
        m = (record[0] >= t0 - 1e-9) & (record[0] <= t1 + 1e-9)
        times, eta = record[0][m], record[1][m]
    if np.any(~np.isfinite(eta)):
        raise fa.PostError("no free surface found at a gauge in some snapshot")
    if (len(times) - 1) / periods < 4:
        raise fa.PostError(f"{len(times)} snapshots in {periods} periods: need at least 4 a "
                           f"period")

    def fit(mask, a, b):
        f = fa.harmonic_fit(times[mask], eta[mask], omega)
        inc, ref = goda_suzuki(f["A"][0], f["A"][1], k, D)
        return {"t0": a, "t1": b, "incident": abs(inc), "reflected": abs(ref),
                "kr": abs(ref) / abs(inc) if abs(inc) > 0 else math.nan,
                "gauge1": f["amplitude"][0], "gauge2": f["amplitude"][1],
                "incident_complex": inc}

    rows = [fit(np.ones(len(times), bool), t0, t1)]
    if window:
        a = t0
        while a + window * T <= t1 + 1e-9:
            b = a + window * T
            m = (times >= a - 1e-9) & (times <= b + 1e-9)
            if m.sum() >= 4:
                rows.append(fit(m, a, b))
            a += T
    return {"x1": x1, "x2": x2, "k": k, "wavelength": lam, "period": T, "rows": rows,
            "times": times, "eta": eta, "stokes_a1": wave.get("stokes_a1")}


def write_outputs(r, outdir):
    with open(os.path.join(outdir, "incident_wave.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t_start", "t_end", "incident_amplitude", "reflected_amplitude",
                    "reflection_coefficient", "gauge1_amplitude", "gauge2_amplitude"])
        for row in r["rows"]:
            w.writerow([f"{row['t0']:.6g}", f"{row['t1']:.6g}", f"{row['incident']:.6g}",
                        f"{row['reflected']:.6g}", f"{row['kr']:.6g}", f"{row['gauge1']:.6g}",
                        f"{row['gauge2']:.6g}"])
    main_row = r["rows"][0]
    with open(os.path.join(outdir, "incident_wave.md"), "w") as f:
        f.write(f"Incident and reflected wave between gauges at x = {r['x1']:.4g} and "
                f"{r['x2']:.4g} m (Goda & Suzuki 1976; lambda = {r['wavelength']:.4g} m, "
                f"spacing {(r['x2'] - r['x1']) / r['wavelength']:.3g} lambda), from the "
                f"snapshots.\n\n")
        f.write("| window [s] | incident a+ [m] | reflected a- [m] | a-/a+ | gauge 1 | gauge 2 |\n")
        f.write("|---|---|---|---|---|---|\n")
        for i, row in enumerate(r["rows"]):
            tag = " (whole window)" if i == 0 else ""
            f.write(f"| {row['t0']:.3f}-{row['t1']:.3f}{tag} | {row['incident']:.5g} | "
                    f"{row['reflected']:.5g} | {row['kr']:.3f} | {row['gauge1']:.5g} | "
                    f"{row['gauge2']:.5g} |\n")
        if r.get("stokes_a1"):
            f.write(f"\nThe piston's Stokes-2 first-harmonic amplitude (run.json stokes_a1): "
                    f"{float(r['stokes_a1']):.5g} m; incident over it: "
                    f"{main_row['incident'] / float(r['stokes_a1']):.3f}.\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--gauges", nargs=2, type=float, required=True, metavar=("X1", "X2"))
    ap.add_argument("--periods", type=int, default=5)
    ap.add_argument("--end", type=float, default=None, help="end of the window (default: last snapshot)")
    ap.add_argument("--window", type=int, default=None,
                    help="also fit each run of this many consecutive periods")
    args = ap.parse_args(argv)
    x1, x2 = sorted(args.gauges)
    try:
        r = separate(args.outdir, x1, x2, args.periods, args.end, args.window)
    except (fa.PostError, OSError, KeyError) as e:
        print(f"incident_wave.py: {e}", file=sys.stderr)
        return 2
    write_outputs(r, args.outdir)
    with open(os.path.join(args.outdir, "incident_wave.md")) as f:
        print(f.read(), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
