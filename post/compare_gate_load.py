#!/usr/bin/python3
"""The fluid's load on the elastic gate, FloeSPH against SPHinXsys (project issue 14, "Why the
two codes differ": the interface force).

    /usr/bin/python3 post/compare_gate_load.py FLOESPH_OUTDIR SPHINXSYS_DAT [SPHINXSYS_DAT ...]
        [--out PNG] [--window SECONDS]

FLOESPH_OUTDIR is a coupled gate run (its probes.csv has load_x, load_y: the net interface force
on the solid, N per metre of span). Each SPHINXSYS_DAT is a file SPHinXsys's
ReducedQuantityRecording<QuantitySummation<Vecd>> writes for the gate's "PressureForceFromFluid"
(columns run_time, F_x, F_y). SPHinXsys's gate case works in mm, ms and rho_f = 1, so its time
is divided by 1000 and its force is already N/m (rho_f U^2 L = 1000 kg/m^3 (1 m/s)^2 1 mm).
Its water stands on the other side of the gate (x > gate there, x < gate here), so its F_x is
mirrored. How the SPHinXsys files were made: docs/VALIDATION.md, "Why the two codes differ".

Both series are noisy at the acoustic scale; each is averaged over a centred window (default
5 ms) on a common 0.5 ms grid. Prints, per series, the peak of the averaged F_x and its time, the
impulse of F_x over [0, 0.1], [0, 0.16] and [0, 0.4] s, and the mean F_x over [0.25, 0.4] s;
draws both averaged series (F_x and F_y) in one figure (default FLOESPH_OUTDIR/gate_load.png).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np

import floesph_post as fp

GRID = 5e-4
IMPULSE_WINDOWS = ((0.0, 0.1), (0.0, 0.16), (0.0, 0.4))
LATE = (0.25, 0.4)


def read_sphinxsys_force(path):
    """(t [s], fx [N/m], fy [N/m]) of a SPHinXsys reduced-quantity file, fx mirrored."""
    try:
        with open(path, encoding="utf-8") as f:
            header = f.readline()
            data = np.loadtxt(f, ndmin=2)
    except OSError as e:
        fp.fail(f"cannot read {path}: {e.strerror}")
    except ValueError as e:
        fp.fail(f"{path}: not a table of numbers below its header ({e})")
    if "run_time" not in header or data.shape[1] < 3:
        fp.fail(f"{path}: expected a header with run_time and two force columns "
                f"(SPHinXsys QuantitySummation<Vecd>), got {header.strip()!r}")
    return data[:, 0] * 1e-3, -data[:, 1], data[:, 2]


def read_floesph_load(outdir):
    """(t [s], load_x, load_y) of a FloeSPH coupled run."""
    try:
        probes = fp.read_probes(os.path.join(outdir, "probes.csv"))
    except fp.PostError as e:
        fp.fail(str(e))
    for key in ("t", "load_x", "load_y"):
        if key not in probes:
            fp.fail(f"{outdir}/probes.csv has no {key} column: not a coupled run")
    return probes["t"], probes["load_x"], probes["load_y"]


def averaged(t, f, window, t_end):
    """f averaged over a centred window of the given width, on the grid 0, GRID, ... t_end. The
    series is first interpolated on a fine uniform grid so that uneven sampling weighs right."""
    fine = np.arange(0.0, t_end + GRID / 2, GRID / 10)
    g = np.interp(fine, t, f)
    n = 2 * int(round(window / (GRID / 5))) + 1  # odd, so that the window is centred
    kernel = np.ones(n) / n
    smooth = np.convolve(g, kernel, mode="same")
    # the ends see part of the window only: renormalise by the weight actually used
    weight = np.convolve(np.ones_like(g), kernel, mode="same")
    grid = np.arange(0.0, t_end + GRID / 2, GRID)
    return grid, np.interp(grid, fine, smooth / weight)


def impulse(t, f, a, b):
    m = (t >= a) & (t <= b)
    return float(np.trapz(f[m], t[m]))


def summary(t, fx, window):
    t_end = float(t[-1])
    grid, ax = averaged(t, fx, window, t_end)
    k = int(np.argmax(ax))
    out = {"peak_fx": float(ax[k]), "peak_time": float(grid[k]), "t_end": t_end}
    for a, b in IMPULSE_WINDOWS:
        out[f"impulse_{a:g}_{b:g}"] = impulse(t, fx, a, b) if t_end >= b else None
    m = (t >= LATE[0]) & (t <= LATE[1])
    out["late_mean_fx"] = float(np.mean(fx[m])) if t_end >= LATE[1] and m.any() else None
    return out


def print_table(rows):
    cols = ["peak_fx", "peak_time"] + [f"impulse_{a:g}_{b:g}" for a, b in IMPULSE_WINDOWS] + [
        "late_mean_fx"]
    print("| series | peak F_x (N/m) | at (s) | " + " | ".join(
        f"impulse {a:g}-{b:g} s (N s/m)" for a, b in IMPULSE_WINDOWS) + " | mean F_x 0.25-0.4 s |")
    print("|---" * (len(cols) + 1) + "|")
    for name, s in rows:
        cells = []
        for c in cols:
            v = s[c]
            cells.append("—" if v is None else (f"{v:.3f}" if c == "peak_time" else f"{v:.2f}"))
        print(f"| {name} | " + " | ".join(cells) + " |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("floesph_outdir")
    ap.add_argument("sphinxsys_dat", nargs="+")
    ap.add_argument("--out", help="figure path (default FLOESPH_OUTDIR/gate_load.png)")
    ap.add_argument("--window", type=float, default=5e-3, help="averaging window, s")
    args = ap.parse_args(argv)
    if not args.window > 0:
        fp.fail("--window must be positive")

    series = [("FloeSPH " + os.path.basename(os.path.normpath(args.floesph_outdir)),
               read_floesph_load(args.floesph_outdir))]
    for path in args.sphinxsys_dat:
        name = os.path.splitext(os.path.basename(path))[0]
        series.append(("SPHinXsys " + name.removeprefix("sphinxsys_"),
                       read_sphinxsys_force(path)))

    print_table([(name, summary(t, fx, args.window)) for name, (t, fx, _) in series])

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name, (t, fx, fy) in series:
        for axis, f in zip(axes, (fx, fy)):
            grid, a = averaged(t, f, args.window, float(t[-1]))
            axis.plot(grid, a, label=name)
    axes[0].set_ylabel("F_x on the gate (N/m)\n(towards the dry side)")
    axes[1].set_ylabel("F_y on the gate (N/m)")
    axes[1].set_xlabel("t (s)")
    axes[0].set_title(f"Fluid load on the elastic gate, {args.window * 1e3:g} ms average")
    axes[0].legend(fontsize=8)
    for axis in axes:
        axis.grid(alpha=0.3)
    out = args.out or os.path.join(args.floesph_outdir, "gate_load.png")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
