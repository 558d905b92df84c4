/// End-to-end checks of `floesph run` in solid mode (case.mode = solid): bad material values
/// and an empty clamp give one line naming file:line and key, exit code 2 and no output; a tiny
/// plate runs and writes the tip probes.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using floe::test::expectInputError;
using floe::test::lineCount;
using floe::test::replace;
using floe::test::writeCase;
using Result = floe::test::RunResult;

namespace {
Result run(const std::string& args) {
    return floe::test::runFloesph(args);
}
} // namespace

namespace {

/// A tiny clamped plate: 0.1 m free + 0.02 m clamp, 4 layers of dx = 5 mm (96 particles),
/// started in its first mode, 5 ms of simulated time (about 150 steps).
std::string tinyPlate(const fs::path& out) {
    std::ostringstream s;
    s << "[case]\n"                       // line 1
         "mode = solid\n"                 // 2
         "dx = 0.005\n"                   // 3
         "t_end = 0.005\n"                // 4
         "[solid]\n"                      // 5
         "E = 2.0e6\n"                    // 6
         "nu = 0.3975\n"                  // 7
         "rho0 = 1000\n"                  // 8
         "plate = -0.02 -0.01 0.1 0.01\n" // 9
         "clamp = -0.02 -0.01 0 0.01\n"   // 10
         "[initial]\n"                    // 11
         "profile = gray_cantilever\n"    // 12
         "clamp_x = 0\n"                  // 13
         "length = 0.1\n"                 // 14
         "[probes]\n"                     // 15
         "probe = tip_dy tip_dy 0.1 0\n"  // 16
         "probe = tip_dx tip_dx 0.1 0\n"  // 17
         "[output]\n"
         "dir = "
      << out.string() << "\nsnapshot_interval = 0.0025\n";
    return s.str();
}

} // namespace

TEST(SolidCli, PoissonRatioOutOfRangeNamesLineAndKey) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyPlate(out);
    replace(text, "nu = 0.3975", "nu = 0.5");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out, {"case.ini:7", "solid.nu", "(-1, 0.5)"});
    expectInputError(run("run " + f.string() + " --solid.nu=-1.2"), out,
                     {"command line", "solid.nu"});
}

TEST(SolidCli, NonPositiveYoungsModulusNamesLineAndKey) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyPlate(out);
    replace(text, "E = 2.0e6", "E = 0");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out, {"case.ini:6", "solid.E", "positive"});
    expectInputError(run("run " + f.string() + " --solid.E=-1e6"), out,
                     {"command line", "solid.E", "positive"});
}

TEST(SolidCli, ClampHoldingNoParticleNamesLineAndKey) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyPlate(out);
    replace(text, "clamp = -0.02 -0.01 0 0.01", "clamp = -0.5 -0.01 -0.3 0.01");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out,
                     {"case.ini:10", "solid.clamp", "no solid particle"});
}

TEST(SolidCli, UnknownMomentumFormAndBadExponentNameTheKey) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyPlate(out));
    expectInputError(run("run " + f.string() + " --solid.momentum_form=eulerian"), out,
                     {"command line", "solid.momentum_form", "total_lagrangian z19"});
    expectInputError(run("run " + f.string() + " --solid.artificial_stress_exponent=2.5"), out,
                     {"command line", "solid.artificial_stress_exponent", "integer"});
    expectInputError(run("run " + f.string() + " --solid.artificial_stress_exponent=0"), out,
                     {"command line", "solid.artificial_stress_exponent", "[1, 16]"});
    expectInputError(run("run " + f.string() + " --solid.velocity_gradient=fd"), out,
                     {"command line", "solid.velocity_gradient", "sfdi kernel kernel_corrected"});
    expectInputError(run("run " + f.string() + " --solid.velocity_gradient=kernel"), out,
                     {"solid.velocity_gradient", "momentum_form = z19"});
    expectInputError(run("run " + f.string() + " --solid.law=svk"), out,
                     {"command line", "solid.law", "hooke_jaumann", "saint_venant_kirchhoff"});
    expectInputError(
        run("run " + f.string() + " --solid.law=saint_venant_kirchhoff --solid.momentum_form=z19"),
        out, {"solid.law", "total_lagrangian"});
}

TEST(SolidCli, TinyPlateRunsAndWritesTipProbes) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyPlate(out));
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream probes(out / "probes.csv");
    ASSERT_TRUE(probes) << r.output;
    std::string header, line, last;
    std::getline(probes, header);
    EXPECT_EQ(header, "t,tip_dy,tip_dx");
    std::size_t rows = 0;
    while (std::getline(probes, line))
        if (!line.empty()) {
            last = line;
            ++rows;
        }
    EXPECT_GT(rows, 10u);
    // the plate starts moving up: after 5 ms the tip has risen
    std::istringstream cols(last);
    std::string t, dy;
    std::getline(cols, t, ',');
    std::getline(cols, dy, ',');
    EXPECT_GT(std::stod(dy), 0.0) << last;
    std::ifstream report(out / "run.json");
    std::stringstream json;
    json << report.rdbuf();
    EXPECT_NE(json.str().find("\"solid_particles\": 96"), std::string::npos) << json.str();
    EXPECT_NE(json.str().find("\"status\": \"completed\""), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "snap_000000.h5"));
}

namespace {
/// The number after `"key": ` in a run.json text (NaN when the key is absent).
double jsonNumber(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\": ");
    return at == std::string::npos ? std::nan("") : std::stod(json.substr(at + key.size() + 4));
}
/// jsonNumber of the run.json in the output folder `out`.
double reportNumber(const fs::path& out, const std::string& key) {
    std::ifstream report(out / "run.json");
    std::stringstream json;
    json << report.rdbuf();
    return jsonNumber(json.str(), key);
}
} // namespace

