"""post/floe_flexure_sweep.py: the case variants it writes, and its reading of a finished run."""

import json
import os
import tempfile
import unittest
import unittest.mock

import numpy as np

import floe_flexure_sweep as sweep
import floesph_post as fp
from tests import synthetic as syn
from tests.test_floe_scripts import quiet

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BASE = os.path.join(ROOT, "cases", "floe_flexure", "case.ini")


def value(text, section, key):
    return [v for _, _, v in sweep._key_line(text, section, key)]


def fake_floesph(folder, logged, tail=""):
    """(log, path) of a stand-in for floesph that appends `logged` (shell words) to the log."""
    log = os.path.join(folder, "calls.log")
    fake = os.path.join(folder, "fake_floesph")
    with open(fake, "w") as f:
        f.write(f"#!/bin/sh\necho {logged} >> {log}\n{tail}")
    os.chmod(fake, 0o755)
    return log, fake


def resumed_sweep_run(root, wave, names):
    """The sweep run L0.5_H0.02 under `root`, interrupted at t = 4 s and continued from its
    snapshot into out_2 (to 8 s); probes `names` and a diagnostic column. Returns its out."""
    out = os.path.join(root, "L0.5_H0.02", "out")
    for seg, t, status in ((out, np.arange(0, 4.0, 0.005), "interrupted"),
                           (out + "_2", np.arange(4.0, 8.0, 0.005), "completed")):
        syn.write_run(seg, {}, wave, status=status)
        probes = {"t": t, "E_fluid_kin": np.ones_like(t)}
        probes.update({n: 1e-3 * (i + 1) * np.cos(wave["omega"] * t + 0.1)
                       for i, n in enumerate(names)})
        syn.write_probes(seg, probes)
    with open(os.path.join(out + "_2", "run.json")) as f:
        report = json.load(f)
    report["resumed_from"] = {"snapshot": os.path.join(out, "snap_000040.h5"), "time": 4.0}
    with open(os.path.join(out + "_2", "run.json"), "w") as f:
        json.dump(report, f)
    return out


class Variant(unittest.TestCase):
    def test_plate_moorings_and_probe_follow_the_length(self):
        with open(BASE) as f:
            base = f.read()
        text = sweep.variant(base, 0.5, 0.03, "out/x")
        x0, y0, x1, y1 = map(float, value(text, "solid", "plate")[0].split())
        self.assertAlmostEqual(x0, 1.0)
        self.assertAlmostEqual(x1, 1.5)
        self.assertAlmostEqual(y1 - y0, 0.01)
        lines = [list(map(float, v.split())) for v in value(text, "mooring", "line")]
        self.assertEqual(len(lines), 2)
        left, right = sorted(lines)
        self.assertAlmostEqual(left[0], 1.00125)
        self.assertAlmostEqual(right[0], 1.49875)
        self.assertAlmostEqual(right[2] - right[0], 0.50125)  # anchor 0.5 m outboard, kept
        d = np.hypot(right[2] - right[0], right[3] - right[1])
        self.assertAlmostEqual(right[5] / d, 0.57134 / np.hypot(0.50125, 0.25), places=5)
        self.assertIn("flexure_mid flexure 1.25", value(text, "probes", "probe"))
        self.assertEqual(value(text, "wavemaker", "height"), ["0.03"])
        self.assertEqual(value(text, "output", "dir"), ["out/x"])
        # nothing else changed
        self.assertEqual(value(text, "case", "dx"), value(base, "case", "dx"))

    def test_a_longer_plate_runs_longer_by_the_group_travel_time(self):
        with open(BASE) as f:
            base = f.read()
        t_base = float(value(base, "case", "t_end")[0])
        # lambda = 1 m at d = 0.25 m: k d = pi/2, c_g = c/2 (1 + pi/sinh(pi)) = 0.7611 m/s
        self.assertAlmostEqual(sweep.group_velocity(base), 0.76108, places=4)
        for L, t_expected in ((0.5, t_base), (1.0, t_base), (1.5, 8.7)):
            text = sweep.variant(base, L, 0.01, "o")
            self.assertAlmostEqual(float(value(text, "case", "t_end")[0]), t_expected, msg=L)

    def test_base_without_a_flexure_probe_is_refused(self):
        with open(BASE) as f:
            base = f.read().replace("flexure_mid flexure", "other flexure")
        with self.assertRaises(ValueError):
            sweep.variant(base, 1.0, 0.01, "o")


