"""post/period_mean.py: the running mean over one period removes the wave and keeps the rest."""

import os
import tempfile
import unittest

import numpy as np

import period_mean
from tests import synthetic as syn
from tests.test_floe_scripts import quiet


class PeriodMeanTest(unittest.TestCase):
    def test_removes_the_harmonics_keeps_a_trend(self):
        T = 1.10685
        # non-uniform sampling like probes.csv (the probe fires at the first step past each
        # interval)
        t = np.cumsum(np.full(1200, 0.0104) + 0.0003 * np.sin(np.arange(1200)))
        y = 0.001 + 0.002 * t + 0.03 * np.cos(2 * np.pi * t / T) + 0.004 * np.sin(4 * np.pi * t / T)
        mid, mean = period_mean.period_mean(t, y, T)
        self.assertGreater(mid[0], t[0] + 0.5 * T - 0.011)
        self.assertLess(mid[-1], t[-1] - 0.5 * T + 0.011)
        # the trapezoid rule and the interpolated window ends err by O((omega h)^2 / 12) of the
        # 0.03 amplitude, about 1e-6 at h = 0.0104 s; a mean left with the wave in it would be
        # off by up to 0.03
        np.testing.assert_allclose(mean, 0.001 + 0.002 * mid, atol=2e-6)

    def test_cli_and_bad_input(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "run")
            wave = syn.wave_report(period=0.8, height=0.02, depth=0.5)
            syn.write_run(run, {"case.mode": "coupled"}, wave)
            t = np.arange(0, 8.0, 0.01)
            syn.write_probes(run, {"t": t, "surge": 0.01 * t + 0.02 * np.cos(2 * np.pi * t / 0.8)})
            png = os.path.join(tmp, "pm.png")
            rc, text = quiet(period_mean.main, [f"{run}:surge", "--out", png])
            self.assertEqual(rc, 0, text)
            self.assertTrue(os.path.isfile(png))
            self.assertIn("0.01400", text)  # the period mean at t = 1.4 s (first print at T/2)
            rc, text = quiet(period_mean.main, [f"{run}:heave"])
            self.assertEqual(rc, 2)
            self.assertIn("no 'heave' column", text)
            rc, text = quiet(period_mean.main, [run])
            self.assertEqual(rc, 2)
            self.assertIn("OUTDIR:COLUMN", text)


if __name__ == "__main__":
    unittest.main()
