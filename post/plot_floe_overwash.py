#!/usr/bin/python3
"""Overwash of a floating plate (Z19 Fig. 17): snapshots of the water around the plate and the
water on top of it over time.

    /usr/bin/python3 post/plot_floe_overwash.py OUTDIR [--times T1 T2 ...] [--window X0 X1 Y0 Y1]
                                               [--out NAME]

Water on the plate: fluid particles above the plate's top surface and within its length, the
top surface being the highest solid particle in each column of solid particles (columns one
solid spacing wide, in the current configuration). Their count times the fluid particle's area
(dx², from run.json) is the volume per metre of span [m²]; the height of the highest such
particle's top above the plate's surface is the depth of the green water [m]. Writes OUTDIR/NAME.png (snapshots at the
given times, or six spread over the run) and OUTDIR/NAME.csv (t, volume, depth, the plate's
mean top level). Tests: post/tests/test_plot_floe_overwash.py.
"""

import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np

import floesph_post as fp


def top_surface(solid_xy, spacing):
    """Columns of the plate as (centres, top y): the highest solid particle in each x-bin of
    width `spacing`, bins from the plate's current left end."""
    x, y = solid_xy[:, 0], solid_xy[:, 1]
    x0 = x.min()
    bins = np.floor((x - x0) / spacing + 0.5).astype(int)
    n = bins.max() + 1
    top = np.full(n, -np.inf)
    np.maximum.at(top, bins, y)
    centres = np.zeros(n)
    count = np.zeros(n)
    np.add.at(centres, bins, x)
    np.add.at(count, bins, 1)
    keep = count > 0
    return centres[keep] / count[keep], top[keep]


def water_on_plate(fluid_xy, solid_xy, solid_spacing, fluid_area):
    """(volume per metre [m²], depth [m], mean top level [m]) of the fluid above the plate.

    A fluid particle is on the plate when its centre is above the centre of the plate's top
    particle at its x (water resting on the plate sits about a spacing above it; the water
    beside or under the plate is below). The depth is that of the highest such particle's top
    above the plate's surface (the top particles' centres plus half a solid spacing): one
    layer of water particles of spacing dx resting on the plate is dx deep."""
    cx, top = top_surface(solid_xy, solid_spacing)
    fx, fy = fluid_xy[:, 0], fluid_xy[:, 1]
    inside = (fx >= cx[0]) & (fx <= cx[-1])
    centre = np.interp(fx[inside], cx, top)
    on = fy[inside] > centre
    volume = float(np.count_nonzero(on)) * fluid_area
    depth = 0.0
    if np.any(on):
        surface = centre[on] + 0.5 * solid_spacing
        depth = float((fy[inside][on] - surface).max()) + 0.5 * np.sqrt(fluid_area)
    return volume, depth, float(top.mean())


def spacings(outdir, snaps):
    """(fluid dx, solid dx) from run.json's case keys, or, for a run still going (no run.json
    yet), the median nearest-neighbour distances in its first snapshot."""
    try:
        case = fp.read_run(outdir)["case"]
        dx = float(case["case.dx"])
        return dx, float(case.get("solid.dx", dx))
    except (fp.PostError, KeyError):
        pass
    from plot_snapshot import particle_spacing

    first = snaps[0][1]
    fluid = fp.read_set(first, "fluid", ["position"])["position"][:, :2]
    solid = fp.read_set(first, "solid", ["position"])["position"][:, :2]
    return particle_spacing([fluid]), particle_spacing([solid])


def analyse(outdir):
    snaps = fp.list_snapshots(outdir)
    if not snaps:
        raise fp.PostError(f"no snapshots in {outdir}")
    dx, solid_dx = spacings(outdir, snaps)
    rows = []
    for t, path in snaps:
        fluid = fp.read_set(path, "fluid", ["position"])["position"][:, :2]
        solid = fp.read_set(path, "solid", ["position"])["position"][:, :2]
        rows.append((t, *water_on_plate(fluid, solid, solid_dx, dx * dx)))
    return rows


def plot(outdir, rows, times, window, name):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    snaps = fp.list_snapshots(outdir)
    if not times:
        picks = np.linspace(0, len(snaps) - 1, min(6, len(snaps))).round().astype(int)
        chosen = [snaps[i] for i in picks]
    else:
        chosen = [fp.pick_snapshot(outdir, t) for t in times]
    n = len(chosen)
    fig = plt.figure(figsize=(11, 1.7 * n + 2.6))
    grid = fig.add_gridspec(n + 1, 1, height_ratios=[1] * n + [1.3])
    x0, x1, y0, y1 = window
    # each drawn snapshot read once: the water in the window, its speeds, the plate
    panels = []
    for t, path in chosen:
        fluid = fp.read_set(path, "fluid", ["position", "velocity"])
        fxy = fluid["position"]
        sel = (fxy[:, 0] > x0) & (fxy[:, 0] < x1) & (fxy[:, 1] > y0) & (fxy[:, 1] < y1)
        speed = np.linalg.norm(fluid["velocity"][sel], axis=1)
        panels.append((t, fxy[sel], speed, fp.read_set(path, "solid", ["position"])["position"]))
    # one colour scale for every panel: the 99th percentile of the speeds drawn
    vmax = max([0.05] + [float(np.percentile(sp, 99)) for _, _, sp, _ in panels if sp.size])
    for k, (t, water, speed, sxy) in enumerate(panels):
        ax = fig.add_subplot(grid[k])
        sc = ax.scatter(water[:, 0], water[:, 1], c=speed, s=1.5, cmap="viridis", vmin=0,
                        vmax=vmax, linewidths=0)
        ax.scatter(sxy[:, 0], sxy[:, 1], s=1.5, c="tab:red", linewidths=0)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_ylabel("y [m]")
        ax.text(0.005, 0.9, f"t = {t:.2f} s", transform=ax.transAxes, fontsize=9, va="top")
        if k == 0:
            ax.set_title("water (coloured by speed) and plate (red); vertical scale exaggerated")
        fig.colorbar(sc, ax=ax, pad=0.01, fraction=0.02, label="|v| [m/s]")
    ax = fig.add_subplot(grid[n])
    r = np.array(rows)
    ax.plot(r[:, 0], r[:, 1] * 1e4, label="water on the plate [cm² per m of span]")
    ax.plot(r[:, 0], r[:, 2] * 1e3, label="its depth above the plate's top [mm]")
    ax.set_xlabel("t [s]")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    png = os.path.join(outdir, name + ".png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--times", type=float, nargs="*", default=None,
                    help="snapshot times to draw (the nearest snapshot each; default six)")
    ap.add_argument("--window", type=float, nargs=4, default=(0.9, 2.1, 0.18, 0.32),
                    metavar=("X0", "X1", "Y0", "Y1"), help="region drawn [m]")
    ap.add_argument("--out", default="floe_overwash", help="output name without extension")
    a = ap.parse_args(argv)
    try:
        rows = analyse(a.outdir)
        csv_path = os.path.join(a.outdir, a.out + ".csv")
        with open(csv_path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "volume_m2", "depth_m", "plate_top_mean_m"])
            for row in rows:
                w.writerow([f"{v:.6g}" for v in row])
        png = plot(a.outdir, rows, a.times, a.window, a.out)
    except fp.PostError as e:
        fp.fail(str(e))
    worst = max(rows, key=lambda r: r[1])
    print(f"largest water on the plate {worst[1] * 1e4:.2f} cm² per m at t = {worst[0]:.3g} s "
          f"(depth {worst[2] * 1e3:.1f} mm); wrote {csv_path}, {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
