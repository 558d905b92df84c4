#!/usr/bin/python3
"""Plots of coupled runs (the elastic gate, Z19 §4.1).

    /usr/bin/python3 post/plot_gate.py tip OUTDIR
    /usr/bin/python3 post/plot_gate.py compare OUTDIR SCHEME [SCHEME ...]

tip: OUTDIR/gate_tip.png, the tip_dx and tip_dy probes against every reference of the case
(run.json "references", written from the case's `reference.series` lines: each reference's file
less the offset floesph subtracted, apps/TipReferences.hpp), with the run's Er_d against each;
and OUTDIR/energy.png, the energy account of the run (Z19 Fig. 6): each term's change since
t = 0. A run.json of before reference.series (keys reference.tip_dx / reference.tip_dy) is read
as before: its file as the experiment, and the published curves found next to it.

compare: OUTDIR/<scheme>/ are the runs of `floesph compare`. Writes OUTDIR/compare_tip.png (all
schemes over every reference, Z19 Fig. 4) and OUTDIR/compare_snapshots.png (one row per scheme,
the snapshots nearest 0.04, 0.08, 0.12, 0.16 s coloured by pressure, Z19 Fig. 3).
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import floesph_post as fp

SNAP_TIMES = (0.04, 0.08, 0.12, 0.16)


#: Legend names of the references the gate cases ship (cases/elastic_gate/README.md).
REFERENCE_NAMES = {
    "experiment": "experiment (Antoci et al. 2007)",
    "yang2012_sphfem": "Yang et al. 2012 (SPH-FEM)",
    "antoci2007_sph": "Antoci et al. 2007 (SPH)",
    "sphinxsys": "SPHinXsys, water 1.25 mm (dry-face corner)",
}
AXES = (("dx", "horizontal"), ("dy", "vertical"))


def zero_offset(t, d):
    """What floesph subtracts (apps/TipError.hpp, referenceOffset): the first value when it is
    sampled within 5 ms of t = 0, else nothing."""
    return d[0] if abs(t[0]) < 5e-3 else 0.0


def load_series(path, offset=None):
    data = np.loadtxt(path, ndmin=2)
    t, d = data[:, 0], data[:, 1]
    return t, d - (zero_offset(t, d) if offset is None else offset)


def run_references(run):
    """[(label, primary, {"dx": (t, d), "dy": (t, d)})] of a run, the primary first."""
    refs = run.get("references")
    if refs:
        out = []
        for label, entry in refs.items():
            curves = {}
            for axis, word in AXES:
                one = entry.get(word)
                if one and os.path.isfile(one["file"]):
                    curves[axis] = load_series(one["file"], one.get("offset_subtracted"))
            out.append((label, bool(entry.get("primary")), curves))
        out.sort(key=lambda r: not r[1])
        return out
    # run.json of before reference.series: the experiment, and published curves next to it
    case = run.get("case", {})
    if not case.get("reference.tip_dx"):
        return []
    here = os.path.dirname(run["case_file"])
    curves = {}
    for axis, _ in AXES:
        rel = case.get(f"reference.tip_{axis}")
        if rel:
            data = np.loadtxt(os.path.join(here, rel), ndmin=2)
            # the floesph of those runs always subtracted the first value
            curves[axis] = (data[:, 0], data[:, 1] - data[0, 1])
    out = [("experiment", True, curves)]
    folder = os.path.dirname(os.path.join(here, case["reference.tip_dx"]))
    for stem in ("yang2012_sphfem", "antoci2007_sph"):
        extra = {a: load_series(os.path.join(folder, f"{stem}_tip_{a}.txt")) for a, _ in AXES
                 if os.path.isfile(os.path.join(folder, f"{stem}_tip_{a}.txt"))}
        if extra:
            out.append((stem, False, extra))
    return out


def reference_errors(run):
    """{label: {"dx": Er_d, "dy": Er_d}} from run.json (None where absent)."""
    out = {}
    for label, _, _ in run_references(run):
        out[label] = {axis: run.get(f"er_d_{word}_{label}") for axis, word in AXES}
    if not run.get("references") and out:  # the older run.json's one unlabelled pair
        out["experiment"] = {"dx": run.get("er_d_horizontal"), "dy": run.get("er_d_vertical")}
    return out


def tip_axes(axes, run):
    styles = iter([":", "-.", "--", (0, (1, 3)), (0, (5, 2, 1, 2))])
    for label, primary, curves in run_references(run):
        name = REFERENCE_NAMES.get(label, label) + (" [primary]" if primary else "")
        style = None if label == "experiment" else next(styles, ":")
        for ax, (axis, _) in zip(axes, AXES):
            if axis not in curves:
                continue
            t, d = curves[axis]
            if style is None:
                ax.plot(t, d, "ko", ms=5, label=name)
            else:
                ax.plot(t, d, linestyle=style, color="0.35" if not primary else "k",
                        lw=1.6 if primary else 1.0, label=name)
    for ax, (axis, _) in zip(axes, AXES):
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"tip {axis} [m]")
        ax.set_xlim(0, 0.4)
        ax.grid(alpha=0.3)


def plot_tip(outdir):
    run = fp.read_run(outdir)
    probes = fp.read_probes(outdir)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    tip_axes(axes, run)
    errors = reference_errors(run)
    for ax, (axis, _) in zip(axes, AXES):
        parts = [f"{label} {100 * er[axis]:.1f} %" for label, er in errors.items()
                 if er.get(axis) is not None]
        if parts:
            ax.set_title("Er_d against " + ", ".join(parts), fontsize="small")
        ax.plot(probes["t"], probes[f"tip_{axis}"], "b-", lw=1.5,
                label=f"FloeSPH {run.get('scheme', '')}")
        ax.legend(fontsize="small")
    fig.suptitle(f"{run['case'].get('case.title', '')}\ndx = {run['case'].get('case.dx')} m, "
                 f"solid dx = {run['case'].get('solid.dx', run['case'].get('case.dx'))} m", y=1.04)
    out = os.path.join(outdir, "gate_tip.png")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    print(out)
    plot_energy(outdir, probes)


def plot_energy(outdir, probes):
    terms = ["E_fluid_kin", "E_fluid_pot", "E_fluid_int", "E_solid_kin", "E_solid_el",
             "E_solid_pot"]
    if any(t not in probes for t in terms):
        return
    t = probes["t"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    total = np.zeros_like(t)
    for name in terms:
        change = probes[name] - probes[name][0]
        total += change
        ax.plot(t, change, label=name)
    ax.plot(t, probes["W_interface"], "k--", label="W_interface (work on the solid)")
    ax.plot(t, total, "k-", lw=2, label="total change (dissipation < 0)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("energy change since t = 0 [J/m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    out = os.path.join(outdir, "energy.png")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    print(out)


def plot_compare(outdir, schemes):
    runs = {}
    for s in schemes:
        folder = os.path.join(outdir, s)
        try:
            runs[s] = (fp.read_run(folder), fp.read_probes(folder))
        except fp.PostError as e:
            print(f"warning: {s}: {e}", file=sys.stderr)
    if not runs:
        fp.fail("no scheme output to plot")
    first = next(iter(runs.values()))[0]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    tip_axes(axes, first)
    for s, (run, probes) in runs.items():
        for ax, axis in zip(axes, ("dx", "dy")):
            ax.plot(probes["t"], probes[f"tip_{axis}"], lw=1.3, label=s)
    for ax in axes:
        ax.legend(fontsize="small")
    fig.suptitle(f"Interface schemes on the elastic gate (case.dx = {first['case'].get('case.dx')} m)")
    out = os.path.join(outdir, "compare_tip.png")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    print(out)

    fig, axes = plt.subplots(len(runs), len(SNAP_TIMES), figsize=(3.2 * len(SNAP_TIMES),
                                                                  2.6 * len(runs)), squeeze=False)
    pmax = 1000 * 9.81 * 0.14
    mappable = None
    for row, s in enumerate(runs):
        folder = os.path.join(outdir, s)
        for col, when in enumerate(SNAP_TIMES):
            ax = axes[row][col]
            ax.set_aspect("equal")
            ax.set_xlim(0.0, 0.3)
            ax.set_ylim(-0.005, 0.16)
            ax.set_xticks([])
            ax.set_yticks([])
            try:
                time, path = fp.pick_snapshot(folder, when)
                info = fp.snapshot_info(path)
            except (fp.PostError, OSError) as e:
                ax.set_title(f"{s}: no snapshot", fontsize="small")
                continue
            if abs(time - when) > 0.011:
                ax.set_title(f"{s}: not reached", fontsize="small")
                continue
            for name in info["sets"]:
                d = fp.read_set(path, name)
                if len(d["position"]) == 0:
                    continue
                x, y = d["position"][:, 0], d["position"][:, 1]
                if name == "solid":
                    ax.scatter(x, y, s=0.5, c="red", linewidths=0)
                elif name == "fluid":
                    mappable = ax.scatter(x, y, s=0.5, c=d["pressure"], cmap="viridis", vmin=0,
                                          vmax=pmax, linewidths=0)
                elif name != "ice":
                    ax.scatter(x, y, s=0.5, c="0.6", linewidths=0)
            ax.set_title(f"{s}, t = {time:.2f} s", fontsize="small")
    if mappable is not None:
        fig.colorbar(mappable, ax=axes, label="pressure [Pa]", shrink=0.8)
    out = os.path.join(outdir, "compare_snapshots.png")
    fig.savefig(out, dpi=130, bbox_inches="tight")
    print(out)


def main(argv):
    if len(argv) < 2 or argv[0] not in ("tip", "compare"):
        fp.fail(__doc__.split("\n\n")[1])
    outdir = argv[1]
    if not os.path.isdir(outdir):
        fp.fail(f"output folder {outdir} does not exist")
    try:
        if argv[0] == "tip":
            plot_tip(outdir)
        else:
            plot_compare(outdir, argv[2:])
    except (fp.PostError, OSError, KeyError, ValueError) as e:
        fp.fail(str(e))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
