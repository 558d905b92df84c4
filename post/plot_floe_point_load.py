#!/usr/bin/python3
"""Floating strip under a line load against the free-free beam on a Winkler foundation.

    /usr/bin/python3 post/plot_floe_point_load.py OUTDIR [--time T] [--window W] [--no-level]
                                                  [--rho-w RHO] [--g G] [--baseline OUTDIR0]
                                                  [--set solid]

Reference: Hetenyi (1946), post/theory/beam_on_foundation.py: D w'''' + k w = P delta(x - a),
free ends, D = E t^3/(12(1 - nu^2)) (plane strain), k = rho_w g.

Reads OUTDIR/run.json (case keys solid.E, solid.nu, solid.plate for length and thickness,
load.point = X Y FX FY [RAMP] with FY < 0 downward, taken as the total line load per metre
of span: P = -FY, a = X - x0; fluid.rho0 and fluid.gravity if present) and the last snapshot
(or the one nearest --time). The deflection is the vertical displacement of the mid-thickness
row (the particles whose initial y is nearest the mid-thickness; the mean of the two straddling
rows when the thickness has an even number of layers) against initial x, positive downward:
w_sph = -u_y.

The strip starts at its floating draft, so its displacement under the load alone is the
deflection; any mean gravity sinkage left in the run is included in what is compared (it shows
as a uniform offset). With --baseline OUTDIR0 (the same strip without the load), that run's
mid-row u_y at the same time is subtracted first.

Reports the deflection under the load (target: within 5 % of theory) and the whole-profile
error max|w_sph - w_th| / max|w_th| (target 10 %). Writes OUTDIR/floe_point_load.png,
OUTDIR/floe_point_load_errors.md and OUTDIR/floe_point_load_errors.csv (and
floe_point_load_errors_profile.csv: x, w_sph, w_th).
"""

import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import floe_analysis as fa  # noqa: E402
import floesph_post as fp  # noqa: E402
from theory.beam_on_foundation import FreeBeamOnFoundation, plate_rigidity  # noqa: E402

TARGET_LOAD_POINT = 0.05
TARGET_PROFILE = 0.10


def point_load(run):
    """(X, Y, FX, FY) of the case's single load.point (PostError if none or several)."""
    loads = fa.case_numbers(run, "load.point")
    if not loads:
        raise fa.PostError("run.json: case key 'load.point' (X Y FX FY [RAMP]) is missing")
    if len(loads) > 1:
        raise fa.PostError(f"run.json: {len(loads)} load.point values; this script compares one")
    if len(loads[0]) < 4:
        raise fa.PostError(f"run.json: load.point = {loads[0]} needs X Y FX FY")
    return tuple(loads[0][:4])


def mid_row_at(outdir, time, set_name):
    t, path = fp.pick_snapshot(outdir, time)
    init, disp = fa.read_solid(path, set_name)
    return t, path, init, disp


def level_change(outdir, t0, t1):
    """Mean of the run's elevation gauges (probes named eta*) over t0 <= t <= t1, or None when
    the run has none (or no probes.csv): the rise of the still-water level beside the strip."""
    if not os.path.isfile(os.path.join(outdir, "probes.csv")):
        return None
    probes = fp.read_probes(outdir)
    gauges = [n for n in probes if n.startswith("eta")]
    if not gauges:
        return None
    t = probes["t"]
    sel = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    if not np.any(sel):
        sel = np.argmin(np.abs(t - t1))
    return float(np.mean([np.mean(probes[n][sel]) for n in gauges]))


def averaged_profile(outdir, time, window, y_mid, set_name):
    """The mid-thickness row's u_y, averaged over the snapshots in [time - window, time] (the
    one at `time` alone when window = 0): a strip at rest still rocks by a few % of its
    deflection. Returns (snapshot time, path, initial, x, u_y, [times used])."""
    t_snap, path, init, _ = mid_row_at(outdir, time, set_name)
    times = [t for t, _ in fp.list_snapshots(outdir) if t_snap - window - 1e-9 <= t <= t_snap]
    x = uy = None
    for t in times:
        _, _, i_k, d_k = mid_row_at(outdir, t, set_name)
        xk, _, uk = fa.mid_row_profile(i_k, d_k, y_mid)
        if x is None:
            x, uy = xk, uk / len(times)
        else:
            uy = uy + np.interp(x, xk, uk) / len(times)
    return t_snap, path, init, x, uy, times


