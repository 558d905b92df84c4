#!/usr/bin/python3
"""Maximum mid-plate flexure against wave height for plates of several lengths (Z19 Fig. 20):
one scripted sweep of cases/floe_flexure runs, and its figure against linear theory.

    /usr/bin/python3 post/floe_flexure_sweep.py OUTROOT [--base cases/floe_flexure/case.ini]
        [--lengths 0.5 1.0 1.5] [--heights 0.012732 0.031831 0.047746] [--threads 2]
        [--jobs 1] [--periods 5] [--incident separated:0.4,0.65|stokes] [--floesph build/release/floesph]
        [--archive DIR] [--dry-run] [--analyse-only] [--status]

For each plate length L and wave height H it writes OUTROOT/L{L}_H{H}/case.ini from the base
case: the plate keeps the base plate's left end, thickness and draft and gets length L; the two
mooring lines move with the plate's ends (attachment at the end particles' mid-thickness, anchor
the same distance outboard as in the base, the same stiffness and the same slack ratio of rest
length to initial distance); the flexure_mid probe moves to the new mid-length; the output goes
to OUTROOT/L{L}_H{H}/out. A plate longer than the base's gets case.t_end longer by the time the
waves' group takes to cover the extra length, (L - L_base)/c_g rounded up to 0.1 s, so that
the last --periods periods are as steady along the whole plate as in the base case.

Then it runs `floesph run` on each, --jobs at a time with --threads each (on the 2-core
machine `--jobs 2 --threads 1` does the sweep about 1.4x faster than one run at a time on two
threads, docs/PERFORMANCE.md), and can be stopped and started again: a run whose run.json
says "completed" is skipped, one interrupted (Ctrl-C, SIGTERM) or killed goes on from its last
snapshot into OUTROOT/L{L}_H{H}/out_2 (out_3, ...), one that failed is reported and left
(next_run). From
each run (its segments joined) it takes the last
--periods wave periods: the largest |flexure_mid - mean| and the first-harmonic amplitude of
the flexure_mid probe, and the incident wave: by default the right-going wave separated from
the plate's reflection between x = 0.4 and 0.65 m (post/incident_wave.py, as the validation of
cases/floe_flexure does: the plate reflects half the wave and the piston reflects it back, so
the wave reaching the plate is not the piston's), or the Stokes-2 first harmonic of run.json
(--incident stokes). Theory (post/theory/floating_plate.py, the run's plate, water depth and
period): the mid-plate flexure amplitude per unit incident amplitude, times the incident
amplitude; also drawn as the straight line of the nominal wave, theory x H/2, for every
length of the sweep (with the water, wave and material of a finished run) whether or not its
runs have finished.

--archive DIR (the shipped sweep: docs/data/floe_flexure_sweep) keeps what the analysis of
each completed run reads, as soon as the run completes (its case.ini, and per segment run.json, probes.csv with the time
and the case's probes only, and the free-surface elevations at the --incident gauges at every
snapshot; about 0.2 MB against the run's 0.9 GB of snapshots) in DIR, and
takes a run completed there instead of running it again when its case.ini is the one the sweep
writes now (but for output.dir; an archived run of another case is named and not used). So a
sweep longer than one sitting, on machines that keep nothing but the repository, goes on
where the last one stopped: commit DIR after each completed run.

--dry-run writes the case files and prints the commands without running them; --analyse-only
skips the runs. Only runs whose last segment completed are analysed (the others are named and
left out), so --analyse-only during a sweep gives the figure of the runs finished so far;
--status prints how far each run has got (also while the sweep runs) and runs nothing.
Writes OUTROOT/floe_flexure_sweep.csv/.md and OUTROOT/floe_flexure_sweep.png.
Each run at case.ini's resolution takes hours (cases/floe_flexure/README.md).
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import floe_analysis as fa  # noqa: E402
import floesph_post as fp  # noqa: E402


def _key_line(text, section, key):
    """(start, end, value) of each `key = value` line in [section] of an ini text."""
    out, current, pos = [], None, 0
    for line in text.splitlines(keepends=True):
        stripped = line.strip()
        m = re.match(r"\[([^\]]+)\]", stripped)
        if m:
            current = m.group(1).strip()
        elif current == section and not stripped.startswith("#"):
            m = re.match(r"\s*" + re.escape(key) + r"\s*=\s*(.*?)\s*$", line)
            if m:
                out.append((pos, pos + len(line), m.group(1)))
        pos += len(line)
    return out


def _replace(text, spans_values):
    """Replace whole lines (start, end) by new text, from the end backwards."""
    for (a, b), new in sorted(spans_values, key=lambda s: -s[0][0]):
        text = text[:a] + new + text[b:]
    return text


def group_velocity(base_text):
    """Linear group velocity of the base case's wave: wavemaker.period, the depth of its
    geometry.fluid_block and |fluid.gravity| (9.81 if absent)."""
    from theory.linear_floe import wavenumber

    period = float(_key_line(base_text, "wavemaker", "period")[0][2].split()[0])
    block = [float(v) for v in _key_line(base_text, "geometry", "fluid_block")[0][2].split()[:4]]
    depth = block[3] - block[1]
    grav = _key_line(base_text, "fluid", "gravity")
    g = math.hypot(*(float(v) for v in grav[0][2].split()[:2])) if grav else 9.81
    omega = 2.0 * math.pi / period
    k = wavenumber(omega, depth, g)
    kd2 = 2.0 * k * depth
    return 0.5 * omega / k * (1.0 + kd2 / math.sinh(kd2))


def variant(base_text, length, height, outdir):
    """The base case's text with the plate of length `length`, moorings and mid probe moved,
    wavemaker.height = `height`, output.dir = `outdir`, and case.t_end longer by
    (length - base length)/c_g for a longer plate. ValueError if the base lacks a key."""
    plates = _key_line(base_text, "solid", "plate")
    if len(plates) != 1:
        raise ValueError("the base case must have exactly one solid.plate")
    x0, y0, x1, y1 = (float(v) for v in plates[0][2].split()[:4])
    xn = x0 + length
    dxs = float(_key_line(base_text, "solid", "dx")[0][2].split()[0])
    edits = [((plates[0][0], plates[0][1]), f"plate = {x0:.6g} {y0:.6g} {xn:.6g} {y1:.6g}\n")]
    lines = _key_line(base_text, "mooring", "line")
    for a, b, value in lines:
        xa, ya, xb, yb, k, *rest = (float(v) for v in value.split())
        old_d = math.hypot(xb - xa, yb - ya)
        slack = rest[0] / old_d if rest else 1.0
        left = abs(xa - x0) < abs(xa - x1)
        out_x = xb - xa  # anchor offset from the attachment, kept
        nxa = x0 + 0.5 * dxs if left else xn - 0.5 * dxs
        nxb = nxa + out_x
        d = math.hypot(nxb - nxa, yb - ya)
        edits.append(((a, b), f"line = {nxa:.6g} {ya:.6g} {nxb:.6g} {yb:.6g} {k:.6g} "
                              f"{slack * d:.6g}\n"))
    probes = [p for p in _key_line(base_text, "probes", "probe") if p[2].split()[:2] ==
              ["flexure_mid", "flexure"]]
    if len(probes) != 1:
        raise ValueError("the base case must have one probe 'flexure_mid flexure X'")
    edits.append(((probes[0][0], probes[0][1]),
                  f"probe = flexure_mid flexure {0.5 * (x0 + xn):.6g}\n"))
    hs = _key_line(base_text, "wavemaker", "height")
    ds = _key_line(base_text, "output", "dir")
    if not hs or not ds:
        raise ValueError("the base case needs wavemaker.height and output.dir")
    edits.append(((hs[0][0], hs[0][1]), f"height = {height:.6g}\n"))
    edits.append(((ds[0][0], ds[0][1]), f"dir = {outdir}\n"))
    ends = _key_line(base_text, "case", "t_end")
    if not ends:
        raise ValueError("the base case needs case.t_end")
    t_end = float(ends[0][2].split()[0])
    extra = length - (x1 - x0)
    if extra > 1e-12:
        t_new = math.ceil(10.0 * (t_end + extra / group_velocity(base_text)) - 1e-9) / 10.0
        edits.append(((ends[0][0], ends[0][1]), f"t_end = {t_new:.6g}\n"))
    header = (f"# Generated by post/floe_flexure_sweep.py: plate length {length:g} m, wave height "
              f"{height:g} m.\n")
    return header + _replace(base_text, edits)


def run_name(length, height):
    return f"L{length:g}_H{height:g}"


def segments(out):
    """The output folders of one sweep run in order: `out`, then `out_2`, `out_3`, ... for each
    time it was continued from a snapshot. The last one holds the run's end; the post scripts
    read its probes joined with the earlier ones' (floesph_post.read_probes)."""
    found, n = [out], 2
    while os.path.isdir(f"{out}_{n}"):
        found.append(f"{out}_{n}")
        n += 1
    return found


