#!/usr/bin/python3
"""Lagrangian mean drift of the water in a wave-tank run, by depth below the still surface and by
position along the tank, against the Stokes drift and the closed-tank drift.

    /usr/bin/python3 post/water_drift.py OUTDIR [--periods 5] [--end T] [--x0 0.5] [--x1 3.5]
        [--bin 0.5] [--layers 0.01,0.03,0.05,0.09] [--out DIR]

Follows every fluid particle (by its `id`) through the snapshots of the last N whole wave
periods of the run (or the N periods that end at --end T, to follow the drift in time) and fits
x(t) = x0 + U t + A cos(omega t) + B sin(omega t) to each (omega from run.json's "wave"); U is
that particle's drift. Particles are grouped by their initial
depth below the initial free surface (the highest initial fluid particle: the free surface is a
material surface, so the top row stays on top) and by their x at the window's start, and the
mean U of each group is reported. The references (post/theory/linear_floe.py) are the surface
Stokes drift u_s(y) of Z19 (31) at the band's mid-depth and the closed-tank drift u_s(y) - Q/d
(the return current of a tank closed at both ends).

Why: a floe drifts with the water around it; this tells whether a floe's drift below the Stokes
drift is the floe's or the tank's. Needs snapshots spaced well below a period or many of them
(the fit needs at least 6 in the window). Writes DIR/water_drift.png, DIR/water_drift.csv and
DIR/water_drift.md (DIR default: OUTDIR).
"""

import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import floe_analysis as fa  # noqa: E402
import floesph_post as fp  # noqa: E402
from theory import linear_floe as lf  # noqa: E402


def positions_by_id(path, ids):
    """x of the fluid particles `ids` (array) in snapshot `path`, in the order of `ids`."""
    data = fp.read_set(path, "fluid", ["id"])
    if "id" not in data:
        raise fa.PostError(f"{path}: the fluid set has no 'id' field")
    order = np.argsort(data["id"])
    found = data["id"][order]
    at = np.searchsorted(found, ids)
    if np.any(at >= len(found)) or np.any(found[np.minimum(at, len(found) - 1)] != ids):
        raise fa.PostError(f"{path}: fluid particles of the window's start are missing")
    return data["position"][order[at], 0]


def analyse(outdir, periods=5, x0=0.5, x1=3.5, width=0.5, layers=(0.01, 0.03, 0.05, 0.09),
            end=None):
    run = fp.read_run(outdir)
    run["_outdir"] = outdir
    wave = fa.wave_of(run)
    T, omega, k, d = (float(wave[q]) for q in ("period", "omega", "wavenumber", "depth"))
    a = float(wave.get("stokes_a1", 0.5 * float(wave["height"])))
    snaps = fp.list_snapshots(outdir)
    if not snaps:
        raise fa.PostError(f"no snapshots in {outdir}")
    t_last = snaps[-1][0]
    if end is not None:
        if end > t_last + 1e-9:
            raise fa.PostError(f"{outdir}: --end {end:g} s is after the last snapshot ({t_last:.4g} s)")
        t_last = max(t for t, _ in snaps if t <= end + 1e-9)
    t_first = t_last - periods * T
    window = [(t, p) for t, p in snaps if t_first - 1e-9 <= t <= t_last + 1e-9]
    if len(window) < 6 or snaps[0][0] > t_first:
        raise fa.PostError(f"{outdir}: {len(window)} snapshots in the last {periods} periods "
                           f"(t = {t_first:.4g}-{t_last:.4g} s); the fit needs at least 6")
    initial = fp.read_set(snaps[0][1], "fluid", ["id"])
    if "id" not in initial:
        raise fa.PostError(f"{snaps[0][1]}: the fluid set has no 'id' field")
    depth0 = initial["position"][:, 1].max() - initial["position"][:, 1]
    depth_of = dict(zip(initial["id"].tolist(), depth0.tolist()))
    start = fp.read_set(window[0][1], "fluid", ["id"])
    ids = np.asarray(start["id"])
    xs = start["position"][:, 0]
    keep = np.array([i in depth_of for i in ids.tolist()]) & (xs >= x0) & (xs < x1)
    ids, xs = ids[keep], xs[keep]
    depth = np.array([depth_of[i] for i in ids.tolist()])
    ts = np.array([t for t, _ in window])
    X = np.array([positions_by_id(p, ids) for _, p in window])
    A = np.column_stack([np.ones_like(ts), ts, np.cos(omega * ts), np.sin(omega * ts)])
    coef, *_ = np.linalg.lstsq(A, X, rcond=None)
    drift = coef[1]
    edges = [0.0, *layers]
    bins = np.arange(x0, x1 + 1e-12, width)
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        y_mid = -0.5 * (lo + hi)
        us = lf.stokes_drift(a, omega, k, d, y_mid)
        closed = lf.closed_tank_drift(a, omega, k, d, y_mid)
        for xl in bins[:-1]:
            s = (depth >= lo - 1e-9) & (depth < hi - 1e-9) & (xs >= xl) & (xs < xl + width)
            if not np.any(s):
                continue
            rows.append({"depth_lo": lo, "depth_hi": hi, "x_lo": float(xl), "x_hi": float(xl + width),
                         "n": int(s.sum()), "drift": float(drift[s].mean()),
                         "stderr": float(drift[s].std() / np.sqrt(s.sum())),
                         "stokes": float(us), "closed_tank": float(closed)})
    return {"outdir": outdir, "t_start": float(ts[0]), "t_end": float(ts[-1]), "snapshots": len(ts),
            "period": T, "a": a, "rows": rows}