def analyse(outdir, time=None, rho_w=None, g=None, baseline=None, set_name="solid", window=0.0,
            level=True):
    """Compare the run with the beam. Returns a dict of the numbers reported.

    `window` > 0 averages the profile over the snapshots of the last `window` seconds; `level`
    measures the deflection from the still-water level beside the strip (the mean of the eta*
    gauges over the same window) rather than from the initial level. In a finite tank the level
    rises by dh as the strip sinks, and the foundation's pressure is rho g times the depth below
    the actual level: D w'''' + k (w + dh) = P delta(x - a), so the deflection relative to the
    level, w + dh, is Hetenyi's exactly."""
    run = fp.read_run(outdir)
    E, nu, _ = fa.solid_material(run)
    _, _, init0, _ = mid_row_at(outdir, time, set_name)
    x0, y0, x1, y1 = fa.plate_box(run, init0)
    L, thick = x1 - x0, y1 - y0
    X, _, _, FY = point_load(run)
    P = -FY
    rho_w = fa.water_density(run) if rho_w is None else rho_w
    g = fa.gravity(run) if g is None else g
    t_snap, path, init, x, uy, times = averaged_profile(outdir, time, window, 0.5 * (y0 + y1),
                                                        set_name)
    rise = level_change(outdir, times[0], times[-1]) if level else None

    if baseline:
        _, _, binit, bdisp = mid_row_at(baseline, t_snap, set_name)
        bx, _, buy = fa.mid_row_profile(binit, bdisp, 0.5 * (y0 + y1))
        uy = uy - np.interp(x, bx, buy)
    w_sph = -uy + (rise if rise is not None else 0.0)
    beam = FreeBeamOnFoundation(L, plate_rigidity(E, thick, nu), rho_w * g, P, X - x0)
    w_th = beam.w(np.clip(x - x0, 0.0, L))
    # Under the load: both profiles interpolated linearly between the particle columns either
    # side of X, so that SPH and theory are sampled alike (the exact w(a) differs from that by
    # O(w'' dx^2), ~1e-5 relative at dx = L/400).
    w_load_sph = float(np.interp(X, x, w_sph))
    w_load_th = float(np.interp(X, x, w_th))
    load_err = abs(w_load_sph - w_load_th) / abs(w_load_th)
    prof_err = float(np.max(np.abs(w_sph - w_th)) / np.max(np.abs(w_th)))
    return {
        "outdir": outdir, "snapshot": path, "time": t_snap, "E": E, "nu": nu, "thickness": thick,
        "length": L, "x0": x0, "load_x": X, "P": P, "rho_w": rho_w, "g": g, "D": beam.D,
        "k": beam.k, "lambda": beam.lam, "lambdaL": beam.lam * L, "baseline": baseline,
        "level_rise": rise, "snapshot_times": times,
        "x": x, "w_sph": w_sph, "w_th": w_th,
        "w_load_sph": w_load_sph, "w_load_th": w_load_th, "load_point_error": load_err,
        "w_load_exact": beam.load_point_deflection(),
        "profile_error": prof_err, "mean_w_sph": float(np.mean(w_sph)),
        "rigid_sinkage": P / (beam.k * L),
        "pass_load": load_err <= TARGET_LOAD_POINT, "pass_profile": prof_err <= TARGET_PROFILE,
    }


def verdict(ok):
    return "PASS" if ok else "MISS"


