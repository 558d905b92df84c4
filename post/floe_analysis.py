"""Shared analysis of the floe cases' output (Z19 §5.2-5.3): case keys, floe geometry,
first-harmonic fits over whole wave periods, mid-thickness rows and solid time series.

Used by plot_floe_point_load.py, plot_floe_kinematics.py, plot_floe_drift.py and
plot_floe_flexure.py next to it; reads the output through floesph_post.py.

Conventions (the C++ floe cases write them; see post/theory/README.md):
  run.json "case": key -> value string, repeated values joined by " ; " (apps/CaseConfig.cpp
    flattened()); a JSON list of strings is accepted as well.
  run.json "wave": period, omega, wavenumber, depth, gravity, celerity, stokes_a1, ...
    (apps/Run.cpp writeWaveReport).
  Snapshots: particle set "solid" with "position" and "displacement" (N x 3); the initial
    (Lagrangian) position is position - displacement.
  Vertical is y (the second component), up positive.
"""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import floesph_post as fp  # noqa: E402

PostError = fp.PostError


# ---------------------------------------------------------------------------------------------
# run.json
# ---------------------------------------------------------------------------------------------

def case_values(run, key):
    """All values of case key `key` as a list of strings ([] if absent). Handles both a
    " ; "-joined string (what floesph writes for repeatable keys) and a JSON list."""
    case = run.get("case", {}) or {}
    v = case.get(key)
    if v is None:
        return []
    if isinstance(v, list):
        out = []
        for item in v:
            out.extend(case_values({"case": {key: item}}, key))
        return out
    if isinstance(v, (int, float)):
        return [repr(v)]
    return [p.strip() for p in str(v).split(";") if p.strip()]


def case_float(run, key, default=None):
    """A scalar case key as float, or `default` when absent (PostError if absent without one)."""
    vals = case_values(run, key)
    if not vals:
        if default is None:
            raise PostError(f"run.json: case key '{key}' is missing")
        return float(default)
    try:
        return float(vals[0].split()[0])
    except ValueError as e:
        raise PostError(f"run.json: case key '{key}' = '{vals[0]}' is not a number") from e


def case_numbers(run, key):
    """Each value of a (repeatable) case key as a list of floats: [[x0, y0, x1, y1], ...]."""
    out = []
    for v in case_values(run, key):
        try:
            out.append([float(p) for p in v.split()])
        except ValueError as e:
            raise PostError(f"run.json: case key '{key}' = '{v}' is not a list of numbers") from e
    return out


def gravity(run, default=9.81):
    """|g| from run.json wave.gravity, else the case's fluid.gravity vector, else `default`."""
    wave = run.get("wave") or {}
    if wave.get("gravity"):
        return abs(float(wave["gravity"]))
    vals = case_numbers(run, "fluid.gravity")
    if vals:
        return float(np.linalg.norm(vals[0]))
    return default


def water_density(run, default=1000.0):
    return case_float(run, "fluid.rho0", default)


def wave_of(run):
    """run.json "wave" object; PostError if the run had no wavemaker."""
    wave = run.get("wave")
    if not wave:
        raise PostError("run.json has no \"wave\" object (was the case run with a wavemaker?)")
    for key in ("period", "omega", "wavenumber", "depth", "celerity"):
        if wave.get(key) is None:
            raise PostError(f"run.json wave object lacks '{key}'")
    return wave


def solid_material(run):
    """(E, nu, rho) of the solid from case keys solid.E, solid.nu, solid.rho0 (default 1000 as
    apps/CaseSchema.cpp)."""
    return (case_float(run, "solid.E"), case_float(run, "solid.nu"),
            case_float(run, "solid.rho0", 1000.0))


def plate_box(run, initial=None):
    """(x0, y0, x1, y1) of the floe: the bounding box of the case's solid.plate rectangles, or,
    when the case has none, of the particles' initial positions widened by half a spacing
    (solid.dx, else case.dx)."""
    rects = case_numbers(run, "solid.plate")
    if rects:
        r = np.array([q[:4] for q in rects])
        return float(r[:, 0].min()), float(r[:, 1].min()), float(r[:, 2].max()), float(r[:, 3].max())
    if initial is None:
        raise PostError("run.json has no solid.plate and no particles were given to size the floe")
    dx = case_float(run, "solid.dx", case_float(run, "case.dx", 0.0))
    if dx <= 0:
        dx = row_spacing(initial[:, 1])
    lo, hi = initial[:, :2].min(axis=0), initial[:, :2].max(axis=0)
    return lo[0] - dx / 2, lo[1] - dx / 2, hi[0] + dx / 2, hi[1] + dx / 2


