"""post/plot_probes.py: the panels of one run and of several overlaid."""

import os
import tempfile
import unittest

import numpy as np

import floesph_post as fp
import plot_probes
from tests import synthetic as syn
from tests.test_floe_scripts import quiet


class PlotProbesTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = self._tmp.name
        t = np.linspace(0.0, 1.0, 11)
        self.a = os.path.join(self.tmp, "a")
        self.b = os.path.join(self.tmp, "b")
        syn.write_run(self.a, {"case.title": "A"})
        syn.write_probes(self.a, {"t": t, "heave": t, "pitch": 2 * t})
        syn.write_run(self.b, {"case.title": "B"})
        syn.write_probes(self.b, {"t": t, "pitch": 3 * t, "eta_1m": 4 * t})

    def tearDown(self):
        self._tmp.cleanup()

    def test_panels_union_in_order_with_the_runs_lacking_a_probe_noted(self):
        runs = [("a", fp.read_probes(self.a)), ("b", fp.read_probes(self.b))]
        drawn, missing = plot_probes.panels(runs)
        self.assertEqual([name for name, _ in drawn], ["heave", "pitch", "eta_1m"])
        self.assertEqual([label for label, _, _ in drawn[1][1]], ["a", "b"])
        np.testing.assert_allclose(drawn[1][1][1][2], 3 * runs[1][1]["t"])
        self.assertEqual(missing, [("b", "heave"), ("a", "eta_1m")])

    def test_wanted_probes_pick_and_order_the_panels(self):
        runs = [("a", fp.read_probes(self.a)), ("b", fp.read_probes(self.b))]
        drawn, missing = plot_probes.panels(runs, ["eta_1m", "pitch"])
        self.assertEqual([name for name, _ in drawn], ["eta_1m", "pitch"])
        self.assertEqual(missing, [("a", "eta_1m")])
        with self.assertRaises(fp.PostError) as e:
            plot_probes.panels(runs, ["pitch", "surge"])
        self.assertIn("surge", str(e.exception))
        self.assertIn("heave, pitch, eta_1m", str(e.exception))

    def test_units_take_the_longest_matching_name(self):
        self.assertEqual(plot_probes.unit_of("pitch"), "rad")
        self.assertEqual(plot_probes.unit_of("p_bottom"), "Pa")
        self.assertEqual(plot_probes.unit_of("tension_left"), "N/m")

    def test_compare_writes_the_figure_and_refuses_bad_labels_and_probes(self):
        res, text = quiet(plot_probes.main, [self.a, "--compare", self.b, "--labels", "one",
                                             "two", "--out", "cmp.png"])
        self.assertIsNone(res, text)
        self.assertTrue(os.path.isfile(os.path.join(self.a, "cmp.png")))
        self.assertIn("note: two has no probe heave", text)
        res, text = quiet(plot_probes.main, [self.a, "--compare", self.b, "--labels", "one"])
        self.assertEqual(res, 2)
        self.assertIn("1 label(s) for 2 run(s)", text)
        res, text = quiet(plot_probes.main, [self.a, "--probes", "surge"])
        self.assertEqual(res, 2)
        self.assertIn("surge", text)


if __name__ == "__main__":
    unittest.main()
