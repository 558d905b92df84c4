"""Fake FloeSPH output folders (run.json, probes.csv, HDF5 snapshots) with known content, in the
layout of apps/io/RunReport.cpp, apps/io/ProbeWriter and apps/io/SnapshotWriter.cpp, for the
tests of the floe analysis scripts."""

import json
import os

import h5py
import numpy as np

from theory import linear_floe as lf


def wave_report(period=0.8, height=0.02, depth=0.5, g=9.81):
    """A run.json "wave" object for a linear wave (stokes_a1 = H/2 here)."""
    w = lf.LinearWave(depth, period=period, gravity=g)
    return {"period": period, "height": height, "depth": depth, "gravity": g,
            "ramp_periods": 2, "madsen": False, "start_time": 0.0, "x0": 0.0, "still_level": depth,
            "wavenumber": w.k, "omega": w.omega, "wavelength": w.wavelength,
            "celerity": w.celerity, "stokes_a1": height / 2, "stokes_a2": 0.0}


def write_run(folder, case, wave=None, status="finished"):
    """run.json with the flattened case (values as strings, as floesph writes them)."""
    os.makedirs(folder, exist_ok=True)
    report = {"version": "test", "case": case, "status": status}
    if wave is not None:
        report["wave"] = wave
    with open(os.path.join(folder, "run.json"), "w", encoding="utf-8") as f:
        json.dump(report, f, indent=2)


def write_probes(folder, columns):
    """probes.csv: first column t, then the named columns (dict name -> array)."""
    os.makedirs(folder, exist_ok=True)
    names = list(columns)
    data = np.column_stack([columns[n] for n in names])
    with open(os.path.join(folder, "probes.csv"), "w", encoding="utf-8") as f:
        f.write(",".join(names) + "\n")
        for row in data:
            f.write(",".join(f"{v:.17g}" for v in row) + "\n")


def write_snapshot(folder, index, time, initial, disp, set_name="solid", order=None):
    """snap_%06d.h5 with attributes time/step/dimension and the set's position (= initial +
    displacement) and displacement, both padded to 3 components; `order` permutes particles."""
    os.makedirs(folder, exist_ok=True)
    n = len(initial)
    order = np.arange(n) if order is None else order
    pos = np.zeros((n, 3))
    d3 = np.zeros((n, 3))
    pos[:, :2] = (initial + disp)[order]
    d3[:, :2] = disp[order]
    with h5py.File(os.path.join(folder, f"snap_{index:06d}.h5"), "w") as f:
        f.attrs["time"] = np.float64(time)
        f.attrs["step"] = np.int64(index)
        f.attrs["dimension"] = np.int32(2)
        g = f.create_group(set_name)
        g.attrs["count"] = np.int64(n)
        g.create_dataset("position", data=pos)
        g.create_dataset("displacement", data=d3)
        g.create_dataset("pressure", data=np.zeros(n))


def plate_particles(x0, y0, x1, y1, dx):
    """Initial positions of a lattice plate, particles at the centres of dx cells."""
    nx, ny = int(round((x1 - x0) / dx)), int(round((y1 - y0) / dx))
    xs = x0 + (np.arange(nx) + 0.5) * dx
    ys = y0 + (np.arange(ny) + 0.5) * dx
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    return np.column_stack([X.ravel(), Y.ravel()])