def next_run(case, out, floesph, threads):
    """The floesph command that takes the sweep run `out` on, or None when it has nothing left
    to do. By what its last segment left: "completed" in run.json is done; "failed" is reported
    and left (it would fail again: delete the folders to run it again); otherwise (interrupted
    by a signal, or killed outright with no run.json) it goes on from the latest snapshot of
    any segment (the one run.json names, else the last whole one on disk: snapshots are
    written whole or not at all) into the segment after that one. With no snapshot anywhere
    it starts again into `out`, and empty later segments are removed."""
    folders = segments(out)
    try:
        status = str(fp.read_run(folders[-1]).get("status", ""))
    except fp.PostError:
        status = ""
    if status == "completed":
        return None
    if status.startswith("failed"):
        print(f"floe_flexure_sweep.py: {folders[-1]} {status}; not run again (delete "
              f"{out} and its _N segments to run it again)", file=sys.stderr)
        return None
    base = [floesph, "run", case, "--threads", str(threads), "--no-progress"]
    for i in reversed(range(len(folders))):
        snapshot = resume_point(folders[i])
        if snapshot is not None:
            target = folders[i + 1] if i + 1 < len(folders) else f"{out}_{len(folders) + 1}"
            return base + ["--resume", snapshot, f"--output.dir={target}"]
    for folder in folders[1:]:
        shutil.rmtree(folder)
    return base


