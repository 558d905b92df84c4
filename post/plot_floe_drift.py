#!/usr/bin/python3
"""Drift velocity of a free floe against wave steepness ka, several runs (Z19 Fig. 15).

    /usr/bin/python3 post/plot_floe_drift.py RUN1[:NOFLOE1] RUN2[:NOFLOE2] ... [--out DIR]
        [--periods 5] [--incident stokes|GAUGE] [--incident-run OTHER_OUTDIR] [--incident-gauge GAUGE]

Each RUN is a floe output folder analysed as plot_floe_kinematics.py does (the last N whole
periods; drift = the slope of the surge's linear trend / c; ka from the incident amplitude).
An --incident-run applies to every run (the same tank without the floe is then assumed for all);
for runs of different waves, pair each run with its own tank without the floe as RUN:NOFLOE (the
gauge is --incident-gauge's). Plots drift/c against ka with the surface
Stokes drift u_s(0)/c = (ka)^2 cosh(2kd)/(2 sinh^2 kd) (Z19 (31)) for each relative depth kd
among the runs, the closed-tank surface drift u_s(0) - Q/d (dashed: the Stokes drift less the
return current of a tank closed at both ends; not a target) and the peak-to-peak estimate
(NUMERICS §6) as open symbols. Writes
DIR/floe_drift.png, DIR/floe_drift_errors.md and DIR/floe_drift_errors.csv (DIR default: the
current folder).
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
import plot_floe_kinematics as kin  # noqa: E402
from theory import linear_floe as lf  # noqa: E402


def gather(runs, periods=5, incident="stokes", incident_run=None, names=None, t_end=None):
    """[dict of plot_floe_kinematics.analyse] for every run, sorted by ka."""
    out = []
    for spec in runs:
        run, _, own = spec.partition(":")
        if own and incident == "stokes":
            raise fa.PostError(f"{spec}: a paired no-floe run needs --incident-gauge NAME")
        out.append(kin.analyse(run, periods, incident, own or incident_run, names, t_end))
    return sorted(out, key=lambda r: r["ka"])


def write_outputs(results, out):
    os.makedirs(out, exist_ok=True)
    header = ("run", "ka", "kd", "drift/c (trend)", "drift/c (peaks)", "Stokes u_s(0)/c",
              "ratio", "result", "closed tank /c", "ratio to closed tank")
    rows = [(r["outdir"], f"{r['ka']:.4f}", f"{r['kd']:.4f}", f"{r['drift_over_c']:.5f}",
             f"{r['drift_peaks_over_c']:.5f}", f"{r['stokes_over_c']:.5f}", f"{r['drift_ratio']:.2f}",
             kin.verdict(r["pass_drift"]), f"{r['closed_tank_over_c']:.5f}",
             f"{r['closed_tank_ratio']:.2f}") for r in results]
    with open(os.path.join(out, "floe_drift_errors.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    with open(os.path.join(out, "floe_drift_errors.md"), "w", encoding="utf-8") as f:
        f.write("# Floe drift velocity against ka (Z19 Fig. 15)\n\n")
        f.write(f"Target: drift between {kin.DRIFT_RANGE[0]} and {kin.DRIFT_RANGE[1]} times the "
                "surface Stokes drift (Z19 (31)).\n\n")
        f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(row) + " |\n")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ka = np.array([r["ka"] for r in results])
    ax.plot(ka, [r["drift_over_c"] for r in results], "ko", label="SPH (surge trend)")
    ax.plot(ka, [r["drift_peaks_over_c"] for r in results], "ks", mfc="none",
            label="SPH (successive surge peaks)")
    if all(r.get("closed_draft_over_c") for r in results):
        ax.plot(ka, [r["closed_draft_over_c"] for r in results], "x", color="0.4",
                label="closed tank, mean over the floe's draft (each run)")
    kmax = 1.15 * max(ka.max(), 1e-3)
    grid = np.linspace(0.0, kmax, 200)
    for kd in sorted({round(r["kd"], 3) for r in results}):
        line, = ax.plot(grid, lf.stokes_drift_over_c(grid, kd), "-", label=f"Stokes drift, kd = {kd:g}")
        ax.plot(grid, lf.closed_tank_drift_over_c(grid, kd), "--", color=line.get_color(),
                label=f"closed tank u_s(0) - Q/d, kd = {kd:g}")
    ax.set_xlabel("ka")
    ax.set_ylabel("drift velocity / c")
    ax.set_xlim(0, kmax)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(out, "floe_drift.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png, rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="floe output folders, each optionally :NOFLOE_FOLDER")
    ap.add_argument("--out", default=".", help="folder for the figure and table (default .)")
    kin.add_incident_arguments(ap)
    args = ap.parse_args(argv)
    try:
        for spec in args.runs:
            for r in filter(None, spec.partition(":")[::2]):
                if not os.path.isdir(r):
                    raise fa.PostError(f"no output folder {r}")
        results = gather(args.runs, args.periods, kin.incident_choice(args), args.incident_run,
                         {"surge": args.surge, "heave": args.heave, "pitch": args.pitch}, args.end)
        png, rows = write_outputs(results, args.out)
    except (fa.PostError, OSError, KeyError, ValueError) as e:
        fp.fail(str(e))
    print(f"{'run':<40} {'ka':>7} {'kd':>7} {'drift/c':>9} {'peaks':>9} {'Stokes':>9} {'ratio':>6}")
    for row in rows:
        print(f"{row[0]:<40} {row[1]:>7} {row[2]:>7} {row[3]:>9} {row[4]:>9} {row[5]:>9} {row[6]:>6}  {row[7]}")
    print(f"wrote {png}, floe_drift_errors.md/.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
