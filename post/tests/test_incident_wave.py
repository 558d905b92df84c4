"""post/incident_wave.py on synthetic water whose surface is a known sum of a right-going and a
left-going wave."""

import math
import os
import tempfile
import unittest

import h5py
import numpy as np

import floesph_post as fp
import incident_wave
from tests import synthetic as syn
from tests.test_floe_scripts import quiet


def column_water(x_cols, level, dx):
    """Particles filling 0 <= y <= level(x) in columns dx apart, each column's spacing stretched
    so that its top particle sits half a spacing below the surface (volumes dx * dy): the
    kernel sum then falls to 1/2 at the surface itself, to within the kernel's smoothing."""
    pos, vol = [], []
    for x in x_cols:
        top = level(x)
        n = max(1, int(round(top / dx)))
        dy = top / n
        ys = (np.arange(n) + 0.5) * dy
        pos.append(np.column_stack([np.full(n, x), ys]))
        vol.append(np.full(n, dx * dy))
    return np.vstack(pos), np.concatenate(vol)


def write_water_snapshot(folder, index, time, pos, vol):
    with h5py.File(os.path.join(folder, f"snap_{index:06d}.h5"), "w") as f:
        f.attrs["time"] = np.float64(time)
        f.attrs["step"] = np.int64(index)
        f.attrs["dimension"] = np.int32(2)
        n = len(pos)
        f.create_dataset("restart_fluid_position", data=pos.ravel())
        f.create_dataset("restart_fluid_mass", data=1000.0 * vol)
        f.create_dataset("restart_fluid_density", data=np.full(n, 1000.0))
        g = f.create_group("fluid")
        g.attrs["count"] = np.int64(n)
        p3 = np.zeros((n, 3))
        p3[:, :2] = pos
        g.create_dataset("position", data=p3)


class SurfaceLevel(unittest.TestCase):
    def test_flat_water_is_found_at_its_surface(self):
        dx, h = 0.01, 0.025
        pos, vol = column_water(np.arange(0.005, 1.0, dx), lambda x: 0.3, dx)
        y = incident_wave.surface_level(pos, vol, 0.5, h, dx)
        self.assertAlmostEqual(y, 0.3, delta=0.1 * dx)

    def test_empty_column_gives_nan(self):
        pos = np.array([[0.0, 0.1]])
        self.assertTrue(math.isnan(incident_wave.surface_level(pos, np.ones(1), 5.0, 0.02, 0.01)))