def run_all(commands, jobs, on_done=None):
    """Run `commands` ((case, argv) pairs), `jobs` at a time in list order; returns 130 or 143
    when a run was interrupted (the others then running are waited for, none is started after
    it), else 0. A run that fails is reported and the sweep goes on. A Ctrl-C reaches the runs
    too (the terminal signals the whole process group), which then stop with a snapshot to
    resume from: the sweep waits for that instead of killing them mid-step. on_done(case) is
    called as each run ends with exit 0, while the others go on."""
    pending, running, interrupted = list(commands), [], 0
    while running or (pending and not interrupted):
        while pending and len(running) < jobs and not interrupted:
            case, cmd = pending.pop(0)
            print(" ".join(cmd), flush=True)
            running.append((case, subprocess.Popen(cmd)))
        try:
            time.sleep(0.2)
        except KeyboardInterrupt:
            pass
        still = []
        for case, child in running:
            rc = child.poll()
            if rc is None:
                still.append((case, child))
            elif rc == 0:
                if on_done is not None:
                    on_done(case)
            elif rc in (130, 143):
                print(f"floe_flexure_sweep.py: {case} interrupted; the same command goes on "
                      "from its snapshot", file=sys.stderr)
                interrupted = interrupted or rc
            elif rc != 0:
                print(f"floe_flexure_sweep.py: {case} ended with exit {rc}", file=sys.stderr)
        running = still
    return interrupted


def status_of(case, out):
    """One line on how far the sweep run `out` of `case` has got: completed (with its wall
    time), failed, or the time its probes have reached of case.t_end (running, or stopped and
    waiting for the sweep to go on), or not started."""
    folders = segments(out)
    try:
        report = fp.read_run(folders[-1])
    except fp.PostError:
        report = {}
    status = str(report.get("status", ""))
    if status == "completed":
        wall = sum(float(fp.read_run(f).get("wall_seconds", 0.0)) for f in folders
                   if os.path.isfile(os.path.join(f, "run.json")))
        return f"completed ({len(folders)} segment(s), {wall / 3600:.2f} h of runs)"
    if status.startswith("failed"):
        return status
    with open(case, encoding="utf-8") as f:
        t_end = float(_key_line(f.read(), "case", "t_end")[0][2])
    reached = None
    for folder in reversed(folders):
        probes = os.path.join(folder, "probes.csv")
        if os.path.isfile(probes):
            with open(probes, encoding="utf-8") as f:
                lines = [line for line in f.read().splitlines()[1:] if line.strip()]
            if lines:
                reached = float(lines[-1].split(",", 1)[0])
                break
    if reached is None:
        return "not started"
    return f"t = {reached:.3f} of {t_end:g} s ({100 * reached / t_end:.0f} %)"


