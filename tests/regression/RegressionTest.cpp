/// Reduced-resolution runs of the fluid and solid cases, checked against their references with the
/// tolerances stated in docs/VALIDATION.md.

#include "TempDir.hpp"
#include "fluid/waves/WaveAnalysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = FLOESPH_SOURCE_DIR;

struct Series {
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;
    std::size_t column(const std::string& n) const {
        for (std::size_t k = 0; k < names.size(); ++k)
            if (names[k] == n) return k;
        ADD_FAILURE() << "no column " << n;
        return 0;
    }
};

Series readCsv(const fs::path& file) {
    Series s;
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::stringstream header(line);
    for (std::string n; std::getline(header, n, ',');)
        s.names.push_back(n);
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::vector<double> v;
        for (std::string x; std::getline(row, x, ',');)
            v.push_back(std::strtod(x.c_str(), nullptr));
        s.rows.push_back(v);
    }
    return s;
}

/// Run cases/CASE/case.ini with `overrides` into the new folder DIR/NAME and return that folder.
/// DIR is the test's own floe::test::TempDir (unique, removed when the test ends), so regression
/// tests run in parallel, or from two checkouts at once, never read each other's probes.
fs::path runCase(const floe::test::TempDir& dir, const std::string& caseName,
                 const std::string& overrides, const std::string& name = "out") {
    const fs::path out = dir.path() / name;
    const std::string cmd = std::string(FLOESPH_EXE) + " run " +
                            (kSource / "cases" / caseName / "case.ini").string() + " " + overrides +
                            " --output.dir=" + out.string() + " --no-plots --no-progress";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return out;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    for (std::size_t k = 1; k < x.size(); ++k)
        if (x[k] >= at) return y[k - 1] + (y[k] - y[k - 1]) * (at - x[k - 1]) / (x[k] - x[k - 1]);
    return NAN;
}

/// rms of y minus its centred running mean over `window` samples, over the samples whose whole
/// window lies inside the record (post/load_noise.py's measure, one probe line per step).
double loadNoise(const std::vector<double>& y, std::size_t window) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = window; k + window < y.size(); ++k) {
        double mean = 0.0;
        const std::size_t a = k - window / 2;
        for (std::size_t m = a; m < a + window; ++m)
            mean += y[m];
        mean /= static_cast<double>(window);
        sum += (y[k] - mean) * (y[k] - mean);
        ++count;
    }
    return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : NAN;
}

} // namespace

TEST(Regression, DamBreakFrontDoesNotDependOnTheFluidStepFactorBelowItsLimit) {
    // dx = a/20: the front at every probe time with C_f = 0.6 (three times Z19's 0.2, 0.4 of
    // the limit 1.4-1.6) within 0.5 % of the run at 0.2 (measured 0.18 %; at 1.0, 1.2 %).
    const floe::test::TempDir tmp("regression_dam_break_cfl");
    const std::string dx = "--case.dx=" + std::to_string(0.05715 / 20);
    const Series a = readCsv(runCase(tmp, "dam_break", dx, "cfl_0.2") / "probes.csv");
    const Series b =
        readCsv(runCase(tmp, "dam_break", dx + " --fluid.cfl=0.6", "cfl_0.6") / "probes.csv");
    ASSERT_GT(a.rows.size(), 100u);
    ASSERT_GT(b.rows.size(), 100u);
    // The probes are sampled at the first step past each probe time, so the two runs' times
    // differ by up to a step: the C_f = 0.6 front is interpolated to the other run's times.
    std::vector<double> tb, zb;
    for (const auto& r : b.rows) {
        tb.push_back(r[0]);
        zb.push_back(r[b.column("front_x")]);
    }
    const std::size_t c = a.column("front_x");
    double worst = 0.0;
    std::size_t compared = 0;
    for (const auto& r : a.rows) {
        const double z = interpolate(tb, zb, r[0]);
        if (!std::isfinite(z) || r[0] < tb.front()) continue;
        worst = std::max(worst, std::abs(z - r[c]) / r[c]);
        ++compared;
    }
    EXPECT_GT(compared, a.rows.size() - 3);
    EXPECT_LT(worst, 0.005);
}

