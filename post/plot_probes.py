#!/usr/bin/python3
"""Every probe of a run against time, one panel per probe; other runs overlaid with --compare.

    /usr/bin/python3 post/plot_probes.py OUTDIR [--out FILE.png]
    /usr/bin/python3 post/plot_probes.py OUTDIR --compare OTHER [OTHER ...] \
        [--labels A B ...] [--probes NAME ...] [--out FILE.png]

Reads OUTDIR/probes.csv and writes OUTDIR/probes.png (or FILE.png, relative to OUTDIR). A run
resumed from another (`floesph run --resume`) reads as one run (floesph_post.read_probes).
With --compare each panel holds one line per run (OUTDIR first); a probe that a run lacks is
left out of that run's lines, with a note. --probes picks the panels (default: every probe of
OUTDIR, then those only the other runs have); --labels names the runs in the legend
(default: the folders' names).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import floesph_post as fp

UNITS = {"p": "Pa", "front": "m", "speed": "m/s", "eta": "m", "tip": "m", "surge": "m",
         "heave": "m", "pitch": "rad", "flexure": "m", "tension": "N/m"}


def unit_of(name):
    # the longest matching key first ('pitch' before 'p')
    for prefix, unit in sorted(UNITS.items(), key=lambda kv: -len(kv[0])):
        if name.startswith(prefix) or name.endswith(prefix):
            return unit
    return ""


def panels(runs, wanted=None):
    """The panels to draw: [(probe name, [(run label, t, values), ...]), ...].

    runs: [(label, probes dict as read_probes gives it), ...], the first run's probes first.
    wanted: the probe names to draw, in that order (None: all, the first run's order, then
    the names only later runs have). Raises fp.PostError for a wanted name no run has, or
    when there is nothing to draw. Returns also the notes [(label, name)] of runs lacking a
    probe that another run has."""
    names = []
    for _, probes in runs:
        names += [n for n in probes if n != "t" and n not in names]
    if not names:
        raise fp.PostError("no run has a probe column")
    if wanted:
        unknown = [n for n in wanted if n not in names]
        if unknown:
            raise fp.PostError(f"no run has the probe(s) {', '.join(unknown)}; the runs have: "
                               f"{', '.join(names)}")
        names = list(wanted)
    out, missing = [], []
    for name in names:
        lines = []
        for label, probes in runs:
            if name in probes:
                lines.append((label, probes["t"], probes[name]))
            else:
                missing.append((label, name))
        out.append((name, lines))
    return out, missing


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--out", default="probes.png")
    ap.add_argument("--compare", nargs="+", default=[], metavar="OTHER",
                    help="output folders of other runs to overlay")
    ap.add_argument("--labels", nargs="+", metavar="LABEL",
                    help="legend labels, one per run (OUTDIR first)")
    ap.add_argument("--probes", nargs="+", metavar="NAME", help="the probes to draw")
    args = ap.parse_args(argv)
    folders = [args.outdir] + args.compare
    labels = args.labels or [os.path.basename(os.path.normpath(f)) for f in folders]
    if len(labels) != len(folders):
        fp.fail(f"--labels gives {len(labels)} label(s) for {len(folders)} run(s)")
    try:
        runs = [(label, fp.read_probes(f)) for label, f in zip(labels, folders)]
        drawn, missing = panels(runs, args.probes)
    except fp.PostError as e:
        fp.fail(str(e))
    for label, name in missing:
        print(f"note: {label} has no probe {name}", file=sys.stderr)
    fig, axes = plt.subplots(len(drawn), 1, figsize=(7, 2.2 * len(drawn) + 0.6), sharex=True,
                             squeeze=False)
    for ax, (name, lines) in zip(axes[:, 0], drawn):
        for label, t, y in lines:
            ax.plot(t, y, lw=1.2 if len(runs) == 1 else 0.9, label=label)
        unit = unit_of(name)
        ax.set_ylabel(f"{name} [{unit}]" if unit else name)
        ax.grid(alpha=0.4)
    if len(runs) > 1:
        axes[0, 0].legend(fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    title = ""
    try:
        title = fp.read_run(args.outdir).get("case", {}).get("case.title", "")
    except fp.PostError:
        pass
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    out = args.out if os.path.isabs(args.out) else os.path.join(args.outdir, args.out)
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()