def resume_point(folder):
    """Absolute path of the snapshot to continue the run in `folder` from, or None."""
    try:
        named = fp.read_run(folder).get("resume_from")
    except fp.PostError:
        named = None
    if named and os.path.isfile(named):
        return os.path.abspath(named)
    if not os.path.isdir(folder):
        return None
    try:
        snaps = fp.list_snapshots(folder)
    except (fp.PostError, OSError):
        return None
    return snaps[-1][1] if snaps else None


def _same_case(a_text, b_text):
    """Whether two sweep case texts are the same case but for output.dir (an archived run was
    made under another OUTROOT)."""
    def strip(text):
        return _replace(text, [((a, b), "") for a, b, _ in _key_line(text, "output", "dir")])
    return strip(a_text) == strip(b_text)


def archive_run(case, out, folder, gauges=None):
    """Copy what the analysis of the completed sweep run `out` reads into `folder`, in the
    sweep's own layout: case.ini, and per segment run.json, probes.csv with the time column
    and the case's probes only (not the run's energy and step diagnostics), 9 significant
    digits, and with `gauges` (X1, X2) the free-surface elevations there at every snapshot
    (post/incident_wave.py's snapshot_gauges.csv, what its separation reads). Small enough to
    keep in the repository (about 0.2 MB per run against its 0.9 GB of snapshots), so a sweep
    of many sessions keeps what each finished."""
    with open(case, encoding="utf-8") as f:
        text = f.read()
    names = ["t"] + [v.split()[0] for _, _, v in _key_line(text, "probes", "probe")]
    tmp = folder + ".partial"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    shutil.copyfile(case, os.path.join(tmp, "case.ini"))
    for seg in segments(out):
        target = os.path.join(tmp, os.path.basename(seg))
        os.makedirs(target)
        # a segment killed outright (the machine's session cut) wrote no run.json; the one
        # resumed from it names it, which is all the joining of probes and gauges needs
        if os.path.isfile(os.path.join(seg, "run.json")):
            shutil.copyfile(os.path.join(seg, "run.json"), os.path.join(target, "run.json"))
        probes = fp.read_probes(seg, whole=False)
        missing = [n for n in names if n not in probes]
        if missing:
            raise fa.PostError(f"{seg}/probes.csv has no {', '.join(missing)}")
        with open(os.path.join(target, "probes.csv"), "w", encoding="utf-8") as f:
            f.write(",".join(names) + "\n")
            for row in zip(*(probes[n] for n in names)):
                f.write(",".join(f"{v:.9g}" for v in row) + "\n")
        if gauges is not None and fp.list_snapshots(seg):
            import incident_wave

            # the run report of the run's end (a segment killed outright has none of its own)
            incident_wave.write_gauge_record(seg, gauges,
                                             os.path.join(target, incident_wave.GAUGE_RECORD),
                                             run=fp.read_run(segments(out)[-1]))
    # whole or not at all: a sweep stopped while archiving leaves the old copy
    shutil.rmtree(folder, ignore_errors=True)
    os.replace(tmp, folder)


_warned_other_case = set()


def archived_segments(folder, case):
    """The segment folders (out, out_2, ...) of the completed run archived in `folder` when it
    is a run of `case` (but for output.dir), else None. An archived run of another case (the
    base case has changed since) is named and left."""
    try:
        with open(os.path.join(folder, "case.ini"), encoding="utf-8") as f:
            archived = f.read()
        with open(case, encoding="utf-8") as f:
            current = f.read()
    except OSError:
        return None
    kept = [k for k in segments(os.path.join(folder, "out")) if os.path.isdir(k)]
    try:
        if not kept or fp.read_run(kept[-1]).get("status") != "completed":
            return None
    except fp.PostError:
        return None
    if not _same_case(archived, current):
        if folder not in _warned_other_case:  # said once, however often the run is looked at
            _warned_other_case.add(folder)
            print(f"floe_flexure_sweep.py: {folder} is a run of another case (the base case "
                  "has changed since it was archived); not used", file=sys.stderr)
        return None
    return kept


