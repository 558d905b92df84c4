"""post/load_noise.py: the running-mean residual finds an alternating load and ignores a smooth
one."""

import os
import tempfile
import unittest

import numpy as np

import load_noise
from tests import synthetic as syn
from tests.test_floe_scripts import quiet


class LoadNoiseTest(unittest.TestCase):
    def test_smooth_load_is_quiet_and_an_oscillation_is_measured(self):
        t = np.arange(0.0, 0.04, 3e-5)
        smooth = 20.0 + 500.0 * t + 5.0 * np.sin(2 * np.pi * t / 0.03)
        rms, mean = load_noise.load_noise(t, smooth, 0.002)
        # what a 2 ms mean leaves of a 33 Hz sine: about A (omega w)^2 / 24 = 0.036 N/m
        self.assertLess(rms, 0.05)
        # a 2.4 kHz oscillation of amplitude 100 N/m: rms 100/sqrt(2) less the little the
        # 2 ms mean keeps of it (the window spans 4.8 of its periods)
        noisy = smooth + 100.0 * np.sin(2 * np.pi * 2400.0 * t)
        rms, mean = load_noise.load_noise(t, noisy, 0.002)
        self.assertAlmostEqual(rms, 100.0 / np.sqrt(2), delta=3.0)
        self.assertAlmostEqual(mean, float(np.mean(smooth[67:-67])), delta=1.0)

    def test_cli_and_bad_input(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "run")
            syn.write_run(run, {"case.mode": "coupled"})
            t = np.arange(0.0, 0.04, 3e-5)
            syn.write_probes(run, {"t": t, "tip_dx": 1e-3 * t,
                                   "load_x": 10.0 + 4.0 * (-1.0) ** np.arange(len(t))})
            rc, text = quiet(load_noise.main, [run])
            self.assertEqual(rc, 0, text)
            self.assertIn("load_x noise rms 4.0", text)  # 4 (1 + 1/67): the odd window
            rc, text = quiet(load_noise.main, [run, "--probe", "load_z"])
            self.assertEqual(rc, 2, text)
            self.assertIn("no probe load_z", text)
            rc, text = quiet(load_noise.main, [run, "--window", "0"])
            self.assertEqual(rc, 2, text)


if __name__ == "__main__":
    unittest.main()
