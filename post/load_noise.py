#!/usr/bin/env python3
"""The step-to-step noise of a coupled run's interface load: the rms of a probe (load_x or
load_y, N/m) minus its running mean over WINDOW seconds. A run with a probe line every step
(`--probes.interval=1e-6`) shows there whether the staggered coupling is quiet or diverging
(docs/PERFORMANCE.md, "The coupled step's added-mass limit").

    /usr/bin/python3 post/load_noise.py OUTDIR... [--probe load_x] [--window 0.002]

Prints per folder: the steps, the noise rms, the probe's mean, and the tip_dx or flexure_mid
probe's last value when the run has one.
"""

import argparse
import sys

import numpy as np

from floesph_post import PostError, fail, read_probes


def load_noise(t, y, window):
    """rms of y minus its centred running mean over `window` (in t's units; at least 3
    samples), over the samples whose whole window lies inside the record, and the mean of y
    there. Sampling must be about uniform (one line per step)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if len(t) < 2:
        raise PostError("fewer than two samples")
    dt = float(np.mean(np.diff(t)))
    w = max(3, int(round(window / dt)))
    if len(y) <= 2 * w:
        raise PostError(f"{len(y)} samples: too few for a {window:g} s window ({w} samples)")
    mean = np.convolve(y, np.ones(w) / w, "same")
    inner = slice(w, len(y) - w)
    return float(np.sqrt(np.mean((y - mean)[inner] ** 2))), float(np.mean(y[inner]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outdirs", nargs="+", help="output folders (or probes.csv files)")
    ap.add_argument("--probe", default="load_x", help="probe column (default load_x)")
    ap.add_argument("--window", type=float, default=0.002,
                    help="running-mean window in s (default 0.002)")
    a = ap.parse_args(argv)
    if not a.window > 0:
        fail("--window must be positive")
    for d in a.outdirs:
        try:
            p = read_probes(d)
            if a.probe not in p:
                raise PostError(f"no probe {a.probe} (has {', '.join(p)})")
            rms, mean = load_noise(p["t"], p[a.probe], a.window)
        except (OSError, PostError) as e:
            fail(f"{d}: {e}")
        extra = ""
        for name, scale, unit in (("tip_dx", 1e3, "mm"), ("flexure_mid", 1e3, "mm")):
            if name in p:
                extra = f", {name} at the end {scale * p[name][-1]:.3f} {unit}"
        print(f"{d}: {len(p['t']) - 1} steps, {a.probe} noise rms {rms:.2f} N/m, "
              f"mean {mean:.2f} N/m{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