def restore_run(folder, case, out):
    """Put the completed run archived in `folder` in place of the sweep run `out` when that is
    not completed itself; True when done."""
    kept = archived_segments(folder, case)
    if kept is None:
        return False
    folders = segments(out)
    try:
        if fp.read_run(folders[-1]).get("status") == "completed":
            return False
    except fp.PostError:
        pass
    for seg in folders:
        shutil.rmtree(seg, ignore_errors=True)
    for k in kept:
        shutil.copytree(k, os.path.join(os.path.dirname(out), os.path.basename(k)))
    return True


def mid_flexure(outdir, periods):
    """(max |flexure_mid|, first-harmonic amplitude) over the last `periods` wave periods."""
    run = fp.read_run(outdir)
    wave = fa.wave_of(run)
    T, omega = float(wave["period"]), float(wave["omega"])
    probes = fp.read_probes(outdir)
    if "flexure_mid" not in probes:
        raise fa.PostError(f"{outdir}/probes.csv has no flexure_mid")
    t = probes["t"]
    _, _, m = fa.last_periods(t, T, periods)
    f = probes["flexure_mid"][m]
    fit = fa.harmonic_fit(t[m], f, omega)
    return float(np.max(np.abs(f - fit["mean"]))), float(fit["amplitude"]), run


def incident_gauges(incident):
    """(X1, X2) of --incident separated:X1,X2, or None for stokes."""
    if not incident.startswith("separated:"):
        return None
    try:
        gauges = tuple(sorted(float(v) for v in incident.split(":", 1)[1].split(",")))
    except ValueError:
        gauges = ()
    if len(gauges) != 2:
        raise fa.PostError(f"--incident {incident}: expected separated:X1,X2")
    return gauges


def incident_of(outdir, run, periods, incident):
    """(amplitude, description) of the wave reaching the plate over the last `periods` periods:
    incident = "stokes" (run.json's stokes_a1) or "separated:X1,X2" (post/incident_wave.py)."""
    if incident == "stokes":
        return fa.incident_amplitude(run, None, None, periods, "stokes")
    if not incident.startswith("separated:"):
        raise fa.PostError(f"--incident {incident}: expected stokes or separated:X1,X2")
    import incident_wave

    x1, x2 = incident_gauges(incident)
    row = incident_wave.separate(outdir, x1, x2, periods)["rows"][0]
    return row["incident"], f"right-going wave between x = {x1:g} and {x2:g} m"


def theory_per_amplitude(run, length=None):
    """Mid-plate flexure amplitude per unit incident amplitude for the run's plate and wave, or
    for a plate of another `length` in the same water, wave and material."""
    from theory.floating_plate import FloatingPlate, split_rigid_flexure

    wave = fa.wave_of(run)
    x0, y0, x1, y1 = fa.plate_box(run)
    if length is not None:
        x1 = x0 + length
    E, nu, rho_i = fa.solid_material(run)
    plate = FloatingPlate.ice(x1 - x0, y1 - y0, float(wave["depth"]), E, nu, rho_i,
                              omega=float(wave["omega"]), rho_w=fa.water_density(run),
                              g=fa.gravity(run))
    x = np.linspace(-0.5 * (x1 - x0), 0.5 * (x1 - x0), 401)
    _, f, _ = split_rigid_flexure(x, plate.w(x))
    return float(abs(f[200]))