class Reading(unittest.TestCase):
    def test_mid_flexure_of_a_sinusoidal_probe(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = syn.wave_report(period=0.8)
            syn.write_run(folder, {}, wave)
            t = np.arange(0, 8.0, 0.005)
            syn.write_probes(folder, {"t": t, "flexure_mid": 1e-3 + 7e-4 * np.cos(wave["omega"] * t)})
            fmax, famp, _ = sweep.mid_flexure(folder, 5)
            self.assertAlmostEqual(famp, 7e-4, delta=1e-6)
            self.assertAlmostEqual(fmax, 7e-4, delta=1e-5)

    def test_stokes_incident_is_the_first_harmonic_of_run_json(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = syn.wave_report(period=0.8, height=0.02)
            syn.write_run(folder, {}, wave)
            a, _ = sweep.incident_of(folder, sweep.fp.read_run(folder), 5, "stokes")
            self.assertAlmostEqual(a, 0.01)
            with self.assertRaises(sweep.fa.PostError):
                sweep.incident_of(folder, sweep.fp.read_run(folder), 5, "gauge")

    def test_each_run_is_skipped_continued_or_started_by_what_it_left(self):
        with tempfile.TemporaryDirectory() as folder:
            log, fake = fake_floesph(folder, '"$@"')
            out = {L: os.path.join(folder, f"L{L}_H0.01", "out") for L in
                   ("0.5", "0.7", "1", "1.5", "2")}
            syn.write_run(out["0.5"], {}, None, status="completed")
            syn.write_run(out["2"], {}, None, status="failed: body_1 left the tank")
            # interrupted by a signal: run.json names the snapshot to go on from
            syn.write_run(out["1.5"], {}, None, status="interrupted")
            with open(os.path.join(out["1.5"], "run.json")) as f:
                report = json.load(f)
            report["resume_from"] = os.path.join(out["1.5"], "snap_000004.h5")
            with open(os.path.join(out["1.5"], "run.json"), "w") as f:
                json.dump(report, f)
            plate = np.zeros((2, 2))
            syn.write_snapshot(out["1.5"], 4, 2.0, plate, plate)
            # killed outright: no run.json, two whole snapshots
            for i, t in enumerate((0.0, 0.5)):
                syn.write_snapshot(out["1"], i, t, plate, plate)
            lengths = ["0.5", "0.7", "1", "1.5", "2"]
            rc, _ = quiet(sweep.main, [folder, "--base", BASE, "--lengths", *lengths,
                                       "--heights", "0.01", "--floesph", fake])
            with open(log) as f:
                calls = [line.split() for line in f if line.strip()]
            case = {L: os.path.join(folder, f"L{L}_H0.01", "case.ini") for L in lengths}
            self.assertEqual([c[1] for c in calls], [case["0.7"], case["1"], case["1.5"]])
            self.assertNotIn("--resume", calls[0])
            self.assertEqual(calls[1][calls[1].index("--resume") + 1],
                             os.path.join(out["1"], "snap_000001.h5"))
            self.assertIn(f"--output.dir={out['1']}_2", calls[1])
            self.assertEqual(calls[2][calls[2].index("--resume") + 1],
                             os.path.join(out["1.5"], "snap_000004.h5"))
            self.assertIn(f"--output.dir={out['1.5']}_2", calls[2])
            self.assertEqual(rc, 1)  # the fake runs wrote nothing to analyse

    def test_only_completed_runs_are_analysed(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = syn.wave_report(period=0.8, height=0.02)
            t = np.arange(0, 8.0, 0.005)
            probe = {"t": t, "flexure_mid": 7e-4 * np.cos(wave["omega"] * t)}
            for L, status in (("0.5", "completed"), ("1.5", "interrupted")):
                out = os.path.join(folder, f"L{L}_H0.02", "out")
                syn.write_run(out, {}, wave, status=status)
                syn.write_probes(out, probe)
            with unittest.mock.patch.object(sweep, "theory_per_amplitude", return_value=0.05):
                rc, text = quiet(sweep.main, [folder, "--base", BASE, "--lengths", "0.5", "1.5",
                                              "--heights", "0.02", "--analyse-only",
                                              "--incident", "stokes"])
            self.assertEqual(rc, 0)
            self.assertIn("L1.5_H0.02/out: not finished (interrupted", text)
            with open(os.path.join(folder, "floe_flexure_sweep.csv")) as f:
                lines = f.read().splitlines()
            self.assertEqual(len(lines), 2)  # the header and the completed run
            self.assertTrue(lines[1].startswith("0.5,0.02,"))
            # the theory for every length, the unfinished run named
            with open(os.path.join(folder, "floe_flexure_sweep.md")) as f:
                table = f.read()
            self.assertIn("L = 0.5 m: 0.0500, L = 1.5 m: 0.0500", table)
            self.assertIn("Not finished: L = 1.5 m, H = 0.02 m.", table)

    def test_a_segment_killed_before_its_first_snapshot_is_run_again_in_place(self):
        with tempfile.TemporaryDirectory() as folder:
            out = os.path.join(folder, "out")
            plate = np.zeros((2, 2))
            syn.write_snapshot(out, 0, 0.0, plate, plate)
            syn.write_snapshot(out, 1, 0.5, plate, plate)
            syn.write_snapshot(out + "_2", 0, 0.5, plate, plate)
            syn.write_snapshot(out + "_2", 1, 1.0, plate, plate)
            os.makedirs(out + "_3")
            self.assertEqual(sweep.segments(out), [out, out + "_2", out + "_3"])
            cmd = sweep.next_run("c.ini", out, "floesph", 2)
            self.assertEqual(cmd[cmd.index("--resume") + 1],
                             os.path.join(out + "_2", "snap_000001.h5"))
            self.assertEqual(cmd[-1], f"--output.dir={out}_3")
            syn.write_run(out + "_3", {}, None, status="completed")
            self.assertIsNone(sweep.next_run("c.ini", out, "floesph", 2))

    def test_with_no_snapshot_anywhere_the_run_starts_again(self):
        with tempfile.TemporaryDirectory() as folder:
            out = os.path.join(folder, "out")
            syn.write_run(out, {}, None, status="interrupted")
            os.makedirs(out + "_2")
            cmd = sweep.next_run("c.ini", out, "floesph", 2)
            self.assertEqual(cmd, ["floesph", "run", "c.ini", "--threads", "2", "--no-progress"])
            self.assertEqual(sweep.segments(out), [out])

    def test_an_interrupted_run_stops_the_sweep(self):
        with tempfile.TemporaryDirectory() as folder:
            log, fake = fake_floesph(folder, '"$2"', "exit 130\n")
            rc, _ = quiet(sweep.main, [folder, "--base", BASE, "--lengths", "0.5", "1.5",
                                       "--heights", "0.01", "--floesph", fake])
            self.assertEqual(rc, 130)
            with open(log) as f:
                self.assertEqual(len(f.read().split()), 1)

    def test_jobs_run_at_the_same_time_and_an_interrupt_starts_no_more(self):
        with tempfile.TemporaryDirectory() as folder:
            log, fake = fake_floesph(folder, 'start "$2"', f'sleep 0.5\necho end "$2" >> {folder}/calls.log\n')
            rc, _ = quiet(sweep.main, [folder, "--base", BASE, "--lengths", "0.5", "1.5",
                                       "--heights", "0.01", "--floesph", fake, "--jobs", "2",
                                       "--threads", "1"])
            with open(log) as f:
                events = [line.split()[0] for line in f if line.strip()]
            self.assertEqual(events, ["start", "start", "end", "end"])
            self.assertEqual(rc, 1)  # the fake runs wrote nothing to analyse
            # an interrupted run: the one beside it finishes, the third is not started
            log, fake = fake_floesph(folder, 'start "$2"', 'exit 130\n')
            os.remove(log)
            rc, _ = quiet(sweep.main, [folder, "--base", BASE, "--lengths", "0.5", "1", "1.5",
                                       "--heights", "0.01", "--floesph", fake, "--jobs", "2"])
            self.assertEqual(rc, 130)
            with open(log) as f:
                self.assertEqual(len(f.read().splitlines()), 2)

    def test_status_tells_how_far_each_run_has_got(self):
        with tempfile.TemporaryDirectory() as folder:
            out = {L: os.path.join(folder, f"L{L}_H0.01", "out") for L in ("0.5", "1", "1.5", "2")}
            syn.write_run(out["0.5"], {}, None, status="completed")
            syn.write_run(out["0.5"] + "_2", {}, None, status="completed")
            syn.write_run(out["2"], {}, None, status="failed: body_1 left the tank")
            # running in a second segment: its probes so far, no run.json yet
            syn.write_run(out["1"], {}, None, status="interrupted")
            syn.write_probes(out["1"], {"t": np.array([0.0, 1.0]), "heave": np.zeros(2)})
            syn.write_probes(out["1"] + "_2", {"t": np.array([1.0, 2.0, 2.4]), "heave": np.zeros(3)})
            rc, text = quiet(sweep.main, [folder, "--base", BASE, "--lengths", "0.5", "1", "1.5",
                                          "2", "--heights", "0.01", "--status"])
            self.assertEqual(rc, 0)
            lines = dict(line.split(": ", 1) for line in text.splitlines())
            self.assertTrue(lines["L0.5_H0.01"].startswith("completed (2 segment(s)"))
            self.assertEqual(lines["L1_H0.01"], "t = 2.400 of 8 s (30 %)")
            self.assertEqual(lines["L1.5_H0.01"], "not started")
            self.assertEqual(lines["L2_H0.01"], "failed: body_1 left the tank")
            self.assertFalse(os.path.exists(os.path.join(folder, "L1.5_H0.01", "out")))

    def test_archived_runs_are_kept_small_and_taken_instead_of_running_again(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = syn.wave_report(period=0.8, height=0.02)
            names = ["surge", "heave", "pitch", "flexure_mid", "tension_left", "tension_right",
                     "eta_a", "eta_b"]
            first, archive = os.path.join(folder, "first"), os.path.join(folder, "archive")
            out = resumed_sweep_run(first, wave, names)
            args = ["--base", BASE, "--lengths", "0.5", "--heights", "0.02", "--incident",
                    "stokes", "--archive", archive]
            with unittest.mock.patch.object(sweep, "theory_per_amplitude", return_value=0.05):
                rc, _ = quiet(sweep.main, [first, "--analyse-only", *args])
            self.assertEqual(rc, 0)
            kept = os.path.join(archive, "L0.5_H0.02")
            self.assertEqual(sorted(os.listdir(kept)), ["case.ini", "out", "out_2"])
            with open(os.path.join(kept, "out_2", "probes.csv")) as f:
                header = f.readline().strip().split(",")
            self.assertEqual(header, ["t", *names])  # the diagnostics are left out
            # a new OUTROOT: the archived run is taken, nothing runs, the same figures come out
            second = os.path.join(folder, "second")
            log, fake = fake_floesph(folder, '"$@"')
            with unittest.mock.patch.object(sweep, "theory_per_amplitude", return_value=0.05):
                rc, text = quiet(sweep.main, [second, "--floesph", fake, *args])
            self.assertEqual(rc, 0)
            self.assertIn("L0.5_H0.02: taken from", text)
            self.assertFalse(os.path.exists(log))
            with open(os.path.join(first, "floe_flexure_sweep.csv")) as f:
                expected = f.read()
            with open(os.path.join(second, "floe_flexure_sweep.csv")) as f:
                self.assertEqual(f.read(), expected)
            # ... and the archive keeps the first copy, also when the second is analysed
            # again (the copy has no snapshots to keep)
            with unittest.mock.patch.object(sweep, "theory_per_amplitude", return_value=0.05):
                rc, text = quiet(sweep.main, [second, "--analyse-only", *args])
            with open(os.path.join(kept, "case.ini")) as f:
                self.assertIn(f"dir = {out}\n", f.read())
            # --status names the archived run and restores nothing (a sweep may be running)
            third = os.path.join(folder, "third")
            rc, text = quiet(sweep.main, [third, "--status", *args])
            self.assertIn("not started; completed in", text)
            self.assertFalse(os.path.exists(os.path.join(third, "L0.5_H0.02", "out")))
            # an archived run of another case (the base changed since) is not used
            with open(os.path.join(kept, "case.ini")) as f:
                changed = f.read().replace("E = 500e6", "E = 400e6")
            with open(os.path.join(kept, "case.ini"), "w") as f:
                f.write(changed)
            rc, text = quiet(sweep.main, [third, "--floesph", fake, *args])
            self.assertIn("is a run of another case", text)
            with open(log) as f:
                self.assertEqual(len(f.read().splitlines()), 1)  # run again
            # a completed run analysed beside it replaces it in the archive; the other case is
            # named once, though looked at twice (for restoring, then before archiving)
            with unittest.mock.patch.object(sweep, "theory_per_amplitude", return_value=0.05):
                rc, text = quiet(sweep.main, [first, "--analyse-only", *args])
            self.assertEqual(rc, 0, text)
            self.assertEqual(text.count("is a run of another case"), 1, text)
            with open(os.path.join(kept, "case.ini")) as f:
                self.assertIn("E = 500e6", f.read())

    def test_run_all_reports_each_run_that_ends_well_as_it_ends(self):
        done = []
        rc = sweep.run_all([("a", ["true"]), ("b", ["false"]), ("c", ["sh", "-c", "exit 3"]),
                            ("d", ["true"])], 2, done.append)
        self.assertEqual(rc, 0)
        self.assertEqual(sorted(done), ["a", "d"])

    def test_a_run_is_archived_as_soon_as_it_completes(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = syn.wave_report(period=0.8, height=0.02)
            names = ["surge", "heave", "pitch", "flexure_mid", "tension_left", "tension_right",
                     "eta_a", "eta_b"]
            prepared = os.path.join(folder, "prepared")
            syn.write_run(prepared, {}, wave, status="completed")
            t = np.arange(0, 8.0, 0.005)
            probes = {"t": t}
            probes.update({n: 1e-3 * np.cos(wave["omega"] * t) for n in names})
            syn.write_probes(prepared, probes)
            root, archive = os.path.join(folder, "root"), os.path.join(folder, "archive")
            out = os.path.join(root, "L0.5_H0.02", "out")
            # the stand-in run leaves a completed run in its output folder
            _, fake = fake_floesph(folder, '"$2"', f"mkdir -p {out} && cp {prepared}/* {out}/\n")
            args = ["--base", BASE, "--lengths", "0.5", "--heights", "0.02", "--incident",
                    "stokes", "--archive", archive, "--floesph", fake]
            with unittest.mock.patch.object(sweep, "theory_per_amplitude", return_value=0.05):
                rc, text = quiet(sweep.main, [root, *args])
            self.assertEqual(rc, 0, text)
            self.assertIn("L0.5_H0.02: completed; kept in", text)
            kept = os.path.join(archive, "L0.5_H0.02")
            self.assertEqual(sorted(os.listdir(kept)), ["case.ini", "out"])

    def test_a_segment_killed_outright_is_archived_without_a_run_report(self):
        # The session's cut kills a run with no run.json; the segment resumed from it names it.
        with tempfile.TemporaryDirectory() as folder:
            wave = syn.wave_report(period=0.8, height=0.02)
            names = ["surge", "heave", "pitch", "flexure_mid", "tension_left", "tension_right",
                     "eta_a", "eta_b"]
            first, archive = os.path.join(folder, "first"), os.path.join(folder, "archive")
            out = resumed_sweep_run(first, wave, names)
            os.remove(os.path.join(out, "run.json"))
            args = ["--base", BASE, "--lengths", "0.5", "--heights", "0.02", "--incident",
                    "stokes", "--archive", archive]
            with unittest.mock.patch.object(sweep, "theory_per_amplitude", return_value=0.05):
                rc, text = quiet(sweep.main, [first, "--analyse-only", *args])
            self.assertEqual(rc, 0, text)
            kept = os.path.join(archive, "L0.5_H0.02")
            self.assertEqual(sorted(os.listdir(os.path.join(kept, "out"))), ["probes.csv"])
            self.assertEqual(sorted(os.listdir(os.path.join(kept, "out_2"))),
                             ["probes.csv", "run.json"])
            joined = fp.read_probes(os.path.join(kept, "out_2"))
            self.assertAlmostEqual(float(joined["t"][0]), 0.0)
            self.assertEqual(len(joined["t"]), 1600)

    def test_an_archive_that_is_a_file_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            archive = os.path.join(folder, "archive")
            with open(archive, "w") as f:
                f.write("not a folder\n")
            out = os.path.join(folder, "sweep")
            rc, text = quiet(sweep.main, [out, "--base", BASE, "--archive", archive, "--dry-run"])
            self.assertEqual(rc, 2)
            self.assertIn("--archive", text)
            self.assertIn("is a file", text)
            self.assertFalse(os.path.exists(out))  # nothing written

    def test_jobs_and_threads_below_one_are_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            for option, value in (("--jobs", "0"), ("--threads", "-1"), ("--jobs", "two")):
                rc, text = quiet(sweep.main, [folder, "--base", BASE, option, value, "--dry-run"])
                self.assertEqual(rc, 2)
                self.assertIn(f"argument {option}", text)
                self.assertEqual(os.listdir(folder), [])  # nothing written

    def test_dry_run_writes_case_files_only(self):
        with tempfile.TemporaryDirectory() as folder:
            rc, text = quiet(sweep.main, [folder, "--base", BASE, "--lengths", "0.5", "1.5",
                                          "--heights", "0.01", "--dry-run"])
            self.assertEqual(rc, 0)
            self.assertTrue(os.path.exists(os.path.join(folder, "L0.5_H0.01", "case.ini")))
            self.assertTrue(os.path.exists(os.path.join(folder, "L1.5_H0.01", "case.ini")))
            self.assertFalse(os.path.exists(os.path.join(folder, "L0.5_H0.01", "out")))
            self.assertEqual(text.count("floesph"), 2)


if __name__ == "__main__":
    unittest.main()
