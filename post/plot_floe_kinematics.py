#!/usr/bin/python3
"""Wave-induced surge, heave, pitch and drift of a free floe against small-floe linear theory
(Z19 §5.2, Figs. 13-14).

    /usr/bin/python3 post/plot_floe_kinematics.py OUTDIR [--periods 5]
        [--incident stokes|GAUGE] [--incident-run OTHER_OUTDIR] [--incident-gauge GAUGE] [--end T]
        [--surge surge] [--heave heave] [--pitch pitch] [--strict]

Reads OUTDIR/probes.csv (t, surge, heave [m, displacement of the floe's mass centroid], pitch
[rad, counter-clockwise positive], optional mooring_tension_*) and OUTDIR/run.json (its "wave"
object: period, omega, wavenumber, depth, celerity, stokes_a1).

Over the last N whole wave periods (default 5) each probe is fitted by least squares with its
first harmonic at omega, a cos(omega t) + b sin(omega t), plus its mean (and, for surge, a
linear trend: the drift). RAOs = first-harmonic amplitude / incident amplitude, where the
incident amplitude is (--incident)
  stokes (default)   the second-order Stokes first-harmonic amplitude stokes_a1 of run.json;
  GAUGE              the first-harmonic amplitude of elevation gauge GAUGE in the probes.csv of
                     --incident-run (the same tank without the floe), or of this run when no
                     --incident-run is given (--incident-gauge GAUGE is the same as --incident
                     GAUGE).
--end T analyses the N periods ending at T instead of the record's last ones.
Drift velocity = the surge trend's slope / the celerity c. Also reported (NUMERICS §6): the
mean of (successive surge peak displacement) / (time between them) over the window.

Small-floe theory (post/theory/linear_floe.py): heave RAO 1, surge RAO coth(kd), drift = the
surface Stokes drift u_s(0)/c = (ka)^2 cosh(2kd)/(2 sinh^2 kd) (Z19 (31)). Targets: heave RAO
within 10 % of 1, surge RAO within 15 % of coth(kd), drift between 0.8 and 3 Stokes drifts.
Pitch is reported as amplitude / (k a) (the wave slope), with no target. Also reported, not a
target: the drift over the closed-tank surface drift u_s(0) - Q/d, what a surface water particle
of a tank closed at both ends drifts at once the return current carries the waves' mass
transport Q back, and that drift's mean over the floe's Archimedes draft (post/theory/
linear_floe.py).

Writes OUTDIR/floe_kinematics.png (surge, heave, pitch time series with the fits, like Z19
Fig. 13), OUTDIR/floe_kinematics_errors.md and OUTDIR/floe_kinematics_errors.csv. Exit status 2
on missing input; with --strict also 1 when a target is missed.
"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import floe_analysis as fa  # noqa: E402
import floesph_post as fp  # noqa: E402
from theory import linear_floe as lf  # noqa: E402

HEAVE_TOL = 0.10
SURGE_TOL = 0.15
DRIFT_RANGE = (0.8, 3.0)


def peak_drift(t, x, period):
    """Mean of (x at a surge peak - x at the previous peak) / (their time difference) over the
    record (NUMERICS §6, Z19 §5.2). The peaks are those of the record minus its linear trend:
    the largest sample in each whole period (skipped when it sits on the period's edge, i.e.
    the peak belongs to a neighbour), refined by a parabola through it and its two
    neighbours; x there is the trend plus the parabola. NaN with fewer than two peaks."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.size < 5:
        return math.nan
    trend = np.polyfit(t, x, 1)
    r = x - np.polyval(trend, t)
    peaks = []
    for j in range(int(round((t[-1] - t[0]) / period))):
        m = np.nonzero((t >= t[0] + j * period) & (t < t[0] + (j + 1) * period))[0]
        if m.size < 3:
            continue
        i = m[np.argmax(r[m])]
        if i in (m[0], m[-1]):
            continue
        c = np.polyfit(t[i - 1:i + 2] - t[i], r[i - 1:i + 2], 2)
        dt = -c[1] / (2 * c[0]) if c[0] < 0 else 0.0
        dt = min(max(dt, t[i - 1] - t[i]), t[i + 1] - t[i])
        peaks.append((t[i] + dt, np.polyval(trend, t[i] + dt) + np.polyval(c, dt)))
    if len(peaks) < 2:
        return math.nan
    pk = np.array(peaks)
    return float(np.mean(np.diff(pk[:, 1]) / np.diff(pk[:, 0])))


