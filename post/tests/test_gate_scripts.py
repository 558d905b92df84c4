"""post/tip_error.py and post/plot_gate.py on a synthetic gate run with several references (the
run.json "references" that floesph writes from the case's reference.series lines)."""

import contextlib
import io
import json
import os
import tempfile
import unittest

import numpy as np

import plot_gate
import tip_error
from tests import synthetic as syn


def quiet(fn, *args):
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        try:
            res = fn(*args)
        except SystemExit as e:
            res = e.code
    return res, out.getvalue()


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def er_d(ts, ds, tr, dr):
    d = np.interp(tr, ts, ds)
    return np.sqrt(np.sum((d - dr) ** 2)) / np.sqrt(np.sum(dr ** 2))


class GateScriptsTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = self._tmp.name
        self.out = os.path.join(self.tmp, "run")
        t = np.linspace(0.0, 0.4, 201)
        self.t, self.dx, self.dy = t, 0.04 * np.sin(5 * t), 0.01 * t
        syn.write_probes(self.out, {"t": t, "tip_dx": self.dx, "tip_dy": self.dy})
        # aa: sampled from t = 2 ms with an offset of 1 mm (subtracted); bb: from 0.014 s with a
        # real displacement (not subtracted, as floesph's referenceOffset).
        self.files = {}
        for name, t0, scale, offset in (("aa_dx", 0.002, 1.1, 1e-3), ("aa_dy", 0.002, 0.9, 0.0),
                                        ("bb_dx", 0.014, 1.0, 0.0)):
            tr = np.linspace(t0, 0.38, 12)
            base = np.interp(tr, t, self.dx if name.endswith("dx") else self.dy)
            path = os.path.join(self.tmp, name + ".txt")
            np.savetxt(path, np.column_stack([tr, scale * base + offset]))
            self.files[name] = path
        syn.write_run(self.out, {"case.title": "gate", "case.dx": "0.0025"})
        run = read_json(os.path.join(self.out, "run.json"))
        run["scheme"] = "zhang2019"
        run["reference_primary"] = "aa"
        run["er_d_horizontal_aa"] = 0.1
        run["er_d_vertical_aa"] = 0.1
        run["er_d_horizontal_bb"] = 0.0
        aa0 = np.loadtxt(self.files["aa_dx"])[0, 1]
        run["references"] = {
            "aa": {"primary": True,
                   "horizontal": {"probe": "tip_dx", "file": self.files["aa_dx"],
                                  "offset_subtracted": aa0},
                   "vertical": {"probe": "tip_dy", "file": self.files["aa_dy"],
                                "offset_subtracted": np.loadtxt(self.files["aa_dy"])[0, 1]}},
            "bb": {"primary": False,
                   "horizontal": {"probe": "tip_dx", "file": self.files["bb_dx"],
                                  "offset_subtracted": 0.0}},
        }
        with open(os.path.join(self.out, "run.json"), "w", encoding="utf-8") as f:
            json.dump(run, f)

    def tearDown(self):
        self._tmp.cleanup()

    def expected(self, name, axis):
        r = np.loadtxt(self.files[name])
        tr, dr = r[:, 0], r[:, 1] - (r[0, 1] if abs(r[0, 0]) < 5e-3 else 0.0)
        return 100.0 * er_d(self.t, self.dx if axis == "dx" else self.dy, tr, dr)

    def test_tip_error_reads_every_reference_of_the_run(self):
        rc, text = quiet(tip_error.main, [self.out])
        self.assertIn(rc, (None, 0), text)
        lines = text.strip().splitlines()
        self.assertEqual(len(lines), 3, text)
        self.assertTrue(lines[0].startswith("tip_dx vs aa: "), text)  # the primary first
        for line, (name, axis) in zip(lines, (("aa_dx", "dx"), ("aa_dy", "dy"), ("bb_dx", "dx"))):
            got = float(line.split("Er_d = ")[1].split(" %")[0])
            self.assertAlmostEqual(got, self.expected(name, axis), places=2)
        # bb's first value (at 0.014 s) is a real displacement, kept: subtracting it would
        # give another figure
        r = np.loadtxt(self.files["bb_dx"])
        shifted = 100.0 * er_d(self.t, self.dx, r[:, 0], r[:, 1] - r[0, 1])
        got = float(lines[2].split("Er_d = ")[1].split(" %")[0])
        self.assertGreater(abs(got - shifted), 1.0)

    def test_tip_error_with_files_as_before(self):
        rc, text = quiet(tip_error.main, [self.out, self.files["aa_dx"], self.files["aa_dy"]])
        self.assertIn(rc, (None, 0), text)
        got = float(text.splitlines()[0].split("Er_d = ")[1].split(" %")[0])
        self.assertAlmostEqual(got, self.expected("aa_dx", "dx"), places=2)
        rc, text = quiet(tip_error.main, [self.out, self.files["aa_dx"]])
        self.assertEqual(rc, 2, text)

    def test_references_for_the_plots(self):
        run = read_json(os.path.join(self.out, "run.json"))
        refs = plot_gate.run_references(run)
        self.assertEqual([r[0] for r in refs], ["aa", "bb"])
        self.assertTrue(refs[0][1])
        self.assertEqual(sorted(refs[0][2]), ["dx", "dy"])
        self.assertEqual(sorted(refs[1][2]), ["dx"])
        t, d = refs[0][2]["dx"]
        base = np.interp(t, self.t, self.dx)
        self.assertAlmostEqual(d[0], 0.0, places=12)  # the offset floesph subtracted
        self.assertAlmostEqual(d[-1], 1.1 * (base[-1] - base[0]), places=9)
        errors = plot_gate.reference_errors(run)
        self.assertEqual(errors["aa"], {"dx": 0.1, "dy": 0.1})
        self.assertIsNone(errors["bb"]["dy"])
        rc, text = quiet(plot_gate.plot_tip, self.out)
        self.assertIn(rc, (None, 0), text)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "gate_tip.png")))

    def test_run_json_of_before_reference_series(self):
        case_dir = os.path.join(self.tmp, "case")
        os.makedirs(case_dir)
        np.savetxt(os.path.join(case_dir, "experiment_tip_dx.txt"), [[0.01, 0.002], [0.1, 0.03]])
        run = {"case_file": os.path.join(case_dir, "case.ini"),
               "case": {"reference.tip_dx": "experiment_tip_dx.txt"},
               "er_d_horizontal": 0.3, "er_d_vertical": 0.5}
        refs = plot_gate.run_references(run)
        self.assertEqual([(r[0], r[1]) for r in refs], [("experiment", True)])
        t, d = refs[0][2]["dx"]
        self.assertAlmostEqual(d[0], 0.0)  # the old floesph always subtracted the first value
        self.assertAlmostEqual(d[1], 0.028)
        self.assertEqual(plot_gate.reference_errors(run)["experiment"], {"dx": 0.3, "dy": 0.5})


if __name__ == "__main__":
    unittest.main()
