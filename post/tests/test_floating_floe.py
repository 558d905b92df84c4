"""plot_floating_floe.py on a synthetic run with a known settled draft and a decaying heave."""

import contextlib
import io
import os
import tempfile
import unittest

import numpy as np

import plot_floating_floe as pff
from tests import synthetic as syn


def floe_run(folder, settled_heave, level_rise, decay=3.0):
    """A floe 0.05 m thick, rho 890, released at draft 0.040 under water 0.5 deep; its heave
    settles to `settled_heave` with a decaying oscillation, the level rises by `level_rise`."""
    case = {"case.mode": "coupled", "solid.rho0": "890", "fluid.rho0": "1000",
            "solid.plate": "0.85 0.46 1.15 0.51", "geometry.fluid_block": "0 0 2.0 0.5"}
    syn.write_run(folder, case)
    t = np.linspace(0.0, 4.0, 801)
    heave = settled_heave * (1.0 - np.exp(-decay * t) * np.cos(10.0 * t))
    slosh = 1e-3 * np.sin(7.0 * t)  # cancels between the symmetric gauges
    level = level_rise * (1.0 - np.exp(-decay * t))
    syn.write_probes(folder, {"t": t, "heave": heave, "pitch": 1e-6 * np.sin(t),
                              "eta_a": level + slosh, "eta_b": level - slosh})


class FloatingFloeTest(unittest.TestCase):
    def test_settled_draft_and_decay_are_measured(self):
        with tempfile.TemporaryDirectory() as d:
            # settles 4.5 mm deeper with the level 0.8 mm up: draft 0.040 + 0.0045 + 0.0008
            floe_run(d, -0.0045, 0.0008)
            a = pff.analyse(d, window=1.0)
            self.assertAlmostEqual(a["draft_settled"], 0.0453, delta=2e-5)
            self.assertAlmostEqual(a["draft_theory"], 0.0445, places=12)
            self.assertAlmostEqual(a["draft_error"], 0.0008 / 0.05, delta=5e-4)
            self.assertLess(a["rms_last"], a["rms_first"])
            rows, ok = pff.report(a)
            self.assertTrue(ok)
            pff.write(d, a, rows)
            self.assertTrue(os.path.isfile(os.path.join(d, "floating_floe.png")))
            self.assertTrue(os.path.isfile(os.path.join(d, "floating_floe_errors.md")))

    def test_a_wrong_draft_is_a_miss(self):
        with tempfile.TemporaryDirectory() as d:
            floe_run(d, -0.0045 + 0.002, 0.0)  # 2 mm high: 4 % of the thickness
            rows, ok = pff.report(pff.analyse(d, window=1.0))
            self.assertFalse(ok)
            self.assertEqual(rows[0][-1], "MISS")

    def test_missing_gauges_are_reported(self):
        with tempfile.TemporaryDirectory() as d:
            syn.write_run(d, {"solid.plate": "0 0 1 0.05", "geometry.fluid_block": "0 0 2 0.5"})
            syn.write_probes(d, {"t": np.linspace(0, 3, 10), "heave": np.zeros(10),
                                 "pitch": np.zeros(10)})
            with contextlib.redirect_stderr(io.StringIO()):
                with self.assertRaises(Exception) as e:
                    pff.analyse(d)
            self.assertIn("elevation gauge", str(e.exception))


if __name__ == "__main__":
    unittest.main()
