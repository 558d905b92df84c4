"""post/floe_flexure_sweep.py: the case variants it writes, and its reading of a finished run."""

import os
import tempfile
import unittest

import numpy as np

import floe_flexure_sweep as sweep
from tests import synthetic as syn
from tests.test_floe_scripts import quiet

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BASE = os.path.join(ROOT, "cases", "floe_flexure", "case.ini")


def value(text, section, key):
    return [v for _, _, v in sweep._key_line(text, section, key)]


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

    def test_completed_runs_are_skipped_and_others_run_again(self):
        with tempfile.TemporaryDirectory() as folder:
            log = os.path.join(folder, "calls.log")
            fake = os.path.join(folder, "fake_floesph")
            with open(fake, "w") as f:
                f.write(f"#!/bin/sh\necho \"$2\" >> {log}\n")
            os.chmod(fake, 0o755)
            for name, status in (("L0.5_H0.01", "completed"), ("L1.5_H0.01", "interrupted")):
                syn.write_run(os.path.join(folder, name, "out"), {}, None, status=status)
            rc, _ = quiet(sweep.main, [folder, "--base", BASE, "--lengths", "0.5", "1.5",
                                       "--heights", "0.01", "--floesph", fake])
            with open(log) as f:
                calls = f.read().split()
            self.assertEqual(calls, [os.path.join(folder, "L1.5_H0.01", "case.ini")])
            self.assertEqual(rc, 1)  # the fake runs wrote nothing to analyse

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
