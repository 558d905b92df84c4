"""The floe analysis scripts on synthetic output folders built with known answers."""

import contextlib
import io
import math
import os
import tempfile
import unittest

import numpy as np

import floe_analysis as fa
import floesph_post as fp
import plot_floe_drift
import plot_floe_flexure
import plot_floe_kinematics
import plot_floe_point_load
from tests import synthetic as syn
from theory import linear_floe as lf
from theory.beam_on_foundation import FreeBeamOnFoundation, plate_rigidity
from theory.floating_plate import FloatingPlate


def quiet(fn, *args):
    """Run fn(*args) with stdout/stderr captured; returns (result or SystemExit code, text)."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        try:
            res = fn(*args)
        except SystemExit as e:
            res = e.code
    return res, out.getvalue()


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()


class CaseKeysTest(unittest.TestCase):
    def test_joined_and_list_values(self):
        run = {"case": {"solid.plate": "0 0.5 0.6 0.51 ; 0.6 0.5 1 0.51",
                        "load.point": ["0.5 0.505 0 -10"], "solid.E": "5e8"}}
        self.assertEqual(fa.case_numbers(run, "solid.plate"), [[0, 0.5, 0.6, 0.51], [0.6, 0.5, 1, 0.51]])
        self.assertEqual(fa.plate_box(run), (0.0, 0.5, 1.0, 0.51))
        self.assertEqual(fa.case_numbers(run, "load.point"), [[0.5, 0.505, 0.0, -10.0]])
        self.assertEqual(fa.case_float(run, "solid.E"), 5e8)
        self.assertEqual(fa.case_float(run, "solid.rho0", 1000.0), 1000.0)
        with self.assertRaises(fa.PostError):
            fa.case_float(run, "solid.nu")

    def test_harmonic_fit(self):
        om = 2 * math.pi / 0.7
        t = np.linspace(1.0, 1.0 + 5 * 0.7, 201)
        y = 0.3 + 0.02 * t + 0.05 * np.cos(om * t - 0.4)
        f = fa.harmonic_fit(t, y, om, trend=True)
        self.assertAlmostEqual(f["amplitude"], 0.05, places=12)
        self.assertAlmostEqual(f["slope"], 0.02, places=12)
        self.assertAlmostEqual(np.angle(f["A"]), 0.4, places=10)  # Re{A e^{-i om t}}


class KinematicsTest(TempDirTest):
    def make_run(self, folder, a_fac=1.0, heave=0.97, surge=1.05, drift=1.5, pitch=0.8,
                 periods=12, extra=None):
        wave = syn.wave_report(period=0.8, height=0.02 * a_fac, depth=0.5)
        T, om, k, d, c = (wave[q] for q in ("period", "omega", "wavenumber", "depth", "celerity"))
        a = wave["stokes_a1"]
        t = np.arange(0, periods * 40 + 1) * T / 40
        U = drift * lf.stokes_drift(a, om, k, d)
        cols = {
            "t": t,
            "surge": 0.1 + U * t + surge * a / math.tanh(k * d) * np.cos(om * t - 0.3),
            "heave": -0.002 + heave * a * np.cos(om * t + 0.5),
            "pitch": pitch * k * a * np.sin(om * t),
            "mooring_tension_1": 1.0 + 0 * t,
            **(extra(t, om) if extra else {}),
        }
        syn.write_probes(folder, cols)
        syn.write_run(folder, {"case.mode": "coupled", "solid.plate": "2 0.49 2.2 0.5"}, wave)
        return wave, U

    def test_fits_come_out_as_constructed(self):
        folder = os.path.join(self.tmp, "floe")
        wave, U = self.make_run(folder)
        r = plot_floe_kinematics.analyse(folder, 5)
        self.assertAlmostEqual(r["heave_rao"], 0.97, places=9)
        self.assertAlmostEqual(r["surge_rao"] / r["surge_rao_theory"], 1.05, places=9)
        self.assertAlmostEqual(r["pitch_rao"], 0.8, places=9)
        self.assertAlmostEqual(r["drift_over_c"], U / wave["celerity"], places=12)
        self.assertAlmostEqual(r["drift_ratio"], 1.5, places=8)
        self.assertLess(abs(r["drift_peaks_over_c"] / r["drift_over_c"] - 1), 1e-6)
        self.assertTrue(r["pass_heave"] and r["pass_surge"] and r["pass_drift"])
        self.assertAlmostEqual(r["t_end"] - r["t_start"], 5 * 0.8, places=12)
        rc, text = quiet(plot_floe_kinematics.main, [folder])
        self.assertEqual(rc, 0, text)
        self.assertIn("PASS", text)
        for name in ("floe_kinematics.png", "floe_kinematics_errors.md", "floe_kinematics_errors.csv"):
            self.assertTrue(os.path.isfile(os.path.join(folder, name)), name)

    def test_window_ending_earlier(self):
        # the drift reverses at t = 5 s: the last 5 periods (5.6-9.6 s) see the late one, the 5
        # ending at 5 s the early one
        folder = os.path.join(self.tmp, "late")
        wave, U = self.make_run(folder, drift=1.0)
        cols = fp.read_probes(folder)
        t = cols["t"]
        cols["surge"] = cols["surge"] + np.where(t > 5.0, -2.0 * U * (t - 5.0), 0.0)
        syn.write_probes(folder, cols)
        late = plot_floe_kinematics.analyse(folder, 5)
        early = plot_floe_kinematics.analyse(folder, 5, t_end=5.0)
        self.assertAlmostEqual(early["drift_ratio"], 1.0, places=8)
        self.assertAlmostEqual(late["drift_ratio"], -1.0, places=8)
        self.assertAlmostEqual(early["t_end"], 5.0, places=12)
        rc, text = quiet(plot_floe_kinematics.main, [folder, "--end", "5"])
        self.assertEqual(rc, 0, text)
        self.assertIn("window t = 1-5 s", text)

    def test_misses_are_reported(self):
        folder = os.path.join(self.tmp, "bad")
        self.make_run(folder, heave=1.3, surge=0.7, drift=5.0)
        r = plot_floe_kinematics.analyse(folder, 5)
        self.assertFalse(r["pass_heave"] or r["pass_surge"] or r["pass_drift"])
        rc, text = quiet(plot_floe_kinematics.main, [folder, "--strict"])
        self.assertEqual(rc, 1)
        self.assertIn("MISS", text)

    def test_incident_gauge_from_another_run(self):
        floe = os.path.join(self.tmp, "floe")
        tank = os.path.join(self.tmp, "tank")
        self.make_run(floe)
        wave, _ = self.make_run(tank, extra=lambda t, om: {"eta_floe": 0.011 * np.cos(om * t + 1.0)})
        a = wave["stokes_a1"]
        r = plot_floe_kinematics.analyse(floe, 5, "eta_floe", tank)
        self.assertAlmostEqual(r["a"], 0.011, places=12)
        self.assertAlmostEqual(r["heave_rao"], 0.97 * a / 0.011, places=9)
        rc, text = quiet(plot_floe_kinematics.main, [floe, "--incident-run", tank, "--incident-gauge", "eta_floe"])
        self.assertEqual(rc, 0, text)
        # a gauge of the run itself
        self.make_run(floe, extra=lambda t, om: {"eta_up": 0.0125 * np.sin(om * t)})
        r = plot_floe_kinematics.analyse(floe, 5, "eta_up")
        self.assertAlmostEqual(r["a"], 0.0125, places=12)

    def test_missing_input_exits_nonzero(self):
        rc, text = quiet(plot_floe_kinematics.main, [os.path.join(self.tmp, "nowhere")])
        self.assertEqual(rc, 2)
        self.assertIn("no output folder", text)
        folder = os.path.join(self.tmp, "short")
        self.make_run(folder, periods=3)
        rc, text = quiet(plot_floe_kinematics.main, [folder])
        self.assertEqual(rc, 2)
        self.assertIn("shorter than 5 wave periods", text)
        syn.write_probes(folder, {"t": np.arange(300) * 0.02, "heave": np.zeros(300)})
        rc, text = quiet(plot_floe_kinematics.main, [folder])
        self.assertEqual(rc, 2)
        self.assertIn("no 'surge' column", text)
        syn.write_run(folder, {}, None)
        rc, text = quiet(plot_floe_kinematics.main, [folder])
        self.assertEqual(rc, 2)
        self.assertIn("no \"wave\" object", text)

    def test_drift_over_several_runs(self):
        runs = []
        for i, fac in enumerate((0.5, 1.0, 2.0)):
            runs.append(os.path.join(self.tmp, f"run{i}"))
            self.make_run(runs[-1], a_fac=fac, drift=1.0 + 0.5 * i)
        out = os.path.join(self.tmp, "drift")
        rc, text = quiet(plot_floe_drift.main, runs + ["--out", out])
        self.assertEqual(rc, 0, text)
        self.assertTrue(os.path.isfile(os.path.join(out, "floe_drift.png")))
        with open(os.path.join(out, "floe_drift_errors.csv"), encoding="utf-8") as f:
            rows = f.read().splitlines()
        self.assertEqual(len(rows), 4)
        res = plot_floe_drift.gather(runs)
        np.testing.assert_allclose([r["drift_ratio"] for r in res], [1.0, 1.5, 2.0], rtol=1e-8)
        self.assertTrue(res[0]["ka"] < res[1]["ka"] < res[2]["ka"])

    def test_drift_runs_paired_with_their_own_tank(self):
        # two wave heights, each floe run with its own no-floe tank whose gauge gives a
        specs, amps = [], (0.004, 0.013)
        for i, (fac, amp) in enumerate(zip((0.5, 1.5), amps)):
            floe, tank = (os.path.join(self.tmp, f"{n}{i}") for n in ("floe", "tank"))
            self.make_run(floe, a_fac=fac)
            self.make_run(tank, a_fac=fac, extra=lambda t, om, amp=amp: {"eta_floe": amp * np.cos(om * t)})
            specs.append(f"{floe}:{tank}")
        res = plot_floe_drift.gather(specs, incident="eta_floe")
        np.testing.assert_allclose([r["a"] for r in res], amps, rtol=1e-10)
        # the closed-tank surface drift is below the Stokes drift by the return current Q/d
        for r in res:
            q = lf.mass_transport(r["a"], r["omega"], r["k"], r["depth"])
            self.assertAlmostEqual(r["stokes_over_c"] - r["closed_tank_over_c"],
                                   q / r["depth"] / r["celerity"], places=14)
        rc, text = quiet(plot_floe_drift.main, specs + ["--incident-gauge", "eta_floe", "--out", self.tmp])
        self.assertEqual(rc, 0, text)
        rc, text = quiet(plot_floe_drift.main, specs)
        self.assertEqual(rc, 2)
        self.assertIn("needs --incident-gauge", text)


class PointLoadTest(TempDirTest):
    E, NU, THICK, L = 5e8, 0.3, 0.01, 1.0

    def make_run(self, folder, dx, P=10.0, load_x=1.5, sink=0.0, load=True):
        """A strip on 1 <= x <= 2, 0.495 <= y <= 0.505 whose mid-line deflects as the beam
        (load at x = load_x) plus a uniform sinkage; the rows either side of the mid-line carry
        equal and opposite extra displacements (bending-like), which the row mean removes."""
        init = syn.plate_particles(1.0, 0.495, 1.0 + self.L, 0.505, dx)
        beam = FreeBeamOnFoundation(self.L, plate_rigidity(self.E, self.THICK, self.NU), 9810.0, P,
                                    load_x - 1.0)
        w = beam.w(init[:, 0] - 1.0) if load else 0 * init[:, 0]
        ymid = 0.5
        disp = np.zeros_like(init)
        disp[:, 1] = -w - sink + 1e-4 * (init[:, 1] - ymid)
        disp[:, 0] = -(init[:, 1] - ymid) * 0.01 * w
        case = {"case.mode": "coupled", "solid.E": "5e8", "solid.nu": "0.3", "solid.rho0": "500",
                "solid.plate": "1 0.495 2 0.505", "solid.dx": repr(dx), "fluid.rho0": "1000",
                "fluid.gravity": "0 -9.81"}
        if load:
            case["load.point"] = f"{load_x} 0.505 0 {-P} 0.5"
        syn.write_run(folder, case)
        syn.write_snapshot(folder, 0, 0.0, init, 0 * disp)
        syn.write_snapshot(folder, 1, 2.0, init, disp,
                           order=np.random.default_rng(1).permutation(len(init)))
        return beam

    def test_even_and_odd_layers(self):
        for dx in (0.0025, 0.01 / 3):  # 4 layers (two rows straddle the mid-line), 3 layers
            folder = os.path.join(self.tmp, f"pl{dx}")
            beam = self.make_run(folder, dx)
            r = plot_floe_point_load.analyse(folder)
            self.assertEqual(r["time"], 2.0)
            self.assertAlmostEqual(r["length"], 1.0, places=12)
            self.assertAlmostEqual(r["thickness"], 0.01, places=12)
            self.assertAlmostEqual(r["P"], 10.0)
            self.assertLess(r["load_point_error"], 1e-9)
            self.assertLess(r["profile_error"], 1e-9)
            self.assertAlmostEqual(r["w_load_exact"], beam.centre_deflection(), places=15)
            self.assertLess(abs(r["w_load_th"] / r["w_load_exact"] - 1), 1e-4)
            rc, text = quiet(plot_floe_point_load.main, [folder])
            self.assertEqual(rc, 0, text)
            self.assertIn("PASS", text)
            self.assertTrue(os.path.isfile(os.path.join(folder, "floe_point_load.png")))

    def test_baseline_and_offset_load(self):
        folder = os.path.join(self.tmp, "loaded")
        base = os.path.join(self.tmp, "unloaded")
        self.make_run(folder, 0.0025, load_x=1.7, sink=0.002)
        self.make_run(base, 0.0025, sink=0.002, load=False)
        r = plot_floe_point_load.analyse(folder)
        self.assertGreater(r["profile_error"], 0.2)  # the sinkage is compared too
        r = plot_floe_point_load.analyse(folder, baseline=base)
        self.assertLess(r["profile_error"], 1e-9)
        self.assertAlmostEqual(r["load_x"], 1.7)

    def test_deflection_is_measured_from_the_risen_water_level(self):
        # In a finite tank the strip sinks with the water level rising 1.5 mm: absolute
        # displacement = Hetenyi's deflection relative to the level, minus the rise.
        folder = os.path.join(self.tmp, "tank")
        rise = 0.0015
        self.make_run(folder, 0.0025, sink=-rise)  # u_y = -(w - rise)
        t = np.linspace(0.0, 2.0, 201)
        syn.write_probes(folder, {"t": t, "eta_a": rise + 1e-4 * np.sin(40 * t),
                                  "eta_b": rise - 1e-4 * np.sin(40 * t)})
        r = plot_floe_point_load.analyse(folder)
        self.assertAlmostEqual(r["level_rise"], rise, delta=2e-6)
        self.assertLess(r["profile_error"], 1e-3)
        r = plot_floe_point_load.analyse(folder, level=False)
        self.assertGreater(r["profile_error"], 0.1)

    def test_missing_input(self):
        folder = os.path.join(self.tmp, "noload")
        self.make_run(folder, 0.0025, load=False)
        rc, text = quiet(plot_floe_point_load.main, [folder])
        self.assertEqual(rc, 2)
        self.assertIn("load.point", text)
        rc, text = quiet(plot_floe_point_load.main, [os.path.join(self.tmp, "nothing")])
        self.assertEqual(rc, 2)


class FlexureTest(TempDirTest):
    def make_run(self, folder, per_period=12, periods=6, a=0.01, with_probe=True):
        E, nu, rho_i, h = 5e8, 0.3, 500.0, 0.5
        wave = syn.wave_report(period=0.8, height=2 * a, depth=h)
        om, T = wave["omega"], wave["period"]
        x0, x1, y0, y1, dx = 3.0, 4.0, 0.495, 0.505, 0.005  # two layers: straddling rows
        init = syn.plate_particles(x0, y0, x1, y1, dx)
        plate = FloatingPlate.ice(1.0, 0.01, h, E, nu, rho_i, omega=om, N=40)
        xi = init[:, 0] - 3.5
        w = a * np.exp(0.7j) * plate.w(xi)
        wx = a * np.exp(0.7j) * plate.wx(xi, 1)
        ymid = 0.5 * (y0 + y1)
        rng = np.random.default_rng(3)
        times = np.arange(periods * per_period + 1) * T / per_period + 1.0
        for j, t in enumerate(times):
            e = np.exp(-1j * om * t)
            disp = np.zeros_like(init)
            # Kirchhoff kinematics: u_y = w(x, t) + mean sinkage; u_x = drift - (y - ymid) w_x
            disp[:, 1] = (w * e).real - 0.001
            disp[:, 0] = 0.01 * t - (init[:, 1] - ymid) * (wx * e).real
            syn.write_snapshot(folder, j, t, init, disp, order=rng.permutation(len(init)) if j % 3 else None)
        case = {"case.mode": "coupled", "solid.E": "500e6", "solid.nu": "0.3", "solid.rho0": "500",
                "solid.plate": f"{x0} {y0} {x1} {y1}", "solid.dx": "0.005"}
        syn.write_run(folder, case, wave)
        if with_probe:
            cols = np.unique(np.round(xi, 9))
            _, _, _, f_th = plate.split_rigid_flexure(cols)
            tp = np.linspace(times[0], times[-1], 2001)
            fmid = a * np.interp(0.0, cols, np.abs(f_th))
            syn.write_probes(folder, {"t": tp, "flexure_mid": fmid * np.cos(om * tp)})
        return plate, a

    def test_amplitudes_and_flexure_as_constructed(self):
        folder = os.path.join(self.tmp, "flex")
        plate, a = self.make_run(folder)
        r = plot_floe_flexure.analyse(folder, 5)
        self.assertEqual(r["snapshots"], 61)
        self.assertLess(r["motion_error"], 1e-9)
        self.assertAlmostEqual(r["max_ratio"], 1.0, places=9)
        # SPH flexure: minus the whole-body rigid fit; theory: minus the line over the mid row
        # (they differ by O(t^2/L^2))
        self.assertLess(r["mid_flex_error"], 1e-3)
        self.assertTrue(r["pass_motion"] and r["pass_flexure"])
        self.assertLess(abs(r["mid_flex_probe"] / r["mid_flex_th"] - 1), 1e-3)
        rc, text = quiet(plot_floe_flexure.main, [folder])
        self.assertEqual(rc, 0, text)
        for name in ("floe_flexure.png", "floe_flexure_errors.md", "floe_flexure_errors.csv",
                     "floe_flexure_errors_profile.csv"):
            self.assertTrue(os.path.isfile(os.path.join(folder, name)), name)

    def test_too_few_snapshots(self):
        folder = os.path.join(self.tmp, "sparse")
        self.make_run(folder, per_period=3, with_probe=False)
        rc, text = quiet(plot_floe_flexure.main, [folder])
        self.assertEqual(rc, 2)
        self.assertIn("at least 4 a period", text)


if __name__ == "__main__":
    unittest.main()