def row_spacing(values):
    """Smallest gap between distinct values (a lattice spacing), ignoring round-off."""
    u = np.unique(np.round(np.asarray(values, dtype=float), 9))
    if len(u) < 2:
        return 0.0
    return float(np.min(np.diff(u)))


# ---------------------------------------------------------------------------------------------
# First-harmonic fits over whole periods
# ---------------------------------------------------------------------------------------------

def last_periods(t, period, n_periods, t_end=None):
    """(t_start, t_end, mask) of the last n_periods whole periods of the record t ending at
    t_end (default its last sample). PostError if the record is shorter."""
    t = np.asarray(t, dtype=float)
    if t.size == 0:
        raise PostError("empty record")
    t_end = float(t[-1]) if t_end is None else float(t_end)
    t_start = t_end - n_periods * period
    # half a sample of slack: a record sampled from 0 at T/m covers exactly n T
    slack = 0.5 * (np.median(np.diff(t)) if t.size > 1 else 0.0)
    if t[0] > t_start + slack + 1e-12:
        raise PostError(f"the record spans {t[-1] - t[0]:.4g} s, shorter than {n_periods} wave "
                        f"periods ({n_periods * period:.4g} s) before t = {t_end:.4g} s")
    mask = (t >= t_start - 1e-9 * period) & (t <= t_end + 1e-9 * period)
    return t_start, t_end, mask