TEST(Regression, HydrostaticTankAtRestAfterTwoSeconds) {
    // dx = 0.02 m (1250 particles): p_bottom within 2 % of ρ0 g d, max speed below 1 % of √(gd).
    const floe::test::TempDir tmp("regression_hydrostatic_tank");
    const fs::path out = runCase(tmp, "hydrostatic_tank", "--case.dx=0.02");
    const Series s = readCsv(out / "probes.csv");
    ASSERT_FALSE(s.rows.empty());
    const auto& last = s.rows.back();
    EXPECT_NEAR(last[0], 2.0, 1e-9);
    const double rhoGd = 1000.0 * 9.81 * 0.5;
    EXPECT_NEAR(last[s.column("p_bottom")], rhoGd, 0.02 * rhoGd);
    EXPECT_LT(last[s.column("max_speed")], 0.01 * std::sqrt(9.81 * 0.5));
}

TEST(Regression, DamBreakFrontAgainstMartinMoyce) {
    // dx = a/20. The front's late-time speed must be the inviscid (Ritter) one: dZ/dT = 2 in
    // these units, within 10 %. Its position leads the experiment; the largest relative lead at
    // T ≥ 1 is asserted below the 20 % measured at this resolution (docs/VALIDATION.md explains
    // why the 8 % is not met).
    const double a = 0.05715, g = 9.81;
    const floe::test::TempDir tmp("regression_dam_break");
    const fs::path out = runCase(tmp, "dam_break", "--case.dx=" + std::to_string(a / 20));
    const Series s = readCsv(out / "probes.csv");
    std::vector<double> T, Z;
    const std::size_t c = s.column("front_x");
    for (const auto& r : s.rows) {
        T.push_back(r[0] * std::sqrt(2 * g / a));
        Z.push_back(r[c] / a);
    }
    std::ifstream ref(kSource / "cases/dam_break/reference/martin_moyce1952_a2.25in.txt");
    std::vector<double> Tr, Zr;
    for (std::string line; std::getline(ref, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream l(line);
        double t, z;
        l >> t >> z;
        Tr.push_back(t);
        Zr.push_back(z);
    }
    ASSERT_GT(Tr.size(), 10u);
    double worst = 0.0;
    for (std::size_t k = 0; k < Tr.size(); ++k) {
        if (Tr[k] < 1.0) continue;
        const double z = interpolate(T, Z, Tr[k]);
        ASSERT_TRUE(std::isfinite(z)) << "run too short for T = " << Tr[k];
        worst = std::max(worst, std::abs(z - Zr[k]) / Zr[k]);
    }
    EXPECT_LT(worst, 0.20);
    const double slopeSim = (interpolate(T, Z, 8.031) - interpolate(T, Z, 5.091)) / (8.031 - 5.091);
    const double ritter = 2.0; // front speed 2√(g·2a), divided by a·√(2g/a)
    EXPECT_NEAR(slopeSim, ritter, 0.10 * ritter);
}

namespace {

/// Mean spacing of the zero crossings of y(t) (linearly interpolated), the up- and the
/// down-crossings each averaged and the two averaged, as post/plot_solid_tip.py does. NaN with
/// fewer than two crossings of either sign.
double zeroCrossingPeriod(const std::vector<double>& t, const std::vector<double>& y) {
    double sum = 0.0;
    int used = 0;
    for (const double sign : {1.0, -1.0}) {
        std::vector<double> c;
        for (std::size_t k = 1; k < t.size(); ++k) {
            const double a = sign * y[k - 1], b = sign * y[k];
            if (a < 0.0 && b >= 0.0) c.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
        }
        if (c.size() >= 2) {
            sum += (c.back() - c.front()) / static_cast<double>(c.size() - 1);
            ++used;
        }
    }
    return used > 0 ? sum / used : NAN;
}

} // namespace

TEST(Regression, OscillatingPlateFourLayersPeriodAndEnergy) {
    // The Gray et al. (2001) plate at 4 particles through the thickness (dx = H/4 = 5 mm, 208
    // particles), V_f = 0.01, 1.5 s (5 numerical periods). Plate theory: T = 0.2540 s. At this
    // resolution the total-Lagrangian SFDI solid is too soft, T/T_theory = 1.174 (a discretisation
    // error of order (h/H)^1.5 that converges with refinement, docs/VALIDATION.md); the test
    // asserts that known band, [1.14, 1.21], so that both a softer and an unexplained stiffer
    // plate fail. Energy (kinetic + elastic, the `energy` probe) must drift by less than 2 %.
    const floe::test::TempDir tmp("regression_oscillating_plate");
    const fs::path out = runCase(tmp, "oscillating_plate", "--case.dx=0.005 --case.t_end=1.5");
    const Series s = readCsv(out / "probes.csv");
    ASSERT_GT(s.rows.size(), 100u);
    std::vector<double> t, y, e;
    const std::size_t cy = s.column("tip_dy"), ce = s.column("energy");
    for (const auto& r : s.rows) {
        t.push_back(r[0]);
        y.push_back(r[cy]);
        e.push_back(r[ce]);
    }
    EXPECT_NEAR(t.back(), 1.5, 1e-9);
    // ω² = E' H² k⁴ / (12 ρ), E' = E / (1 − ν²), k = 1.875104 / L (plane strain).
    const double E = 2.0e6, nu = 0.3975, rho = 1000.0, H = 0.02, L = 0.2, kL = 1.875104;
    const double k = kL / L;
    const double omega = std::sqrt(E / (1 - nu * nu) * H * H * std::pow(k, 4) / (12 * rho));
    const double tTheory = 2 * std::numbers::pi / omega;
    const double ratio = zeroCrossingPeriod(t, y) / tTheory;
    EXPECT_GT(ratio, 1.14);
    EXPECT_LT(ratio, 1.21);
    ASSERT_GT(e.front(), 0.0);
    EXPECT_LT(std::abs(e.back() / e.front() - 1.0), 0.02);
}

TEST(Regression, OscillatingPlateReferencePairsKeepThePeriodAndEnergy) {
    // The 4-layer plate of the test above, with and without solid.pairs = reference (the
    // viscosity over the reference pairs, ρ from J, no current list): the period and the
    // energy drift must be those of the default lists (at 8 layers they agree to 5 digits,
    // docs/VALIDATION.md), and no list is built.
    const floe::test::TempDir tmp("regression_plate_reference_pairs");
    auto periodAndDrift = [&](const std::string& extra, const std::string& name) {
        const fs::path out =
            runCase(tmp, "oscillating_plate", "--case.dx=0.005 --case.t_end=1.5" + extra, name);
        const Series s = readCsv(out / "probes.csv");
        std::vector<double> t, y;
        for (const auto& r : s.rows) {
            t.push_back(r[0]);
            y.push_back(r[s.column("tip_dy")]);
        }
        const std::size_t ce = s.column("energy");
        std::stringstream json;
        json << std::ifstream(out / "run.json").rdbuf();
        const std::string text = json.str();
        const bool noList = text.find("\"solid_list_builds\": 0") != std::string::npos;
        return std::tuple{zeroCrossingPeriod(t, y), s.rows.back()[ce] / s.rows.front()[ce] - 1.0,
                          noList};
    };
    const auto [tCurrent, dCurrent, listCurrent] = periodAndDrift("", "current");
    const auto [tReference, dReference, listReference] =
        periodAndDrift(" --solid.pairs=reference", "reference");
    EXPECT_FALSE(listCurrent);
    EXPECT_TRUE(listReference);
    // Measured 2026-12-21: the same period to 5 digits (0.29825 s), drifts −0.60268 % and
    // −0.60270 %. The viscosity is the whole drift: leaving it out would move it by 6e-3.
    EXPECT_NEAR(tReference / tCurrent, 1.0, 5e-4);
    EXPECT_NEAR(dReference, dCurrent, 5e-4);
}

TEST(Regression, ElasticGateOpensLikeTheExperimentAtFirst) {
    // The default elastic gate (zhang2019, dx = 2.5 mm) to 0.085 s: while the gate opens its
    // tip follows the experiment (docs/VALIDATION.md: +1.5 % in dx and −8 % in dy at the
    // 0.083 s sample); later the simulated gate, like Yang et al.'s SPH–FEM at E = 12 MPa,
    // opens less than the experiment, which is not asserted here. The interface conserves
    // momentum to round-off (run.json).
    const floe::test::TempDir tmp("regression_elastic_gate");
    const fs::path out = runCase(tmp, "elastic_gate", "--case.t_end=0.085");
    const Series s = readCsv(out / "probes.csv");
    std::vector<double> t, dx, dy;
    for (const auto& r : s.rows) {
        t.push_back(r[0]);
        dx.push_back(r[s.column("tip_dx")]);
        dy.push_back(r[s.column("tip_dy")]);
    }
    // experiment (first value subtracted): dx 0.03415 m at 0.08353 s, dy 0.009915 m at 0.08280 s
    EXPECT_NEAR(interpolate(t, dx, 0.083529), 0.034153, 0.10 * 0.034153);
    EXPECT_NEAR(interpolate(t, dy, 0.082799), 0.009915, 0.20 * 0.009915);
    std::stringstream json;
    json << std::ifstream(out / "run.json").rdbuf();
    EXPECT_NE(json.str().find("\"momentum_imbalance_relative\": 0"), std::string::npos);
}

TEST(Regression, InterfaceSpringsLetTheGateTakeThreeTimesTheFluidStep) {
    // The gate (5.5 kg/m²) at fluid.cfl = 0.6 is past the staggered coupling's added-mass limit
    // (ω_c Δt 0.50; docs/PERFORMANCE.md): its interface load rings at 46× the noise of the
    // case's 0.2. With coupling.interface_stiffness = 20 it stays within 3× that noise and the
    // tip within 3 % of the 0.2 run's, in a third of the fluid steps.
    const floe::test::TempDir tmp("regression_interface_springs");
    const std::string common = "--case.t_end=0.04 --probes.interval=1e-6 --threads 1 ";
    struct Run {
        double noise, tip;
        std::size_t steps;
    };
    auto run = [&](const std::string& name, const std::string& options) {
        const fs::path out = runCase(tmp, "elastic_gate", common + options, name);
        const Series s = readCsv(out / "probes.csv");
        std::vector<double> t, load;
        for (const auto& r : s.rows) {
            t.push_back(r[0]);
            load.push_back(r[s.column("load_x")]);
        }
        // A 2 ms window, in samples (one line per step).
        const std::size_t w = std::max<std::size_t>(
            3, static_cast<std::size_t>(std::lround(
                   0.002 / ((t.back() - t.front()) / static_cast<double>(t.size() - 1)))));
        return Run{loadNoise(load, w), s.rows.back()[s.column("tip_dx")], s.rows.size()};
    };
    const Run base = run("cfl02", "--fluid.cfl=0.2");
    const Run bare = run("cfl06", "--fluid.cfl=0.6");
    const Run sprung = run("cfl06_springs", "--fluid.cfl=0.6 --coupling.interface_stiffness=20");
    EXPECT_GT(bare.noise, 10.0 * base.noise) << "the limit this test is about";
    EXPECT_LT(sprung.noise, 3.0 * base.noise) << base.noise;
    EXPECT_NEAR(sprung.tip, base.tip, 0.03 * base.tip);
    EXPECT_LT(static_cast<double>(sprung.steps), 0.4 * static_cast<double>(base.steps));
}

TEST(Regression, EverySchemeRunsTheThinGatesFirstFortyMilliseconds) {
    // The gate (5 mm) is thinner than 2h_f = 7.5 mm at the default resolution. With one
    // pressure per dummy he2017 failed at 7.7 ms (the dry face's dummies took the wet side's
    // pressure and pushed the gate into the water); the case's two-sided dummies let every
    // scheme through the opening (the full 0.4 s is the main job, docs/VALIDATION.md).
    const floe::test::TempDir tmp("regression_elastic_gate_schemes");
    for (const char* scheme : {"zhang2019", "antoci2007", "amini2011", "paredes2013", "he2017"}) {
        SCOPED_TRACE(scheme);
        const fs::path out =
            runCase(tmp, "elastic_gate",
                    std::string("--case.t_end=0.04 --coupling.scheme=") + scheme, scheme);
        std::stringstream json;
        json << std::ifstream(out / "run.json").rdbuf();
        EXPECT_NE(json.str().find("\"status\": \"completed\""), std::string::npos);
        const Series s = readCsv(out / "probes.csv");
        ASSERT_FALSE(s.rows.empty());
        EXPECT_GT(s.rows.back()[s.column("tip_dx")], 0.0) << "the gate opens downstream";
    }
}

TEST(Regression, WaveTankCoarseWaveReachesSevenMetres) {
    // The wave tank at dx = 0.0625 (8 rows in the depth) with κ = 2 (the case's κ = 2.5 makes a
    // slow wave this coarse, as the case file says), to 12 s: the wave front
    // passes 7 m at ~6.4 s (+ 2.4 s of ramp), so the last two periods at 7 m are steady. At
    // this resolution the 7 m amplitude is 22.1 % low over 9.6–12 s, phase 4.7 % of a period
    // (26.4 % and 5.9 % in the 20 s run, docs/WAVE_TANK_VALIDATION.md §3, "α = 0"): the check
    // is that it stays within 30 % of second-order Stokes' a1 = H/2 and that the crest passes
    // at the right time to within 10 % of a period. 33 s on one thread.
    const floe::test::TempDir tmp("regression_wave_tank");
    const fs::path out =
        runCase(tmp, "wave_tank",
                "--case.dx=0.0625 --case.kappa=2 --case.t_end=12 --geometry.tank=\"-0.375 0 20 "
                "1.25\" --threads 1");
    const Series s = readCsv(out / "probes.csv");
    ASSERT_GT(s.rows.size(), 1000u);
    std::vector<double> t, eta;
    for (const auto& r : s.rows) {
        t.push_back(r[0]);
        eta.push_back(r[s.column("eta_7m")]);
    }
    const floe::DftWindow window{1.0 / 1.2, 2, std::nullopt, 120};
    const floe::HarmonicEstimate sim = floe::dftHarmonic(t, eta, window);
    const floe::StokesWave2 stokes(0.12, 1.2, 0.5, 0.0, 0.0, 9.81); // the case's g
    const floe::HarmonicEstimate ref = floe::stokesReferenceHarmonic(stokes, 7.0, t, window);
    EXPECT_NEAR(sim.amplitude, 0.06, 0.30 * 0.06);
    EXPECT_LT(std::abs(floe::wrapPhase(sim.phase - ref.phase)) / (2 * std::numbers::pi), 0.10);
}

TEST(Regression, FloatingFloeSettlesAtItsArchimedesDraft) {
    // cases/floating_floe at dx = 0.02 (3750 water particles) with the floe 4 particles thick,
    // to 2 s: over the last 0.5 s the water carries the floe's weight (interface load within
    // 1 % of 0.30 × 0.05 × 890 × 9.81 N/m) and the draft, the mean gauge level less the floe's
    // bottom, is (ρ_i/ρ_w) t within 2 % of t (measured at this resolution to 1.9 s: −0.27 % of
    // t, load −0.08 %; the case's own resolution: −0.14 %, docs/VALIDATION.md).
    const floe::test::TempDir tmp("regression_floating_floe");
    const fs::path out = runCase(tmp, "floating_floe",
                                 "--case.dx=0.02 --solid.dx=0.0125 --case.t_end=2 --threads 1");
    const Series s = readCsv(out / "probes.csv");
    ASSERT_GT(s.rows.size(), 300u);
    std::vector<std::size_t> gauges;
    for (std::size_t k = 0; k < s.names.size(); ++k)
        if (s.names[k].rfind("eta_", 0) == 0) gauges.push_back(k);
    ASSERT_EQ(gauges.size(), 6u);
    double load = 0.0, draft = 0.0;
    int n = 0;
    for (const auto& r : s.rows) {
        if (r[0] < 1.5) continue;
        double level = 0.0;
        for (std::size_t k : gauges)
            level += r[k] / static_cast<double>(gauges.size());
        load += r[s.column("load_y")];
        draft += 0.5 + level - (0.46 + r[s.column("heave")]);
        ++n;
    }
    ASSERT_GT(n, 50);
    const double weight = 0.30 * 0.05 * 890.0 * 9.81;
    EXPECT_NEAR(load / n, weight, 0.01 * weight);
    EXPECT_NEAR(draft / n, 0.89 * 0.05, 0.02 * 0.05);
}
