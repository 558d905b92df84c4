#!/usr/bin/python3
"""Er_d of a coupled run's tip probes against any reference curve (NUMERICS §7).

    /usr/bin/python3 post/tip_error.py OUTDIR [REF_DX REF_DY] [--t-max 0.4] [--offset auto|always|never]

OUTDIR holds the run's probes.csv (columns tip_dx, tip_dy); REF_DX / REF_DY are "time value"
files. Er_d = sqrt(sum (d(t_k) - d0_k)^2) / sqrt(sum d0_k^2) over the reference samples t_k in
[0, t_max] that the run covers, d(t_k) interpolated linearly, as `floesph` computes it against
each reference of the case. --offset auto (the default) subtracts a reference's first value
only when it is sampled within 5 ms of t = 0, as `floesph` does (apps/TipError.hpp): the
experiment's first sample is a digitisation offset, but Yang et al. 2012's dx curve starts at
0.014 s with a real 1.3 mm. Prints one line per axis.

Without REF_DX / REF_DY: every reference of the run (run.json "references", from the case's
reference.series lines), each against the probe it names, one line per probe and reference;
with --offset auto and t_max 0.4 the figures are floesph's own er_d_* of run.json.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np

import floesph_post as fp


def reference(path, offset):
    if not os.path.isfile(path):
        fp.fail(f"no reference file {path}")
    data = np.loadtxt(path, ndmin=2)
    if data.shape[1] < 2 or data.shape[0] < 2:
        fp.fail(f"{path}: expected at least two lines of 'time value'")
    t, d = data[:, 0], data[:, 1]
    if offset == "always" or (offset == "auto" and abs(t[0]) < 5e-3):
        d = d - d[0]
    return t, d


def relative_error(ts, ds, tr, dr, t_max):
    use = (tr >= 0.0) & (tr <= t_max) & (tr >= ts[0]) & (tr <= ts[-1])
    if not use.any():
        return float("nan"), 0
    d = np.interp(tr[use], ts, ds)
    den = np.sqrt(np.sum(dr[use] ** 2))
    return float(np.sqrt(np.sum((d - dr[use]) ** 2)) / den), int(use.sum())


def case_references(outdir):
    """[(probe, label, file)] of the run's run.json, the primary reference first."""
    try:
        run = fp.read_run(outdir)
    except fp.PostError as e:
        fp.fail(str(e))
    refs = run.get("references")
    if not refs:
        fp.fail(f"{outdir}/run.json lists no references (a case without reference.series, or "
                "a run of before it): give REF_DX and REF_DY")
    out = []
    for label, entry in sorted(refs.items(), key=lambda kv: not kv[1].get("primary")):
        for word in ("horizontal", "vertical"):
            if word in entry:
                out.append((entry[word]["probe"], label, entry[word]["file"]))
    return out


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("outdir")
    p.add_argument("ref_dx", nargs="?")
    p.add_argument("ref_dy", nargs="?")
    p.add_argument("--t-max", type=float, default=0.4)
    p.add_argument("--offset", choices=("auto", "always", "never"), default="auto")
    a = p.parse_args(argv)
    if (a.ref_dx is None) != (a.ref_dy is None):
        fp.fail("give both REF_DX and REF_DY, or neither (the run's own references)")
    try:
        probes = fp.read_probes(a.outdir)
    except fp.PostError as e:
        fp.fail(str(e))
    if a.ref_dx is None:
        for probe, label, ref in case_references(a.outdir):
            if probe not in probes:
                fp.fail(f"{a.outdir}: no {probe} probe")
            tr, dr = reference(ref, a.offset)
            er, n = relative_error(probes["t"], probes[probe], tr, dr, a.t_max)
            print(f"{probe} vs {label}: Er_d = {100.0 * er:.2f} % over {n} samples of {ref}")
        return
    for axis, ref in (("tip_dx", a.ref_dx), ("tip_dy", a.ref_dy)):
        if axis not in probes:
            fp.fail(f"{a.outdir}: no {axis} probe")
        tr, dr = reference(ref, a.offset)
        er, n = relative_error(probes["t"], probes[axis], tr, dr, a.t_max)
        print(f"{axis}: Er_d = {100.0 * er:.2f} % over {n} samples of {ref}")


if __name__ == "__main__":
    main(sys.argv[1:])