def harmonic_fit(t, y, omega, trend=False):
    """Least-squares fit y ~ mean [+ slope (t - t_mid)] + a cos(omega t) + b sin(omega t).

    Returns dict: mean, slope (0 without trend), amplitude |A|, complex A = a + i b (so that
    the fitted oscillation is Re{A e^{-i omega t}}, phase arg A at t = 0), residual_rms, t_mid,
    fit (the fitted values). Works on several columns at once (y of shape (n,) or (n, m))."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.size < (5 if trend else 4):
        raise PostError(f"too few samples ({t.size}) for a harmonic fit")
    tm = 0.5 * (t[0] + t[-1])
    cols = [np.ones_like(t), np.cos(omega * t), np.sin(omega * t)]
    if trend:
        cols.append(t - tm)
    M = np.column_stack(cols)
    coef, *_ = np.linalg.lstsq(M, y, rcond=None)
    fit = M @ coef
    A = coef[1] + 1j * coef[2]
    return {
        "mean": coef[0], "slope": coef[3] if trend else 0.0 * coef[0],
        "A": A, "amplitude": np.abs(A), "t_mid": tm, "fit": fit,
        "residual_rms": np.sqrt(np.mean((y - fit) ** 2, axis=0)),
    }


def incident_amplitude(run, omega, period, n_periods, incident="stokes", incident_run=None,
                       t_end=None):
    """(amplitude, description) of the incident wave: the second-order Stokes first-harmonic
    amplitude stokes_a1 of run.json (incident = "stokes"), or the first-harmonic amplitude of
    the elevation gauge named `incident` over the last n_periods periods of `incident_run`'s
    probes.csv (an output folder; default: this run's own folder, given as run["_outdir"])."""
    if incident in (None, "", "stokes"):
        wave = wave_of(run)
        a = wave.get("stokes_a1")
        if a is None:
            a = 0.5 * float(wave["height"])
            return a, "H/2 from run.json (no stokes_a1)"
        return float(a), "Stokes-2 first harmonic stokes_a1 (run.json)"
    folder = incident_run or run.get("_outdir")
    probes = fp.read_probes(folder)
    if incident not in probes:
        raise PostError(f"{folder}/probes.csv has no gauge '{incident}' "
                        f"(columns: {', '.join(probes)})")
    t = probes["t"]
    # the same window as the floe run when the gauge record covers it, else its own last periods
    if t_end is not None and t.size and t[-1] >= t_end - 1e-9:
        t0, t1, mask = last_periods(t, period, n_periods, t_end)
    else:
        t0, t1, mask = last_periods(t, period, n_periods)
    fit = harmonic_fit(t[mask], probes[incident][mask], omega)
    return float(fit["amplitude"]), f"gauge '{incident}' of {folder} over t = {t0:.4g}-{t1:.4g} s"


# ---------------------------------------------------------------------------------------------
# Solid particles
# ---------------------------------------------------------------------------------------------

def read_solid(path, set_name="solid"):
    """(initial positions N x 2, displacements N x 2) of a snapshot's solid set."""
    data = fp.read_set(path, set_name, ["displacement"])
    if "displacement" not in data:
        raise PostError(f"{path}: set '{set_name}' has no 'displacement' field")
    pos = np.asarray(data["position"], dtype=float)[:, :2]
    disp = np.asarray(data["displacement"], dtype=float)[:, :2]
    return pos - disp, disp


def lagrangian_order(initial, spacing):
    """Permutation sorting particles by their initial position (x, then y) on the lattice:
    the same material particle gets the same index in every snapshot, whatever order the
    simulator wrote them in."""
    q = np.round(initial / (spacing * 1e-3)).astype(np.int64)
    return np.lexsort((q[:, 1], q[:, 0]))


def mid_rows(initial, y_mid, tol=None):
    """Indices of the particle row(s) whose initial y is nearest y_mid: one row when the
    thickness has an odd number of layers, the two straddling rows (equally near) when even.
    Returns (row_ys, list of index arrays, one per row)."""
    y = initial[:, 1]
    rows = np.unique(np.round(y, 9))
    dist = np.abs(rows - y_mid)
    dmin = dist.min()
    spacing = row_spacing(y) or 1.0
    tol = 1e-6 * spacing if tol is None else tol
    chosen = rows[dist <= dmin + tol]
    return chosen, [np.nonzero(np.abs(y - r) <= tol + 1e-9)[0] for r in chosen]


def mid_row_profile(initial, disp, y_mid):
    """(x, ux, uy) along the mid-thickness: per column of initial x, the displacement of the
    mid row, or the mean of the two rows straddling the mid-thickness."""
    ys, idx = mid_rows(initial, y_mid)
    xs = np.round(initial[np.concatenate(idx), 0], 9)
    cols = np.unique(xs)
    ux = np.zeros(len(cols))
    uy = np.zeros(len(cols))
    count = np.zeros(len(cols))
    for ids in idx:
        j = np.searchsorted(cols, np.round(initial[ids, 0], 9))
        np.add.at(ux, j, disp[ids, 0])
        np.add.at(uy, j, disp[ids, 1])
        np.add.at(count, j, 1)
    return cols, ux / count, uy / count


def rigid_fit(initial, disp):
    """Least-squares rigid (small) motion of the whole body: u ~ c + theta z x (r - r_c), i.e.
    u_x = c_x - theta (y - y_c), u_y = c_y + theta (x - x_c), r_c the particles' mean initial
    position. Returns (c_x, c_y, theta, x_c, y_c). This is the rigid part the simulator's
    flexure probe removes (flexure = vertical displacement minus this rigid motion)."""
    rc = initial.mean(axis=0)
    d = initial - rc
    c = disp.mean(axis=0)
    u = disp - c
    theta = np.sum(u[:, 1] * d[:, 0] - u[:, 0] * d[:, 1]) / np.sum(d[:, 0] ** 2 + d[:, 1] ** 2)
    return c[0], c[1], theta, rc[0], rc[1]


def solid_series(outdir, t_start, t_end, set_name="solid"):
    """Snapshots with t_start <= t <= t_end as (times, initial N x 2, disp T x N x 2), the
    particles in the same (Lagrangian) order in every snapshot."""
    snaps = [(t, p) for t, p in fp.list_snapshots(outdir) if t_start - 1e-9 <= t <= t_end + 1e-9]
    if not snaps:
        raise PostError(f"no snapshots in {outdir} between t = {t_start:.4g} and {t_end:.4g} s")
    times, disps, ref = [], [], None
    for t, path in snaps:
        init, disp = read_solid(path, set_name)
        if ref is None:
            spacing = row_spacing(init[:, 0]) or row_spacing(init[:, 1]) or 1.0
            order = lagrangian_order(init, spacing)
            ref = init[order]
        else:
            order = lagrangian_order(init, spacing)
            if init.shape != ref.shape or np.max(np.abs(init[order] - ref)) > 1e-3 * spacing:
                raise PostError(f"{path}: the solid's particles differ from the first snapshot's")
        times.append(t)
        disps.append(disp[order])
    return np.array(times), ref, np.array(disps)