TEST(SolidCli, StepFactorSetsTheSolidTimeStep) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyPlate(out);
    replace(text, "t_end = 0.005", "t_end = 0.0002");
    const auto f = writeCase(tmp.path(), text);
    auto timeStep = [&](const std::string& extra) {
        const Result r = run("run " + f.string() + " --no-progress --no-plots" + extra);
        EXPECT_EQ(r.code, 0) << r.output;
        return reportNumber(out, "time_step");
    };
    const double dflt = timeStep(""), half = timeStep(" --solid.cfl=0.15");
    ASSERT_TRUE(dflt > 0.0) << dflt;
    // Z19 (20): dt_s = C_s h_s / c_s, default C_s = 0.3
    EXPECT_NEAR(half / dflt, 0.5, 1e-12);
    const fs::path bad = tmp.path() / "bad";
    const std::string badOut = " --output.dir=" + bad.string();
    expectInputError(run("run " + f.string() + badOut + " --solid.cfl=0"), bad,
                     {"command line", "solid.cfl", "(0, 1]"});
    expectInputError(run("run " + f.string() + badOut + " --solid.cfl=1.5"), bad, {"solid.cfl"});
}

TEST(SolidCli, NeighbourSkinOutOfRangeIsBadInput) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyPlate(out));
    expectInputError(run("run " + f.string() + " --solid.neighbour_skin=-0.1"), out,
                     {"command line", "solid.neighbour_skin", "[0, 1]"});
    expectInputError(run("run " + f.string() + " --solid.neighbour_skin=2"), out,
                     {"solid.neighbour_skin"});
}

TEST(SolidCli, SpacingFarBelowThePlateIsBadInput) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyPlate(out));
    expectInputError(run("run " + f.string() + " --solid.dx=1e-9"), out,
                     {"case.ini:9", "solid.plate", "solid.dx", "particle sites"});
}

TEST(SolidCli, FluidKeyInSolidCaseIsRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyPlate(out);
    replace(text, "[solid]\n", "[fluid]\nrho0 = 1000\n[solid]\n");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out, {"case.ini:6", "fluid.rho0", "solid mode"});
}

TEST(SolidCli, ReferenceSeriesOfACoupledCaseAreRejectedInSolidMode) {
    // The Er_d of reference.series is a coupled run's (the tip series the coupling records): in
    // a solid case the lines would be ignored, so they are reported instead.
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyPlate(out);
    replace(text, "[output]\n", "[reference]\nseries = exp tip_dx ref.txt\n[output]\n");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out,
                     {"case.ini:19", "reference.series", "solid mode"});
}

TEST(SolidCli, BlowUpStopsWithExitOneAndKeepsSnapshots) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    // 10^4 g on a clamped 2 MPa plate tears it within a few steps: the density watchdog fires.
    std::string text = tinyPlate(out);
    replace(text, "rho0 = 1000\n", "rho0 = 1000\ngravity = 0 -1e5\n");
    replace(text, "t_end = 0.005", "t_end = 0.05");
    replace(text, "snapshot_interval = 0.0025", "snapshot_interval = 0.001");
    const auto f = writeCase(tmp.path(), text);
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("density"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(out / "snap_000000.h5"));
    EXPECT_TRUE(fs::exists(out / "probes.csv"));
    std::ifstream report(out / "run.json");
    std::stringstream json;
    json << report.rdbuf();
    EXPECT_NE(json.str().find("\"status\": \"failed: "), std::string::npos) << json.str();
}

TEST(SolidCli, SolidPairsTakesItsTwoChoicesAndNeedsTheTotalLagrangianForm) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyPlate(out));
    auto listBuilds = [&](const std::string& extra) {
        const Result r = run("run " + f.string() + " --no-progress --no-plots" + extra);
        EXPECT_EQ(r.code, 0) << r.output;
        return reportNumber(out, "solid_list_builds");
    };
    // run.json counts the current-configuration list builds: one per step by default, none
    // with the reference pairs
    EXPECT_GT(listBuilds(""), 10.0);
    EXPECT_EQ(listBuilds(" --solid.pairs=reference"), 0.0);
    const fs::path bad = tmp.path() / "bad";
    const std::string badOut = " --output.dir=" + bad.string();
    expectInputError(run("run " + f.string() + badOut + " --solid.pairs=both"), bad,
                     {"command line", "solid.pairs", "current reference"});
    expectInputError(
        run("run " + f.string() + badOut + " --solid.pairs=reference --solid.momentum_form=z19"),
        bad, {"solid.pairs", "total_lagrangian"});
}

TEST(SolidCli, SolidThreadsChoosesThePolicyAndRefusesOthers) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyPlate(out));
    // 2400 particles (above the 512 where a team may run) for 0.5 ms on two threads
    auto teamSteps = [&](const std::string& choice) {
        const Result r = run("run " + f.string() +
                             " --no-progress --no-plots --threads 2 --case.dx=0.001 "
                             "--case.t_end=0.0005 --solid.threads=" +
                             choice);
        EXPECT_EQ(r.code, 0) << r.output;
        return reportNumber(out, "solid_team_steps");
    };
    EXPECT_EQ(teamSteps("one"), 0.0);
    EXPECT_GT(teamSteps("team"), 10.0);
    EXPECT_GE(teamSteps("adaptive"), 0.0);
    const fs::path bad = tmp.path() / "bad";
    expectInputError(
        run("run " + f.string() + " --output.dir=" + bad.string() + " --solid.threads=four"), bad,
        {"command line", "solid.threads", "adaptive team one"});
}