class Separation(unittest.TestCase):
    def make_run(self, folder, a_inc, a_ref, phase_ref, period=0.8, depth=0.3, n_snap=81,
                 interval=0.05):
        wave = syn.wave_report(period=period, height=2 * a_inc, depth=depth)
        k, om = wave["wavenumber"], wave["omega"]
        syn.write_run(folder, {"case.dx": "0.01", "fluid.rho0": "1000"}, wave)
        import json

        with open(os.path.join(folder, "run.json")) as f:
            run = json.load(f)
        run["smoothing_length"] = 0.025
        with open(os.path.join(folder, "run.json"), "w") as f:
            json.dump(run, f)
        xs = np.arange(0.005, 2.0, 0.01)
        for i in range(n_snap):
            t = i * interval

            def level(x, t=t):
                return depth + a_inc * math.cos(k * x - om * t) + \
                    a_ref * math.cos(k * x + om * t + phase_ref)

            pos, vol = column_water(xs, level, 0.01)
            write_water_snapshot(folder, i, t, pos, vol)
        return wave

    def test_incident_and_reflected_amplitudes_as_constructed(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = self.make_run(folder, 0.006, 0.0033, 0.7)
            lam = wave["wavelength"]
            r = incident_wave.separate(folder, 0.6, 0.6 + 0.25 * lam, periods=4, window=2)
            whole = r["rows"][0]
            self.assertAlmostEqual(whole["incident"], 0.006, delta=0.03 * 0.006)
            self.assertAlmostEqual(whole["reflected"], 0.0033, delta=0.03 * 0.006)
            self.assertAlmostEqual(whole["kr"], 0.55, delta=0.03)
            # the sliding windows see the same steady wave
            for row in r["rows"][1:]:
                self.assertAlmostEqual(row["incident"], 0.006, delta=0.03 * 0.006)
            # one gauge alone sees the standing pattern, not the incident wave
            self.assertGreater(abs(whole["gauge1"] - 0.006), 0.1 * 0.006)

    def test_flexure_script_takes_the_separated_incident_wave(self):
        import plot_floe_flexure
        import floesph_post as fp

        with tempfile.TemporaryDirectory() as folder:
            wave = self.make_run(folder, 0.006, 0.0033, 0.7)
            x2 = 0.6 + 0.25 * wave["wavelength"]
            run = fp.read_run(folder)
            a, src = plot_floe_flexure.incident_of(run, folder, wave["omega"], wave["period"], 4,
                                                   f"separated:0.6,{x2}", None, None)
            self.assertAlmostEqual(a, 0.006, delta=0.03 * 0.006)
            self.assertIn("Goda", src)

    def test_a_run_without_snapshots_is_read_from_its_gauge_record(self):
        import shutil

        with tempfile.TemporaryDirectory() as folder:
            run, kept = os.path.join(folder, "run"), os.path.join(folder, "kept")
            os.makedirs(run)
            wave = self.make_run(run, 0.006, 0.0033, 0.7)
            x2 = 0.6 + 0.25 * wave["wavelength"]
            os.makedirs(kept)
            shutil.copyfile(os.path.join(run, "run.json"), os.path.join(kept, "run.json"))
            incident_wave.write_gauge_record(run, (0.6, x2),
                                             os.path.join(kept, incident_wave.GAUGE_RECORD))
            a = incident_wave.separate(run, 0.6, x2, periods=4, window=2)["rows"]
            b = incident_wave.separate(kept, 0.6, x2, periods=4, window=2)["rows"]
            self.assertEqual(len(a), len(b))
            for ra, rb in zip(a, b):
                self.assertEqual((ra["t0"], ra["t1"]), (rb["t0"], rb["t1"]))
                self.assertAlmostEqual(ra["incident"], rb["incident"], delta=1e-12)
                self.assertAlmostEqual(ra["reflected"], rb["reflected"], delta=1e-12)
            # other gauges than those recorded: refused, naming the record
            with self.assertRaisesRegex(Exception, "snapshot_gauges.csv at x = 0.5"):
                incident_wave.separate(kept, 0.5, x2, periods=4)

    def test_a_run_continued_from_a_snapshot_is_read_as_one(self):
        # The run killed outright at 2.6 s (no run.json) and continued from its snapshot at
        # 2.5 s into out_2: the separation over the last 4 periods (0.8 s each, from 0.8 s)
        # needs both folders' snapshots, live and from their gauge records alike.
        import glob
        import json
        import shutil

        with tempfile.TemporaryDirectory() as root:
            whole = os.path.join(root, "whole")
            os.makedirs(whole)
            wave = self.make_run(whole, 0.006, 0.0033, 0.7)
            x2 = 0.6 + 0.25 * wave["wavelength"]
            first, second = os.path.join(root, "out"), os.path.join(root, "out_2")
            os.makedirs(first)
            os.makedirs(second)
            for path in sorted(glob.glob(os.path.join(whole, "snap_*.h5"))):
                i = int(os.path.basename(path)[5:11])
                if i <= 52:  # to 2.6 s in the first folder, from 2.5 s in the second
                    shutil.copyfile(path, os.path.join(first, os.path.basename(path)))
                if i >= 50:
                    shutil.copyfile(path, os.path.join(second, os.path.basename(path)))
            with open(os.path.join(whole, "run.json")) as f:
                run = json.load(f)
            run["resumed_from"] = {"snapshot": os.path.join(first, "snap_000050.h5"),
                                   "time": 2.5, "step": 50}
            with open(os.path.join(second, "run.json"), "w") as f:
                json.dump(run, f)
            for folder in (first, second):  # read_probes finds a run folder by its probes
                syn.write_probes(folder, {"t": np.array([0.0]), "x": np.array([0.0])})
            a = incident_wave.separate(whole, 0.6, x2, periods=4)["rows"][0]
            b = incident_wave.separate(second, 0.6, x2, periods=4)["rows"][0]
            self.assertEqual((a["t0"], a["t1"]), (b["t0"], b["t1"]))
            self.assertAlmostEqual(a["incident"], b["incident"], delta=1e-12)
            self.assertEqual(len(fp.list_snapshots(second, whole=True)), 81)
            self.assertEqual(len(fp.list_snapshots(second)), 31)
            # the same from gauge records beside each folder's copy, as the sweep's archive
            kept = os.path.join(root, "kept")
            for folder in (first, second):
                target = os.path.join(kept, os.path.basename(folder))
                os.makedirs(target)
                shutil.copyfile(os.path.join(folder, "probes.csv"),
                                os.path.join(target, "probes.csv"))
                incident_wave.write_gauge_record(folder, (0.6, x2),
                                                 os.path.join(target, incident_wave.GAUGE_RECORD),
                                                 run=run)
            shutil.copyfile(os.path.join(second, "run.json"),
                            os.path.join(kept, "out_2", "run.json"))
            c = incident_wave.separate(os.path.join(kept, "out_2"), 0.6, x2, periods=4)["rows"][0]
            self.assertEqual((a["t0"], a["t1"]), (c["t0"], c["t1"]))
            self.assertAlmostEqual(a["incident"], c["incident"], delta=1e-12)

    def test_spacing_near_half_a_wavelength_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = self.make_run(folder, 0.006, 0.0, 0.0, n_snap=5)
            lam = wave["wavelength"]
            rc, text = quiet(incident_wave.main, [folder, "--gauges", "0.5", str(0.5 + 0.5 * lam)])
            self.assertEqual(rc, 2)
            self.assertIn("wavelengths", text)

    def test_command_writes_its_tables(self):
        with tempfile.TemporaryDirectory() as folder:
            wave = self.make_run(folder, 0.005, 0.001, 0.0, n_snap=41)
            lam = wave["wavelength"]
            rc, _ = quiet(incident_wave.main, [folder, "--gauges", "0.6", str(0.6 + 0.3 * lam),
                                               "--periods", "2"])
            self.assertEqual(rc, 0)
            for name in ("incident_wave.md", "incident_wave.csv"):
                self.assertTrue(os.path.exists(os.path.join(folder, name)))


if __name__ == "__main__":
    unittest.main()