def write_outputs(r, out):
    os.makedirs(out, exist_ok=True)
    header = ("depth [m]", "x [m]", "particles", "drift [m/s]", "std. error", "Stokes u_s [m/s]",
              "closed tank [m/s]", "drift / u_s")
    table = [(f"{q['depth_lo']:.3f}-{q['depth_hi']:.3f}", f"{q['x_lo']:.2f}-{q['x_hi']:.2f}", str(q["n"]),
              f"{q['drift']:.5f}", f"{q['stderr']:.5f}", f"{q['stokes']:.5f}", f"{q['closed_tank']:.5f}",
              f"{q['drift'] / q['stokes']:.2f}") for q in r["rows"]]
    with open(os.path.join(out, "water_drift.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(table)
    with open(os.path.join(out, "water_drift.md"), "w", encoding="utf-8") as f:
        f.write(f"# Water drift in {r['outdir']}, t = {r['t_start']:.4g}-{r['t_end']:.4g} s "
                f"({r['snapshots']} snapshots), a = {r['a']:.4g} m\n\n")
        f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
        for row in table:
            f.write("| " + " | ".join(row) + " |\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    bands = sorted({(q["depth_lo"], q["depth_hi"]) for q in r["rows"]})
    for lo, hi in bands:
        qs = [q for q in r["rows"] if (q["depth_lo"], q["depth_hi"]) == (lo, hi)]
        xm = [0.5 * (q["x_lo"] + q["x_hi"]) for q in qs]
        line = ax.errorbar(xm, [q["drift"] for q in qs], yerr=[q["stderr"] for q in qs], fmt="o-",
                           ms=4, label=f"SPH, depth {1000 * lo:.0f}-{1000 * hi:.0f} mm")
        color = line[0].get_color()
        ax.axhline(qs[0]["stokes"], color=color, ls=":", lw=0.8)
        ax.axhline(qs[0]["closed_tank"], color=color, ls="--", lw=0.8)
    ax.plot([], [], "k:", lw=0.8, label="Stokes drift u_s(y)")
    ax.plot([], [], "k--", lw=0.8, label="closed tank u_s(y) - Q/d")
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_xlabel("x at the window's start [m]")
    ax.set_ylabel("Lagrangian mean drift [m/s]")
    ax.set_title(f"water drift over t = {r['t_start']:.3g}-{r['t_end']:.3g} s", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    png = os.path.join(out, "water_drift.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png, table


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--periods", type=int, default=5, help="whole periods at the end (default 5)")
    ap.add_argument("--end", type=float, default=None,
                    help="the window's end [s] (default: the last snapshot)")
    ap.add_argument("--x0", type=float, default=0.5, help="first x bin's start [m] (default 0.5)")
    ap.add_argument("--x1", type=float, default=3.5, help="last x bin's end [m] (default 3.5)")
    ap.add_argument("--bin", type=float, default=0.5, help="x bin width [m] (default 0.5)")
    ap.add_argument("--layers", default="0.01,0.03,0.05,0.09",
                    help="depth band edges below the surface [m] (default 0.01,0.03,0.05,0.09)")
    ap.add_argument("--out", default=None, help="folder for the outputs (default OUTDIR)")
    args = ap.parse_args(argv)
    try:
        if not os.path.isdir(args.outdir):
            raise fa.PostError(f"no output folder {args.outdir}")
        layers = tuple(float(v) for v in args.layers.split(","))
        if any(b <= a for a, b in zip((0.0, *layers), layers)):
            raise fa.PostError("--layers must be increasing depths > 0")
        if args.periods < 1 or args.bin <= 0 or args.x1 <= args.x0:
            raise fa.PostError("--periods >= 1, --bin > 0 and --x1 > --x0 are needed")
        r = analyse(args.outdir, args.periods, args.x0, args.x1, args.bin, layers, args.end)
        png, table = write_outputs(r, args.out or args.outdir)
    except (fa.PostError, OSError, KeyError, ValueError) as e:
        fp.fail(str(e))
    print(f"window t = {r['t_start']:.5g}-{r['t_end']:.5g} s, {r['snapshots']} snapshots")
    for row in table:
        print("  ".join(f"{v:>12}" for v in row))
    print(f"wrote {png}, water_drift.md/.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
