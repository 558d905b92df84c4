#!/usr/bin/python3
"""Convergence of the wave tank: one gauge's errors against second-order Stokes over dx.

    /usr/bin/python3 post/plot_wave_convergence.py OUTDIR... [--gauge eta_10m]
        --out FILE.png [--table FILE.md]

Each OUTDIR is a finished wave-tank run (wave_tank_errors.csv and run.json, as `floesph run`
writes them). Runs are grouped by their kernel ratio case.kappa and artificial viscosity
fluid.alpha (from run.json); each group is one line. Four panels: |amplitude error|,
|crest error|, |trough error| (log-log, with the issue's 5 % / 10 % targets) and the phase
error as a fraction of a period against second-order Stokes and against the third-order
celerity. The table lists the same numbers and the observed order between neighbouring dx.
"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.ticker import FixedLocator, FormatStrFormatter, NullLocator

import floesph_post as fp

QUANTITIES = [
    ("amplitude [m]", "amplitude", 0.05),
    ("crest [m]", "crest", 0.10),
    ("trough [m]", "trough", 0.10),
    ("phase [deg]", "phase vs Stokes-2", 0.05),
    ("phase vs 3rd-order celerity [deg]", "phase vs 3rd-order c", None),
]


def read_errors(outdir, gauge):
    path = os.path.join(outdir, "wave_tank_errors.csv")
    if not os.path.isfile(path):
        fp.fail(f"{path}: not found (run the case to its end with output.plots = wave_gauges)")
    found = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["gauge"] == gauge:
                found[row["quantity"]] = float(row["error"])
    missing = [q for q, _, _ in QUANTITIES if q not in found]
    if missing:
        fp.fail(f"{path}: gauge '{gauge}' has no rows for {', '.join(missing)}")
    return found


def label_dx(ax, groups):
    # One tick per resolution run, so each point can be read off (the log axis' own ticks skip
    # most of them), finest on the right.
    spacings = sorted({r[0] for rows in groups.values() for r in rows})
    ax.xaxis.set_major_locator(FixedLocator(spacings))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_major_formatter(FormatStrFormatter("%.4g"))
    ax.tick_params(axis="x", labelsize=7, labelrotation=45)
    ax.invert_xaxis()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdirs", nargs="+")
    ap.add_argument("--gauge", default="eta_10m")
    ap.add_argument("--out", required=True)
    ap.add_argument("--table")
    args = ap.parse_args()

    groups = {}
    for d in args.outdirs:
        try:
            run = fp.read_run(d)
        except fp.PostError as e:
            fp.fail(str(e))
        case = run["case"]
        key = (float(case.get("case.kappa", "1.3")), float(case.get("fluid.alpha", "0.02")))
        groups.setdefault(key, []).append((float(case["case.dx"]), read_errors(d, args.gauge), d))
    for rows in groups.values():
        rows.sort(key=lambda r: -r[0])

    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    panels = [axes[0, 0], axes[0, 1], axes[1, 0], axes[1, 1]]
    for ax, (q, name, target) in zip(panels[:3], QUANTITIES[:3]):
        for (kappa, alpha), rows in sorted(groups.items()):
            ax.loglog([r[0] for r in rows], [100 * abs(r[1][q]) for r in rows], "o-",
                      label=f"κ = {kappa:g}, α = {alpha:g}")
        ax.axhline(100 * target, color="k", ls="--", lw=1, label=f"target {100 * target:g} %")
        ax.set_xlabel("dx [m]")
        ax.set_ylabel(f"|{name} error| [%]")
        ax.set_title(f"{args.gauge}: {name}")
        ax.grid(True, which="both", alpha=0.3)
        ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
        label_dx(ax, groups)
    ax = panels[3]
    for (kappa, alpha), rows in sorted(groups.items()):
        line, = ax.semilogx([r[0] for r in rows], [100 * r[1]["phase [deg]"] for r in rows], "o-",
                            label=f"κ = {kappa:g}, α = {alpha:g}: vs Stokes-2")
        ax.semilogx([r[0] for r in rows],
                    [100 * r[1]["phase vs 3rd-order celerity [deg]"] for r in rows], "s:",
                    color=line.get_color(), label="   vs 3rd-order celerity")
    ax.axhline(5, color="k", ls="--", lw=1, label="target 5 %")
    ax.set_xlabel("dx [m]")
    ax.set_ylabel("|phase error| [% of a period]")
    ax.set_title(f"{args.gauge}: phase")
    ax.grid(True, which="both", alpha=0.3)
    label_dx(ax, groups)
    panels[0].legend(fontsize=8)
    ax.legend(fontsize=7)
    fig.suptitle("Wave tank convergence against second-order Stokes (steady window)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(args.out)

    if args.table:
        lines = [f"# Wave tank convergence at {args.gauge}", "",
                 "| κ | α | dx [m] | " + " | ".join(n for _, n, _ in QUANTITIES) +
                 " | order (amplitude) |",
                 "|---|---|---|" + "---|" * len(QUANTITIES) + "---|"]
        for (kappa, alpha), rows in sorted(groups.items()):
            for k, (dx, e, _) in enumerate(rows):
                order = ""
                if k > 0 and e["amplitude [m]"] != 0 and rows[k - 1][1]["amplitude [m]"] != 0:
                    order = "%.2f" % (math.log(abs(rows[k - 1][1]["amplitude [m]"] / e["amplitude [m]"]))
                                      / math.log(rows[k - 1][0] / dx))
                lines.append(f"| {kappa:g} | {alpha:g} | {dx:.5g} | " +
                             " | ".join("%+.2f %%" % (100 * e[q]) for q, _, _ in QUANTITIES) +
                             f" | {order} |")
        with open(args.table, "w") as f:
            f.write("\n".join(lines) + "\n")
        print(args.table)


if __name__ == "__main__":
    main()