def analyse(outdir, periods=5, incident="stokes", incident_run=None, names=None, t_end=None):
    """Fits, RAOs, drift and the theory of the run in outdir over the `periods` whole periods
    ending at t_end (default: the record's end). Returns a dict."""
    names = {"surge": "surge", "heave": "heave", "pitch": "pitch", **(names or {})}
    if periods < 1:
        raise fa.PostError("--periods must be >= 1")
    run = fp.read_run(outdir)
    run["_outdir"] = outdir
    wave = fa.wave_of(run)
    probes = fp.read_probes(outdir)
    for key, col in names.items():
        if col not in probes:
            raise fa.PostError(f"{outdir}/probes.csv has no '{col}' column ({key}); columns: "
                               f"{', '.join(probes)}")
    T, omega, k, d, c = (float(wave[q]) for q in ("period", "omega", "wavenumber", "depth", "celerity"))
    t = probes["t"]
    t0, t1, mask = fa.last_periods(t, T, periods, t_end)
    tw = t[mask]
    fits = {
        "surge": fa.harmonic_fit(tw, probes[names["surge"]][mask], omega, trend=True),
        "heave": fa.harmonic_fit(tw, probes[names["heave"]][mask], omega),
        "pitch": fa.harmonic_fit(tw, probes[names["pitch"]][mask], omega),
    }
    a, a_src = fa.incident_amplitude(run, omega, T, periods, incident, incident_run, t1)
    if not a > 0:
        raise fa.PostError(f"incident amplitude {a} from {a_src} is not positive")
    heave_rao = float(fits["heave"]["amplitude"]) / a
    surge_rao = float(fits["surge"]["amplitude"]) / a
    pitch_rao = float(fits["pitch"]["amplitude"]) / (k * a)
    drift = float(fits["surge"]["slope"]) / c
    drift_peaks = peak_drift(tw, probes[names["surge"]][mask], T) / c
    surge_th = lf.surge_rao(k, d)
    stokes = lf.stokes_drift(a, omega, k, d) / c
    ratio = drift / stokes
    # not a target: what a surface particle of a closed tank drifts at (the return current
    # carries the waves' mass transport back; post/theory/linear_floe.py)
    closed = lf.closed_tank_drift(a, omega, k, d) / c
    # and its mean over the floe's Archimedes draft (rho_s / rho_w) t, which a floe spans
    draft = floe_draft(run)
    closed_draft = lf.depth_mean_drift(a, omega, k, d, draft) / c if draft else None
    moorings = {n: (float(np.mean(v[mask])), float(np.max(v[mask])))
                for n, v in probes.items() if n.startswith("mooring_tension")}
    return {
        "outdir": outdir, "periods": periods, "t_start": t0, "t_end": t1, "period": T,
        "omega": omega, "k": k, "depth": d, "celerity": c, "kd": k * d, "a": a, "ka": k * a,
        "incident_source": a_src, "names": names, "fits": fits, "t": t, "probes": probes,
        "mask": mask, "heave_rao": heave_rao, "surge_rao": surge_rao, "pitch_rao": pitch_rao,
        "drift_over_c": drift, "drift_peaks_over_c": drift_peaks, "surge_rao_theory": surge_th,
        "stokes_over_c": stokes, "drift_ratio": ratio, "moorings": moorings,
        "closed_tank_over_c": closed, "closed_tank_ratio": drift / closed, "draft": draft,
        "closed_draft_over_c": closed_draft,
        "closed_draft_ratio": drift / closed_draft if closed_draft else None,
        "pass_heave": abs(heave_rao - 1.0) <= HEAVE_TOL,
        "pass_surge": abs(surge_rao / surge_th - 1.0) <= SURGE_TOL,
        "pass_drift": DRIFT_RANGE[0] <= ratio <= DRIFT_RANGE[1],
    }


