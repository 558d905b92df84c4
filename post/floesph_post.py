"""Reading FloeSPH output folders: probes.csv, run.json, HDF5 snapshots (via particles.xmf).

Used by the plotting scripts next to it; import it with this folder on sys.path. Run with
/usr/bin/python3 (Debian's numpy, h5py and matplotlib).
"""

import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

XDMF_NAME = "particles.xmf"

#: Units of the fields the simulator writes, for axis and colour-bar labels.
UNITS = {
    "pressure": "Pa",
    "density": "kg/m³",
    "mass": "kg",
    "velocity": "m/s",
    "speed": "m/s",
    "acceleration": "m/s²",
    "displacement": "m",
    "stress": "Pa",
    "von_mises": "Pa",
    "temperature": "K",
    "h": "m",
}


class PostError(Exception):
    """Missing or unreadable input; the scripts print the message and exit nonzero."""


def fail(message, code=2):
    """Print `message` to stderr and exit: used by the command-line scripts."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(code)


def label(field):
    """'pressure [Pa]' when the unit is known, else the bare field name."""
    unit = UNITS.get(field)
    return f"{field} [{unit}]" if unit else field


def read_probes(path, whole=True):
    """probes.csv (or the folder holding it) as a dict column name -> 1-D float array, in file
    order. The first column is 't'. Non-finite entries ('nan', 'inf') read as such.

    A run resumed from another run's snapshot (`floesph run --resume`; its run.json has
    "resumed_from") holds only the probes from the time it resumed at: with whole=True the
    probes of the runs it continues are joined in front of them, each up to the time the next
    one resumed from, so a run interrupted and continued reads as one run. A run it continues
    is looked for beside this folder under the name of the folder the snapshot was in (a
    tree of output folders copied or moved whole), then where the snapshot was; when it is
    not found the probes start where this run resumed, with a warning. PostError when the
    joined runs have different probe columns."""
    if os.path.isdir(path):
        path = os.path.join(path, "probes.csv")
    name = os.path.basename(path)  # an earlier run's file of the same name is joined
    probes = _read_probe_file(path)
    if not whole:
        return probes
    for folder, previous, t_resume in _earlier_runs(os.path.dirname(path)):
        if previous is None:
            print(f"warning: {folder} was resumed from a run that is not here; its probes "
                  f"start at t = {t_resume:g} s", file=sys.stderr)
            break
        earlier_file = os.path.join(previous, name)
        if not os.path.isfile(earlier_file):
            print(f"warning: {folder} was resumed from {previous}, which has no {name}; the "
                  f"record starts at t = {t_resume:g} s", file=sys.stderr)
            break
        before = _read_probe_file(earlier_file)
        if list(before) != list(probes):
            raise PostError(f"{folder} was resumed from {previous}, whose {name} has other "
                            f"columns ({', '.join(before)} against {', '.join(probes)})")
        keep = before["t"] < _before(t_resume)
        probes = {col: np.concatenate([before[col][keep], probes[col]]) for col in probes}
    return probes


def _before(t_resume):
    """The times an earlier run keeps: those before the resume time (round-off aside)."""
    return t_resume - 1e-9 * max(1.0, abs(t_resume))


def _earlier_runs(folder):
    """(run folder, the run it continues, resume time) for each run a resumed run continues,
    the latest first; the run continued is None (and the walk ends) when it is not found."""
    folder, seen = os.path.abspath(folder), set()
    while True:
        seen.add(os.path.realpath(folder))
        earlier = _resumed_from(folder)
        if earlier is None:
            return
        previous, t_resume = earlier
        if previous is not None and os.path.realpath(previous) in seen:
            previous = None
        yield folder, previous, t_resume
        if previous is None:
            return
        folder = previous


def _resumed_from(folder):
    """(folder of the run this one resumed from or None when it is not found, resume time), or
    None when this run was not resumed (or has no readable run.json)."""
    try:
        with open(os.path.join(folder, "run.json"), encoding="utf-8") as f:
            info = json.load(f).get("resumed_from")
        snapshot, t = info["snapshot"], float(info["time"])
    except (OSError, ValueError, AttributeError, KeyError, TypeError):
        return None
    recorded = os.path.dirname(snapshot)
    # Beside this folder first: in a tree of output folders copied or moved whole (a sweep's
    # archive in the repository) the run it continues is the copy beside it, also while the
    # folder the snapshot was written to still exists.
    for candidate in (os.path.join(os.path.dirname(folder), os.path.basename(recorded)), recorded):
        if os.path.isfile(os.path.join(candidate, "probes.csv")):
            return candidate, t
    return None, t


def _read_probe_file(path):
    if not os.path.isfile(path):
        raise PostError(f"no probe file {path}")
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip()
        if not header:
            raise PostError(f"{path} is empty (no header line)")
        names = header.split(",")
        # The header is read by hand: genfromtxt(names=True) would rename columns.
        rows = [line for line in f if line.strip()]
    data = np.loadtxt(rows, delimiter=",", ndmin=2) if rows else np.empty((0, len(names)))
    if data.shape[1] != len(names):
        raise PostError(f"{path}: {data.shape[1]} columns of data for {len(names)} names")
    return {name: data[:, i] for i, name in enumerate(names)}


def read_run(path):
    """run.json (or the folder holding it) as a dict."""
    if os.path.isdir(path):
        path = os.path.join(path, "run.json")
    if not os.path.isfile(path):
        raise PostError(f"no run report {path}")
    with open(path, encoding="utf-8") as f:
        try:
            return json.load(f)
        except json.JSONDecodeError as e:
            raise PostError(f"{path} is not valid JSON: {e}") from e


def list_snapshots(outdir, whole=False):
    """Snapshots of a run as a list of (time, absolute path of the .h5 file), sorted by time.

    Read from particles.xmf when present (it lists only complete snapshots); otherwise from the
    snap_*.h5 files and their 'time' attributes. With whole=True a resumed run's list starts
    with the snapshots of the runs it continues, each up to the time the next one resumed from
    (found as read_probes finds them), so an interrupted and continued run lists as one."""
    snaps = _own_snapshots(outdir)
    if not whole:
        return snaps
    for _, previous, t_resume in _earlier_runs(outdir):
        if previous is None:
            break
        snaps = [tp for tp in _own_snapshots(previous) if tp[0] < _before(t_resume)] + snaps
    return snaps


def _own_snapshots(outdir):
    xmf = os.path.join(outdir, XDMF_NAME)
    snaps = {}
    if os.path.isfile(xmf):
        try:
            root = ET.parse(xmf).getroot()
        except ET.ParseError as e:
            raise PostError(f"{xmf} is not well-formed XML: {e}") from e
        for grid in root.iter("Grid"):
            if grid.get("CollectionType") != "Spatial":
                continue
            time = grid.find("Time")
            item = grid.find(".//DataItem")
            if time is None or item is None:
                continue
            file = item.text.strip().split(":", 1)[0]
            snaps[os.path.join(os.path.abspath(outdir), file)] = float(time.get("Value"))
    # Snapshots the sidecar leaves out (all sets empty) are still listed from the files.
    import h5py

    for path in glob.glob(os.path.join(os.path.abspath(outdir), "snap_*.h5")):
        if path not in snaps:
            with h5py.File(path, "r") as f:
                snaps[path] = float(f.attrs["time"])
    return sorted(((t, p) for p, t in snaps.items()), key=lambda tp: (tp[0], tp[1]))


def pick_snapshot(outdir, time=None):
    """(time, path) of the snapshot closest to `time`, or the last one when `time` is None."""
    snaps = list_snapshots(outdir)
    if not snaps:
        raise PostError(f"no snapshots in {outdir} (expected {XDMF_NAME} or snap_*.h5)")
    if time is None:
        return snaps[-1]
    return min(snaps, key=lambda tp: abs(tp[0] - time))


def snapshot_info(path):
    """Time, step, dimension and the set names of one snapshot file."""
    import h5py

    with h5py.File(path, "r") as f:
        return {
            "time": float(f.attrs["time"]),
            "step": int(f.attrs["step"]),
            "dimension": int(f.attrs.get("dimension", 3)),
            "sets": [name for name in f.keys() if isinstance(f[name], h5py.Group)],
        }


def read_set(path, name, fields=None):
    """Fields of particle set `name` in snapshot `path` as a dict of numpy arrays: 'position'
    (N×3) plus every scalar (N) and vector (N×3) field, or only `fields` (plus position)."""
    import h5py

    with h5py.File(path, "r") as f:
        if name not in f:
            raise PostError(f"{path} has no particle set '{name}' (sets: {', '.join(f.keys())})")
        group = f[name]
        wanted = group.keys() if fields is None else ["position", *fields]
        return {k: group[k][()] for k in wanted if k in group}


def field_values(data, field):
    """Per-particle values of `field` for colouring: scalars as they are, vectors as their
    magnitude; None when the set lacks the field."""
    if field not in data:
        return None
    values = np.asarray(data[field], dtype=float)
    return np.linalg.norm(values, axis=1) if values.ndim == 2 else values
