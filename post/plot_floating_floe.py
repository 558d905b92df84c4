#!/usr/bin/python3
"""Floating floe on still water against Archimedes (cases/floating_floe).

    /usr/bin/python3 post/plot_floating_floe.py OUTDIR [--window W] [--strict]

The floe (density rho_i, thickness t) floats with the draft d = (rho_i / rho_w) t below the
still-water level. The run releases it off that draft; this script measures where it settles:

  level(t) = still level + the mean of every `elevation` gauge (the case places them in pairs
             symmetric about the tank's centre so the first sloshing mode cancels; the level
             rises as the floe sinks deeper and displaces more water);
  bottom(t) = the floe's initial bottom (solid.plate y0) + heave(t) (its centroid's rise; the
             floe does not pitch on still water, which the script checks);
  draft = mean over the last W seconds of level(t) - bottom(t).

Target: |draft - (rho_i/rho_w) t| within 2 % of t. The heave oscillation must decay: its RMS
about the settled heave over the first W seconds is compared with that over the last W seconds
(ratio < 1). Writes OUTDIR/floating_floe.png and OUTDIR/floating_floe_errors.md/.csv.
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

TARGET_DRAFT = 0.02  # of the thickness


def analyse(outdir, window=1.0):
    run = fp.read_run(outdir)
    probes = fp.read_probes(outdir)
    t = probes["t"]
    gauges = [name for name in probes if name.startswith("eta")]
    if not gauges:
        raise fp.PostError(f"{outdir}/probes.csv has no elevation gauge (eta_*) for the level")
    for name in ("heave", "pitch"):
        if name not in probes:
            raise fp.PostError(f"{outdir}/probes.csv has no '{name}' column")
    x0, y0, x1, y1 = fa.plate_box(run)
    thickness = y1 - y0
    rho_i = fa.case_float(run, "solid.rho0", 1000.0)
    rho_w = fa.water_density(run)
    still = fa.case_numbers(run, "geometry.fluid_block")
    if not still:
        raise fp.PostError("run.json: no geometry.fluid_block for the still-water level")
    still_level = max(b[3] for b in still)
    level = still_level + np.mean([probes[g] for g in gauges], axis=0)
    bottom = y0 + probes["heave"]
    draft = level - bottom
    if t[-1] < 2 * window:
        raise fp.PostError(f"the run reaches t = {t[-1]:.3g} s; the analysis needs at least "
                           f"{2 * window:.3g} s (two windows of {window:.3g} s)")
    last = t >= t[-1] - window
    first = (t >= 0) & (t <= window)
    d_settled = float(np.mean(draft[last]))
    d_theory = rho_i / rho_w * thickness
    heave_settled = float(np.mean(probes["heave"][last]))
    rms_first = float(np.sqrt(np.mean((probes["heave"][first] - heave_settled) ** 2)))
    rms_last = float(np.sqrt(np.mean((probes["heave"][last] - heave_settled) ** 2)))
    return {
        "t": t, "draft": draft, "heave": probes["heave"], "level": level,
        "pitch_max": float(np.max(np.abs(probes["pitch"]))),
        "thickness": thickness, "rho_i": rho_i, "rho_w": rho_w,
        "draft_theory": d_theory, "draft_settled": d_settled,
        "draft_error": (d_settled - d_theory) / thickness,
        "initial_draft": still_level - y0,
        "heave_settled": heave_settled, "rms_first": rms_first, "rms_last": rms_last,
        "window": window, "gauges": gauges,
    }


def report(a):
    ok_draft = abs(a["draft_error"]) <= TARGET_DRAFT
    ok_decay = a["rms_last"] < a["rms_first"]
    rows = [
        ("settled draft [m]", f"{a['draft_settled']:.5f}", f"{a['draft_theory']:.5f}",
         f"{100 * a['draft_error']:+.2f} % of t", f"±{100 * TARGET_DRAFT:.0f} % of t",
         "PASS" if ok_draft else "MISS"),
        ("heave RMS about the settled heave, first / last window [m]",
         f"{a['rms_first']:.2e} / {a['rms_last']:.2e}", "decays",
         f"ratio {a['rms_last'] / max(a['rms_first'], 1e-300):.3f}", "< 1",
         "PASS" if ok_decay else "MISS"),
    ]
    return rows, ok_draft and ok_decay


def write(outdir, a, rows):
    with open(os.path.join(outdir, "floating_floe_errors.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "floesph", "reference", "error", "target", "verdict"])
        w.writerows(rows)
    with open(os.path.join(outdir, "floating_floe_errors.md"), "w", encoding="utf-8") as f:
        f.write(f"Floating floe, Archimedes: t = {a['thickness']:.4g} m, rho_i = {a['rho_i']:.4g},"
                f" rho_w = {a['rho_w']:.4g} kg/m³; released at draft {a['initial_draft']:.4g} m; "
                f"windows of {a['window']:.3g} s; level from {len(a['gauges'])} gauges; largest "
                f"|pitch| {a['pitch_max']:.2e} rad\n\n")
        f.write("| quantity | floesph | reference | error | target | verdict |\n")
        f.write("|---|---|---|---|---|---|\n")
        for r in rows:
            f.write("| " + " | ".join(r) + " |\n")
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax1.plot(a["t"], 1000 * a["draft"], label="draft: mean gauge level − floe bottom")
    ax1.axhline(1000 * a["draft_theory"], color="k", ls="--",
                label=f"Archimedes (ρ_i/ρ_w) t = {1000 * a['draft_theory']:.2f} mm")
    band = TARGET_DRAFT * a["thickness"] * 1000
    ax1.axhspan(1000 * a["draft_theory"] - band, 1000 * a["draft_theory"] + band, color="0.85",
                label="target ±2 % of t")
    ax1.set_ylabel("draft [mm]")
    ax1.legend(fontsize=8)
    ax2.plot(a["t"], 1000 * a["heave"], label="heave (centroid rise)")
    ax2.plot(a["t"], 1000 * (a["level"] - a["level"][0]), label="mean water level change")
    ax2.set_xlabel("t [s]")
    ax2.set_ylabel("[mm]")
    ax2.legend(fontsize=8)
    fig.suptitle("Floating floe released off its draft (cases/floating_floe)")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "floating_floe.png"), dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("outdir")
    ap.add_argument("--window", type=float, default=1.0,
                    help="averaging window at the start and the end [s] (default 1)")
    ap.add_argument("--strict", action="store_true", help="exit 1 when a target is missed")
    args = ap.parse_args()
    try:
        a = analyse(args.outdir, args.window)
    except fp.PostError as e:
        fp.fail(str(e))
    rows, ok = report(a)
    write(args.outdir, a, rows)
    for r in rows:
        print(" | ".join(r))
    print(f"wrote {os.path.join(args.outdir, 'floating_floe.png')}")
    if args.strict and not ok:
        sys.exit(1)


if __name__ == "__main__":
    main()