def floe_draft(run):
    """Archimedes draft (rho_s / rho_w) x thickness of the first solid.plate, or None when the
    case does not say (no plate, or a floe denser than the water)."""
    plates = fa.case_numbers(run, "solid.plate")
    if not plates:
        return None
    ratio = fa.case_float(run, "solid.rho0", 1000.0) / fa.case_float(run, "fluid.rho0", 1000.0)
    draft = ratio * (plates[0][3] - plates[0][1])
    return draft if 0.0 < ratio < 1.0 else None


def verdict(ok):
    return "PASS" if ok else "MISS"


def table_rows(r):
    rows = [
        ("heave RAO", f"{r['heave_rao']:.4f}", "1", f"{100 * (r['heave_rao'] - 1):+.1f} %",
         f"within {100 * HEAVE_TOL:.0f} %", verdict(r["pass_heave"])),
        ("surge RAO", f"{r['surge_rao']:.4f}", f"{r['surge_rao_theory']:.4f} (coth kd)",
         f"{100 * (r['surge_rao'] / r['surge_rao_theory'] - 1):+.1f} %",
         f"within {100 * SURGE_TOL:.0f} %", verdict(r["pass_surge"])),
        ("drift / c (trend)", f"{r['drift_over_c']:.5f}", f"{r['stokes_over_c']:.5f} (Stokes u_s(0)/c)",
         f"{r['drift_ratio']:.2f} x Stokes", f"{DRIFT_RANGE[0]}-{DRIFT_RANGE[1]} x Stokes",
         verdict(r["pass_drift"])),
        ("drift / c (surge peaks)", f"{r['drift_peaks_over_c']:.5f}", "", "", "", ""),
        ("drift / c (trend)", f"{r['drift_over_c']:.5f}",
         f"{r['closed_tank_over_c']:.5f} (closed tank u_s(0) - Q/d)",
         f"{r['closed_tank_ratio']:.2f} x closed tank", "(not a target)", ""),
    ]
    if r.get("closed_draft_over_c"):
        rows.append(("drift / c (trend)", f"{r['drift_over_c']:.5f}",
                     f"{r['closed_draft_over_c']:.5f} (closed tank, mean over the "
                     f"{1000 * r['draft']:.1f} mm draft)", f"{r['closed_draft_ratio']:.2f} x",
                     "(not a target)", ""))
    rows.append(("pitch / (k a)", f"{r['pitch_rao']:.4f}", "", "", "", ""))
    return rows


