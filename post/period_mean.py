#!/usr/bin/python3
"""The slow part of probe series: their running mean over one wave period.

    /usr/bin/python3 post/period_mean.py OUTDIR:COLUMN [OUTDIR:COLUMN ...] [--every 1.0]
        [--from 0] [--out FILE.png]

The running mean over exactly one wave period (run.json "wave") removes the first harmonic and
its overtones and leaves what moves slowly: a floe's drift in its `surge`, the mean water level
at an `elevation` gauge (set-down, the tank's long waves and its return flow). Prints each
series' period mean every --every seconds and draws them one panel each (default
FILE = period_mean.png in the current folder).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import floe_analysis as fa  # noqa: E402
import floesph_post as fp  # noqa: E402


def period_mean(t, y, period):
    """(t_mid, running mean of y over one period): y averaged over [t - T/2, t + T/2] with the
    trapezoid rule on the samples (uniform or not), at every sample whose window fits the record."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.size < 2 or t[-1] - t[0] < period:
        raise fa.PostError(f"the record ({t[-1] - t[0] if t.size else 0:.4g} s) is shorter than a period")
    # cumulative trapezoid integral, interpolated at the window ends
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))])
    mid = t[(t - 0.5 * period >= t[0] - 1e-12) & (t + 0.5 * period <= t[-1] + 1e-12)]
    mean = (np.interp(mid + 0.5 * period, t, cum) - np.interp(mid - 0.5 * period, t, cum)) / period
    return mid, mean


def series(spec):
    outdir, sep, column = spec.rpartition(":")
    if not sep or not outdir or not column:
        raise fa.PostError(f"'{spec}': expected OUTDIR:COLUMN")
    if not os.path.isdir(outdir):
        raise fa.PostError(f"no output folder {outdir}")
    run = fp.read_run(outdir)
    run["_outdir"] = outdir
    period = float(fa.wave_of(run)["period"])
    probes = fp.read_probes(outdir)
    if column not in probes:
        raise fa.PostError(f"{outdir}/probes.csv has no '{column}' column; columns: {', '.join(probes)}")
    return period, probes["t"], probes[column]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("series", nargs="+", help="OUTDIR:COLUMN")
    ap.add_argument("--every", type=float, default=1.0, help="print interval [s] (default 1)")
    ap.add_argument("--from", dest="t_from", type=float, default=0.0, help="first printed time [s]")
    ap.add_argument("--out", default="period_mean.png", help="figure (default period_mean.png)")
    args = ap.parse_args(argv)
    try:
        if not args.every > 0:
            raise fa.PostError("--every must be positive")
        got = []
        for spec in args.series:
            period, t, y = series(spec)
            mid, mean = period_mean(t, y, period)
            got.append((spec, period, mid, mean))
    except (fa.PostError, OSError, KeyError, ValueError) as e:
        fp.fail(str(e))
    for spec, period, mid, mean in got:
        times = np.arange(max(args.t_from, mid[0]), mid[-1] + 1e-9, args.every)
        values = np.interp(times, mid, mean)
        print(f"{spec} (period {period:.5g} s):")
        print("  t     " + " ".join(f"{v:>9.2f}" for v in times))
        print("  mean  " + " ".join(f"{v:>9.5f}" for v in values))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(got), 1, figsize=(7, 2.2 * len(got) + 0.6), sharex=True, squeeze=False)
    for ax, (spec, period, mid, mean) in zip(axes[:, 0], got):
        ax.plot(mid, mean, "k-", lw=1.0)
        ax.set_ylabel(spec.rpartition(":")[2], fontsize=8)
        ax.set_title(f"{spec}: mean over one period ({period:.4g} s)", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    plt.close(fig)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
