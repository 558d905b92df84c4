"""post/water_drift.py on a synthetic tank whose particles drift at known speeds."""

import os
import tempfile
import unittest

import h5py
import numpy as np

import water_drift
from tests import synthetic as syn
from tests.test_floe_scripts import quiet


def write_fluid_snapshot(folder, index, time, ids, pos):
    """snap_%06d.h5 with a 'fluid' set holding position (padded to 3) and id, in a shuffled
    order (the script must follow particles by id, not by row)."""
    order = np.random.default_rng(index).permutation(len(ids))
    p3 = np.zeros((len(ids), 3))
    p3[:, :2] = pos[order]
    with h5py.File(os.path.join(folder, f"snap_{index:06d}.h5"), "w") as f:
        f.attrs["time"] = np.float64(time)
        f.attrs["step"] = np.int64(index)
        f.attrs["dimension"] = np.int32(2)
        g = f.create_group("fluid")
        g.attrs["count"] = np.int64(len(ids))
        g.create_dataset("position", data=p3)
        g.create_dataset("id", data=np.asarray(ids, dtype=np.int64)[order])


class WaterDriftTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def make_tank(self, folder, snapshots_per_period=4, periods=8, faster_from=None):
        wave = syn.wave_report(period=1.0, height=0.04, depth=0.5)
        syn.write_run(folder, {"case.mode": "fluid"}, wave)
        xs = np.arange(0.02, 4.0, 0.04)
        ys = np.arange(0.005, 0.5, 0.01)
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        x0, y0 = X.ravel(), Y.ravel()
        ids = np.arange(len(x0)) + 7
        depth = np.round(y0.max() - y0, 9)
        # drift 0.01 m/s in the top 10 mm, 0.004 below, -0.002 deeper than 50 mm; 0.003 more
        # downstream of x = 2 m; an orbital motion of 0.03 m on top
        u = np.where(depth < 0.01, 0.01, np.where(depth < 0.05, 0.004, -0.002)) + 0.003 * (x0 >= 2.0)
        om = wave["omega"]
        n = snapshots_per_period * periods
        for s in range(n + 1):
            t = s * wave["period"] / snapshots_per_period
            # faster_from: every drift doubles from that time on
            drifted = u * t if faster_from is None else u * (t + max(0.0, t - faster_from))
            pos = np.column_stack([x0 + drifted + 0.03 * np.cos(om * t + x0), y0 + 0.01 * np.sin(om * t)])
            write_fluid_snapshot(folder, s, t, ids, pos)
        return wave

    def test_drift_by_depth_and_x_as_constructed(self):
        folder = os.path.join(self.tmp, "tank")
        os.makedirs(folder)
        self.make_tank(folder)
        # x bins [0.5, 1.5), [1.5, 2.5), [2.5, 3.5): a particle moves less than 0.2 m before the
        # window starts, so the first bin holds only slow particles and the last only fast ones
        r = water_drift.analyse(folder, 5, 0.5, 3.5, 1.0, (0.01, 0.05, 0.09))
        got = {(q["depth_lo"], q["x_lo"]): q["drift"] for q in r["rows"]}
        expect = {(0.0, 0.5): 0.01, (0.0, 2.5): 0.013, (0.01, 0.5): 0.004, (0.01, 2.5): 0.007,
                  (0.05, 0.5): -0.002, (0.05, 2.5): 0.001}
        for key, value in expect.items():
            self.assertAlmostEqual(got[key], value, places=10, msg=key)
        self.assertEqual(r["snapshots"], 21)
        for q in r["rows"]:
            self.assertLess(q["closed_tank"], q["stokes"])
        rc, text = quiet(water_drift.main, [folder, "--x0", "0.5", "--x1", "3.5", "--bin", "1"])
        self.assertEqual(rc, 0, text)
        for name in ("water_drift.png", "water_drift.md", "water_drift.csv"):
            self.assertTrue(os.path.isfile(os.path.join(folder, name)), name)

    def test_a_window_that_ends_earlier_follows_the_drift_in_time(self):
        folder = os.path.join(self.tmp, "faster")
        os.makedirs(folder)
        self.make_tank(folder, faster_from=4.0)
        early = water_drift.analyse(folder, 3, 0.5, 1.5, 1.0, (0.01,), end=4.0)
        late = water_drift.analyse(folder, 3, 0.5, 1.5, 1.0, (0.01,))
        self.assertAlmostEqual(early["t_start"], 1.0)
        self.assertAlmostEqual(early["t_end"], 4.0)
        self.assertAlmostEqual(early["rows"][0]["drift"], 0.01, places=10)
        self.assertAlmostEqual(late["t_end"], 8.0)
        self.assertAlmostEqual(late["rows"][0]["drift"], 0.02, places=10)
        rc, text = quiet(water_drift.main, [folder, "--end", "9"])
        self.assertEqual(rc, 2)
        self.assertIn("after the last snapshot", text)
        rc, text = quiet(water_drift.main, [folder, "--end", "2", "--periods", "3"])
        self.assertEqual(rc, 2)
        self.assertIn("at least 6", text)

    def test_too_few_snapshots_and_bad_options(self):
        folder = os.path.join(self.tmp, "sparse")
        os.makedirs(folder)
        self.make_tank(folder, snapshots_per_period=1, periods=4)
        rc, text = quiet(water_drift.main, [folder])
        self.assertEqual(rc, 2)
        self.assertIn("at least 6", text)
        rc, text = quiet(water_drift.main, [folder, "--layers", "0.05,0.01"])
        self.assertEqual(rc, 2)
        self.assertIn("increasing", text)
        rc, text = quiet(water_drift.main, [os.path.join(self.tmp, "nowhere")])
        self.assertEqual(rc, 2)


if __name__ == "__main__":
    unittest.main()