def write_outputs(r, outdir):
    header = ("quantity", "SPH", "theory", "difference", "target", "result")
    rows = table_rows(r)
    with open(os.path.join(outdir, "floe_kinematics_errors.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    with open(os.path.join(outdir, "floe_kinematics_errors.md"), "w", encoding="utf-8") as f:
        f.write(f"# Floe kinematics over t = {r['t_start']:.4g}-{r['t_end']:.4g} s "
                f"({r['periods']} periods of {r['period']:.4g} s)\n\n")
        f.write(f"Incident amplitude a = {r['a']:.5g} m ({r['incident_source']}); k = {r['k']:.5g} 1/m, "
                f"kd = {r['kd']:.4g}, ka = {r['ka']:.4g}, c = {r['celerity']:.5g} m/s. Theory: "
                f"small-floe linear limits (post/theory/linear_floe.py), Stokes drift Z19 (31).\n\n")
        f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(row) + " |\n")
        for n, (mean, mx) in r["moorings"].items():
            f.write(f"\n{n}: mean {mean:.4g} N/m, max {mx:.4g} N/m over the window\n")
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    t, mask = r["t"], r["mask"]
    labels = {"surge": "surge [m]", "heave": "heave [m]", "pitch": "pitch [rad]"}
    for ax, key in zip(axes, ("surge", "heave", "pitch")):
        ax.plot(t, r["probes"][r["names"][key]], "k-", lw=0.8, label="SPH")
        ax.plot(t[mask], r["fits"][key]["fit"], "r--", lw=1.0, label="fit: mean + trend + first harmonic"
                if key == "surge" else "fit: mean + first harmonic")
        ax.axvspan(r["t_start"], r["t_end"], color="0.92", zorder=0)
        ax.set_ylabel(labels[key])
        ax.legend(fontsize=7, loc="upper left")
    axes[0].set_title(f"heave RAO {r['heave_rao']:.3f} (1), surge RAO {r['surge_rao']:.3f} "
                      f"(coth kd = {r['surge_rao_theory']:.3f}), drift/c {r['drift_over_c']:.4f} "
                      f"(Stokes {r['stokes_over_c']:.4f}); ka = {r['ka']:.3f}", fontsize=9)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    png = os.path.join(outdir, "floe_kinematics.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png


def add_incident_arguments(ap, probe_names=True):
    ap.add_argument("--periods", type=int, default=5,
                    help="whole wave periods at the end of the record to analyse (default 5)")
    ap.add_argument("--incident", default="stokes",
                    help="incident amplitude: stokes (run.json stokes_a1, default) or a gauge name")
    ap.add_argument("--incident-gauge", default=None,
                    help="elevation gauge for the incident amplitude (same as --incident GAUGE)")
    ap.add_argument("--incident-run", default=None,
                    help="output folder of the tank without the floe, holding the gauge")
    ap.add_argument("--end", type=float, default=None,
                    help="end of the analysed window [s] (default: the record's end); e.g. to "
                         "measure before a tank's return flow reaches the floe")
    if probe_names:
        ap.add_argument("--surge", default="surge", help="surge probe name (default surge)")
        ap.add_argument("--heave", default="heave", help="heave probe name (default heave)")
        ap.add_argument("--pitch", default="pitch", help="pitch probe name (default pitch)")


def incident_choice(args):
    if args.incident_gauge:
        return args.incident_gauge
    if args.incident_run and args.incident == "stokes":
        fp.fail("--incident-run needs a gauge: --incident-gauge NAME")
    return args.incident


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    add_incident_arguments(ap)
    ap.add_argument("--strict", action="store_true", help="exit 1 when a target is missed")
    args = ap.parse_args(argv)
    try:
        if not os.path.isdir(args.outdir):
            raise fa.PostError(f"no output folder {args.outdir}")
        r = analyse(args.outdir, args.periods, incident_choice(args), args.incident_run,
                    {"surge": args.surge, "heave": args.heave, "pitch": args.pitch}, args.end)
        png = write_outputs(r, args.outdir)
    except (fa.PostError, OSError, KeyError, ValueError) as e:
        fp.fail(str(e))
    if args.periods < 5:
        print(f"warning: {args.periods} periods analysed; the validation asks for at least 5",
              file=sys.stderr)
    print(f"window t = {r['t_start']:.5g}-{r['t_end']:.5g} s ({r['periods']} periods of "
          f"{r['period']:.5g} s); incident a = {r['a']:.5g} m ({r['incident_source']}); "
          f"k = {r['k']:.5g} 1/m, kd = {r['kd']:.4g}, ka = {r['ka']:.4g}")
    print(f"{'quantity':<24} {'SPH':>10} {'theory':>30} {'difference':>16} {'target':>18}  result")
    for row in table_rows(r):
        print(f"{row[0]:<24} {row[1]:>10} {row[2]:>30} {row[3]:>16} {row[4]:>18}  {row[5]}")
    for n, (mean, mx) in r["moorings"].items():
        print(f"{n}: mean {mean:.4g}, max {mx:.4g}")
    print(f"wrote {png}, floe_kinematics_errors.md/.csv")
    if args.strict and not (r["pass_heave"] and r["pass_surge"] and r["pass_drift"]):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
