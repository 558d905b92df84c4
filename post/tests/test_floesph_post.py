"""post/floesph_post.py: reading a run that was interrupted and resumed as one run."""

import contextlib
import io
import json
import os
import shutil
import tempfile
import unittest

import numpy as np

import floesph_post as fp
from tests import synthetic as syn


def resumed_run(folder, previous, t_resume, t, values):
    """A run folder as `floesph run --resume previous/snap_000003.h5` leaves it: probes from
    t_resume on, run.json naming the snapshot and its time."""
    syn.write_probes(folder, {"t": t, "x": values})
    with open(os.path.join(folder, "run.json"), "w", encoding="utf-8") as f:
        json.dump({"status": "completed",
                   "resumed_from": {"snapshot": os.path.join(previous, "snap_000003.h5"),
                                    "time": t_resume, "step": 30}}, f)


class ResumedProbes(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, self.root)
        self.a = os.path.join(self.root, "out")
        self.b = os.path.join(self.root, "out_2")
        # The interrupted run sampled on to 0.7 s; the resumed one continues from 0.5 s.
        t_a = np.round(np.arange(0.0, 0.71, 0.1), 12)
        syn.write_probes(self.a, {"t": t_a, "x": t_a})
        syn.write_run(self.a, {}, None, status="interrupted")
        t_b = np.round(np.arange(0.5, 1.01, 0.1), 12)
        resumed_run(self.b, self.a, 0.5, t_b, 10 + t_b)

    def test_the_runs_it_continues_come_first_up_to_the_resume_time(self):
        p = fp.read_probes(self.b)
        np.testing.assert_allclose(p["t"], np.arange(0.0, 1.01, 0.1), atol=1e-12)
        np.testing.assert_allclose(p["x"][:5], [0.0, 0.1, 0.2, 0.3, 0.4], atol=1e-12)
        np.testing.assert_allclose(p["x"][5:], 10 + np.arange(0.5, 1.01, 0.1), atol=1e-12)
        self.assertEqual(len(fp.read_probes(self.b, whole=False)["t"]), 6)

    def test_a_chain_of_three_runs_moved_whole_is_joined(self):
        c = os.path.join(self.root, "out_3")
        t_c = np.round(np.arange(0.8, 1.31, 0.1), 12)
        resumed_run(c, self.b, 0.8, t_c, 20 + t_c)
        tree = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, tree)
        for name in ("out", "out_2", "out_3"):
            shutil.copytree(os.path.join(self.root, name), os.path.join(tree, name))
        shutil.rmtree(self.a)  # the recorded paths no longer exist: the siblings are used
        shutil.rmtree(self.b)
        p = fp.read_probes(os.path.join(tree, "out_3"))
        np.testing.assert_allclose(p["t"], np.arange(0.0, 1.31, 0.1), atol=1e-12)
        np.testing.assert_allclose(p["x"][[4, 5, 7, 8, 13]], [0.4, 10.5, 10.7, 20.8, 21.3],
                                   atol=1e-12)

    def test_a_missing_earlier_run_leaves_this_runs_probes_with_a_warning(self):
        shutil.rmtree(self.a)
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            p = fp.read_probes(self.b)
        self.assertEqual(len(p["t"]), 6)
        self.assertIn("t = 0.5 s", err.getvalue())

    def test_other_columns_in_the_earlier_run_are_an_error(self):
        syn.write_probes(self.a, {"t": np.array([0.0, 0.1]), "y": np.array([1.0, 2.0])})
        with self.assertRaises(fp.PostError):
            fp.read_probes(self.b)


if __name__ == "__main__":
    unittest.main()