def _positive(text):
    """An integer >= 1 for --jobs and --threads (argparse exits 2 naming the option otherwise)."""
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: expected a whole number >= 1")
    return value


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outroot")
    ap.add_argument("--base", default="cases/floe_flexure/case.ini")
    ap.add_argument("--lengths", nargs="+", type=float, default=[0.5, 1.0, 1.5])
    ap.add_argument("--heights", nargs="+", type=float, default=[0.012732, 0.031831, 0.047746])
    ap.add_argument("--threads", type=_positive, default=2, help="threads of each run")
    ap.add_argument("--jobs", type=_positive, default=1, help="runs at the same time")
    ap.add_argument("--periods", type=int, default=5)
    ap.add_argument("--incident", default="separated:0.4,0.65",
                    help="separated:X1,X2 (default 0.4,0.65) or stokes")
    ap.add_argument("--floesph", default="build/release/floesph")
    ap.add_argument("--dry-run", action="store_true")
    ap.add_argument("--analyse-only", action="store_true")
    ap.add_argument("--status", action="store_true",
                    help="print how far each run has got, and run nothing")
    ap.add_argument("--archive", metavar="DIR",
                    help="keep the completed runs' probes and reports in DIR and take runs "
                         "completed there instead of running them (e.g. "
                         "docs/data/floe_flexure_sweep)")
    args = ap.parse_args(argv)
    _warned_other_case.clear()  # once per command
    if args.archive and os.path.exists(args.archive) and not os.path.isdir(args.archive):
        print(f"floe_flexure_sweep.py: --archive {args.archive} is a file, not a folder",
              file=sys.stderr)
        return 2
    try:
        with open(args.base, encoding="utf-8") as f:
            base = f.read()
        jobs = []
        for L in args.lengths:
            for H in args.heights:
                folder = os.path.join(args.outroot, run_name(L, H))
                os.makedirs(folder, exist_ok=True)
                case = os.path.join(folder, "case.ini")
                with open(case, "w", encoding="utf-8") as f:
                    f.write(variant(base, L, H, os.path.join(folder, "out")))
                jobs.append((L, H, case, os.path.join(folder, "out")))
    except (OSError, ValueError, IndexError) as e:
        print(f"floe_flexure_sweep.py: {e}", file=sys.stderr)
        return 2
    if args.status:
        # no restoring here: a sweep may be running on these folders
        for L, H, case, out in jobs:
            line = f"{run_name(L, H)}: {status_of(case, out)}"
            if args.archive and archived_segments(os.path.join(args.archive, run_name(L, H)),
                                                  case):
                line += f"; completed in {args.archive}"
            print(line)
        return 0
    if args.archive:
        for L, H, case, out in jobs:
            if restore_run(os.path.join(args.archive, run_name(L, H)), case, out):
                print(f"{run_name(L, H)}: taken from {args.archive}", flush=True)
    commands = []
    for L, H, case, out in jobs:
        cmd = next_run(case, out, args.floesph, args.threads)
        if cmd is not None:
            commands.append((case, cmd))
    if args.dry_run:
        for _, cmd in commands:
            print(" ".join(cmd))
        return 0
    def archive_when_done(case):
        # A sweep longer than a sitting keeps each run as it completes, not only at its end.
        L, H, _, out = next(job for job in jobs if job[2] == case)
        folder = os.path.join(args.archive, run_name(L, H))
        try:
            if fp.read_run(segments(out)[-1]).get("status") != "completed":
                return
            if archived_segments(folder, case) is None:
                archive_run(case, out, folder, incident_gauges(args.incident))
                print(f"{run_name(L, H)}: completed; kept in {args.archive} (commit it)",
                      flush=True)
        except (fa.PostError, OSError, KeyError, ValueError) as e:
            print(f"floe_flexure_sweep.py: {out}: not archived: {e}", file=sys.stderr)

    if not args.analyse_only:
        rc = run_all(commands, args.jobs, archive_when_done if args.archive else None)
        if rc:
            return rc
    rows = []
    for L, H, case, out in jobs:
        try:
            last = segments(out)[-1]
            if not os.path.isfile(os.path.join(last, "run.json")):
                # floesph writes run.json when a run ends: this one is running or not started
                print(f"floe_flexure_sweep.py: {out}: not finished (no run.json yet); left out",
                      file=sys.stderr)
                continue
            report = fp.read_run(last)
            if report.get("status") != "completed":
                # the last periods of a run cut short are not the steady periods asked for
                print(f"floe_flexure_sweep.py: {out}: not finished ({report.get('status')} at "
                      f"t = {float(report.get('t_reached', 0)):.3f} s); left out",
                      file=sys.stderr)
                continue
            fmax, famp, run = mid_flexure(last, args.periods)
            a_inc, _ = incident_of(last, run, args.periods, args.incident)
            per_a = theory_per_amplitude(run)
            rows.append((L, H, fmax, famp, a_inc, per_a * a_inc, per_a * 0.5 * H))
            # a run the archive holds already (restored from it, or kept by an earlier
            # analysis) is left as it is there: its copy here may lack the snapshots
            if args.archive and archived_segments(os.path.join(args.archive, run_name(L, H)),
                                                  case) is None:
                archive_run(case, out, os.path.join(args.archive, run_name(L, H)),
                            incident_gauges(args.incident))
        except (fa.PostError, OSError, KeyError, ValueError) as e:
            print(f"floe_flexure_sweep.py: {out}: {e}", file=sys.stderr)
    if not rows:
        print("floe_flexure_sweep.py: no finished run to analyse", file=sys.stderr)
        return 1
    # Linear theory for every length of the sweep, also those with no finished run yet: the
    # water, wave and material are the sweep's (those of any finished run), the length each.
    finished = {(r[0], r[1]) for r in rows}
    first_out = next(out for L, H, _, out in jobs if (L, H) in finished)
    first = fp.read_run(segments(first_out)[-1])
    theory = {L: theory_per_amplitude(first, L) for L in sorted({L for L, _, _, _ in jobs})}
    write_outputs(rows, theory, sorted({H for _, H, _, _ in jobs}), args.outroot)
    return 0