def write_outputs(r, outdir):
    rows = [
        ("deflection under the load [m]", f"{r['w_load_sph']:.5e}", f"{r['w_load_th']:.5e}",
         f"{100 * r['load_point_error']:.2f} %", f"<= {100 * TARGET_LOAD_POINT:.0f} %",
         verdict(r["pass_load"])),
        ("profile max abs(w_sph - w_th) / max abs(w_th)", "", "", f"{100 * r['profile_error']:.2f} %",
         f"<= {100 * TARGET_PROFILE:.0f} %", verdict(r["pass_profile"])),
        ("mean deflection [m]", f"{r['mean_w_sph']:.5e}", f"{r['rigid_sinkage']:.5e}", "", "", ""),
    ]
    header = ("quantity", "SPH", "theory", "error", "target", "result")
    with open(os.path.join(outdir, "floe_point_load_errors.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    with open(os.path.join(outdir, "floe_point_load_errors.md"), "w", encoding="utf-8") as f:
        f.write(f"# Floating strip under a line load (snapshot t = {r['time']:.4g} s)\n\n")
        f.write(f"E = {r['E']:.4g} Pa, nu = {r['nu']}, t = {r['thickness']:.4g} m, "
                f"L = {r['length']:.4g} m, P = {r['P']:.4g} N/m at x = {r['load_x']:.4g} m, "
                f"k = rho_w g = {r['k']:.5g} Pa/m, D = {r['D']:.5g} N m, "
                f"lambda L = {r['lambdaL']:.4g}. Theory: Hetenyi (1946) free-free beam on a "
                f"Winkler foundation (post/theory/beam_on_foundation.py). Deflection positive "
                f"down = -u_y of the mid-thickness row"
                + (f", minus the unloaded run {r['baseline']}" if r["baseline"] else
                   "; any mean gravity sinkage is included")
                + (f", relative to the still-water level beside the strip (risen by "
                   f"{r['level_rise']:.4e} m, mean of the eta gauges)" if r["level_rise"] is not None
                   else ", relative to the initial water level")
                + "; profile averaged over the snapshots at t = "
                + ", ".join(f"{t:.3g}" for t in r["snapshot_times"]) + " s.\n\n")
        f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(row) + " |\n")
    with open(os.path.join(outdir, "floe_point_load_errors_profile.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["x", "w_sph", "w_theory"])
        for xi, a, b in zip(r["x"], r["w_sph"], r["w_th"]):
            w.writerow([f"{xi:.9g}", f"{a:.9e}", f"{b:.9e}"])
    fig, ax = plt.subplots(figsize=(7, 4))
    xf = np.linspace(0, r["length"], 401)
    beam = FreeBeamOnFoundation(r["length"], r["D"], r["k"], r["P"], r["load_x"] - r["x0"])
    step = max(1, len(r["x"]) // 80)  # at most ~80 markers, so the theory line stays visible
    ax.plot(r["x"][::step], 1e3 * r["w_sph"][::step], "o", ms=3, mfc="none",
            label="SPH mid-thickness row")
    ax.plot(r["x0"] + xf, 1e3 * beam.w(xf), "k-", zorder=3, label="beam on foundation (Hetényi)")
    ax.axvline(r["load_x"], color="0.7", lw=0.8)
    ax.invert_yaxis()
    ax.set_xlabel("initial x [m]")
    ax.set_ylabel("deflection w (down) [mm]")
    ax.set_title(f"line load P = {r['P']:.3g} N/m, t = {r['time']:.3g} s: load point "
                 f"{100 * r['load_point_error']:.1f} %, profile {100 * r['profile_error']:.1f} %",
                 fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(outdir, "floe_point_load.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--time", type=float, default=None, help="snapshot time (default: the last)")
    ap.add_argument("--rho-w", type=float, default=None,
                    help="water density (default: fluid.rho0 of the case, else 1000)")
    ap.add_argument("--g", type=float, default=None,
                    help="gravity (default: from the case's fluid.gravity, else 9.81)")
    ap.add_argument("--baseline", default=None,
                    help="output folder of the same strip without the load: subtracted")
    ap.add_argument("--set", default="solid", help="particle set of the strip (default solid)")
    ap.add_argument("--window", type=float, default=0.0,
                    help="average the profile over the snapshots of the last WINDOW s (default 0)")
    ap.add_argument("--no-level", action="store_true",
                    help="measure from the initial water level, not the gauges' level")
    args = ap.parse_args(argv)
    try:
        if not os.path.isdir(args.outdir):
            raise fa.PostError(f"no output folder {args.outdir}")
        r = analyse(args.outdir, args.time, args.rho_w, args.g, args.baseline, args.set,
                    args.window, not args.no_level)
        png = write_outputs(r, args.outdir)
    except (fa.PostError, OSError, KeyError, ValueError) as e:
        fp.fail(str(e))
    print(f"snapshot t = {r['time']:.6g} s ({os.path.basename(r['snapshot'])}); strip "
          f"L = {r['length']:.4g} m, t = {r['thickness']:.4g} m, E = {r['E']:.4g} Pa, "
          f"nu = {r['nu']}; P = {r['P']:.4g} N/m at x = {r['load_x']:.4g}; k = {r['k']:.5g} Pa/m, "
          f"lambda L = {r['lambdaL']:.4g}")
    print(f"deflection under the load: SPH {r['w_load_sph']:.5e} m, theory {r['w_load_th']:.5e} m, "
          f"error {100 * r['load_point_error']:.2f} % (target {100 * TARGET_LOAD_POINT:.0f} %): "
          f"{verdict(r['pass_load'])}")
    print(f"profile error max|w_sph - w_th|/max|w_th| = {100 * r['profile_error']:.2f} % "
          f"(target {100 * TARGET_PROFILE:.0f} %): {verdict(r['pass_profile'])}")
    print(f"mean deflection: SPH {r['mean_w_sph']:.5e} m, theory (rigid sinkage P/(kL)) "
          f"{r['rigid_sinkage']:.5e} m"
          + ("" if r["baseline"] else " (any gravity sinkage of the run is included)"))
    print(f"wrote {png}, floe_point_load_errors.md/.csv, floe_point_load_errors_profile.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