def write_outputs(rows, theory, heights, outroot):
    """rows: (L, H, max flexure, first harmonic, incident amplitude, theory at that amplitude,
    theory at H/2) of the finished runs; theory: length -> mid-plate flexure amplitude per unit
    incident amplitude, for every length of the sweep; heights: the sweep's wave heights."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(os.path.join(outroot, "floe_flexure_sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["length", "height", "max_mid_flexure", "mid_flexure_amplitude",
                    "incident_amplitude", "theory_mid_flexure_amplitude",
                    "theory_mid_flexure_amplitude_nominal"])
        for r in rows:
            w.writerow([f"{v:.6g}" for v in r])
    with open(os.path.join(outroot, "floe_flexure_sweep.md"), "w") as f:
        f.write("| L [m] | H [m] | incident a [mm] | max mid flexure [mm] | first harmonic [mm] | "
                "linear theory at a [mm] | difference | linear theory at H/2 [mm] |\n")
        f.write("|---|---|---|---|---|---|---|---|\n")
        for L, H, fm, fh, a, th, thn in rows:
            f.write(f"| {L:g} | {H:g} | {1e3 * a:.3f} | {1e3 * fm:.3f} | {1e3 * fh:.3f} | "
                    f"{1e3 * th:.3f} | {100 * (fh / th - 1):+.1f} % | {1e3 * thn:.3f} |\n")
        f.write("\nLinear theory, mid-plate flexure amplitude per unit incident amplitude: " +
                ", ".join(f"L = {L:g} m: {v:.4f}" for L, v in theory.items()) + "\n")
        done = {(r[0], r[1]) for r in rows}
        missing = [f"L = {L:g} m, H = {H:g} m" for L in theory for H in heights
                   if (L, H) not in done]
        if missing:
            f.write("\nNot finished: " + "; ".join(missing) + ".\n")
    # One panel per length, each on its own scale: the theory's mid-plate response per unit
    # amplitude spans a factor of 100 from the 0.5 m plate to the 1.5 m plate.
    lengths = list(theory)
    fig, axes = plt.subplots(1, len(lengths), figsize=(3.2 * len(lengths) + 0.6, 3.6),
                             squeeze=False)
    hh = np.linspace(0, 1.05 * max(heights), 20)
    for i, (ax, L) in enumerate(zip(axes[0], lengths)):
        ax.plot(1e3 * hh, 1e3 * theory[L] * 0.5 * hh, "--", color="0.4", lw=1,
                label="linear theory at a = H/2")
        sel = sorted((r for r in rows if r[0] == L), key=lambda r: r[1])
        if sel:
            H = 1e3 * np.array([r[1] for r in sel])
            ax.plot(H, [1e3 * r[5] for r in sel], "x", color="k", ms=8,
                    label="linear theory at the measured incident a")
            ax.plot(H, [1e3 * r[3] for r in sel], "s", color=f"C{i}", mfc="none",
                    label="SPH first harmonic")
            ax.plot(H, [1e3 * r[2] for r in sel], "o", color=f"C{i}", label="SPH maximum")
        else:
            ax.text(0.5, 0.5, "no run finished", transform=ax.transAxes, ha="center",
                    color="0.4")
        ax.set_title(f"L = {L:g} m", fontsize=10)
        ax.set_xlabel("wave height H (piston's nominal) [mm]")
        ax.set_xlim(0, 1e3 * hh[-1])
        ax.set_ylim(bottom=0)
        if i == 0:
            ax.set_ylabel("mid-plate flexure [mm]")
        ax.legend(fontsize=6, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(outroot, "floe_flexure_sweep.png"), dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
