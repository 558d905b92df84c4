/// End-to-end checks of the floe inputs of `floesph run`: the water a floe covers is left
/// out, mooring and load keys are checked (exit 2, the culprit named, nothing written), the
/// floe probes and mooring columns are written, a floe that leaves the tank ends the run with
/// exit 1 naming the body and the time, and in solid mode a mooring line holds a hanging plate
/// with the spring's force law.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using floe::test::expectInputError;
using floe::test::replace;
using floe::test::writeCase;
using Result = floe::test::RunResult;

namespace {

Result run(const std::string& args) {
    return floe::test::runFloesph(args);
}

/// A floe 0.1 m × 0.03 m (ρ = 500) placed in still water 0.1 m deep, in a tank 0.4 m long; the
/// fluid block is the whole tank's water, so the floe's rectangle has to be carved out of it.
std::string tinyFloe(const fs::path& out) {
    std::ostringstream s;
    s << "[case]\n"                               // 1
         "mode = coupled\n"                       // 2
         "dx = 0.01\n"                            // 3
         "t_end = 0.004\n"                        // 4
         "kappa = 1.5\n"                          // 5
         "[fluid]\n"                              // 6
         "u_max = 1.0\n"                          // 7
         "[geometry]\n"                           // 8
         "tank = 0 0 0.4 0.2\n"                   // 9
         "fluid_block = 0 0 0.4 0.1\n"            // 10
         "[solid]\n"                              // 11
         "rho0 = 500\n"                           // 12
         "E = 1e6\n"                              // 13
         "nu = 0.3\n"                             // 14
         "dx = 0.005\n"                           // 15
         "plate = 0.15 0.08 0.25 0.11\n"          // 16
         "[mooring]\n"                            // 17
         "line = 0.1525 0.0825 0.0 0.0 100 0.5\n" // 18
         "[load]\n"                               // 19
         "point = 0.2 0.11 0 -1 0.002\n"          // 20
         "[probes]\n"                             // 21
         "probe = surge surge\n"                  // 22
         "probe = heave heave\n"                  // 23
         "probe = pitch pitch\n"                  // 24
         "probe = flexure_mid flexure 0.2\n"      // 25
         "probe = tension mooring_tension 1\n"    // 26
         "interval = 0.001\n"                     // 27
         "[output]\n"                             // 28
         "dir = "
      << out.string() << "\nsnapshot_interval = 0.002\n";
    return s.str();
}

std::string slurp(const fs::path& f) {
    std::stringstream s;
    s << std::ifstream(f).rdbuf();
    return s.str();
}

/// probes.csv as column name → values.
std::map<std::string, std::vector<double>> readProbes(const fs::path& f) {
    std::ifstream in(f);
    std::string header, line;
    std::getline(in, header);
    std::vector<std::string> names;
    std::istringstream h(header);
    for (std::string c; std::getline(h, c, ',');)
        names.push_back(c);
    std::map<std::string, std::vector<double>> out;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::istringstream cols(line);
        std::size_t k = 0;
        for (std::string c; std::getline(cols, c, ',') && k < names.size(); ++k)
            out[names[k]].push_back(std::stod(c));
    }
    return out;
}

} // namespace

TEST(FloeCli, TheWaterUnderAFloeIsLeftOutAndTheFloeProbesAreWritten) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyFloe(out));
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    // 40 × 10 fluid particles; the floe covers columns x = 0.155 … 0.245 of rows y = 0.085,
    // 0.095 (the water half a spacing off the rectangle stays): 20 left out.
    const std::string json = slurp(out / "run.json");
    EXPECT_NE(json.find("\"fluid_particles\": 380"), std::string::npos) << json;
    EXPECT_NE(json.find("\"fluid_particles_left_out_under_solids\": 20"), std::string::npos);
    EXPECT_NE(json.find("\"bodies\": 1"), std::string::npos);
    auto p = readProbes(out / "probes.csv");
    for (const char* name : {"surge", "heave", "pitch", "flexure_mid", "tension", "anchor_1_fx",
                             "anchor_1_fy", "W_external"})
        EXPECT_EQ(p[name].size(), p["t"].size()) << name;
    // The floe (ρ = 500, 0.03 m thick) starts 0.02 m deep, deeper than its draft 0.015 m: it
    // rises, and the line (0.18 m long, rest length 0.5 m) stays slack.
    EXPECT_GT(p["heave"].back(), 0.0);
    EXPECT_EQ(p["tension"].back(), 0.0);
    EXPECT_EQ(p["anchor_1_fx"].back(), 0.0);
}

TEST(FloeCli, BadMooringAndLoadKeysAreRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyFloe(out));
    const std::string base = "run " + f.string() + " --no-progress ";
    expectInputError(run(base + "--mooring.line='0.1525 0.0825 0 0 -5'"), out,
                     {"command line", "mooring.line", "stiffness"});
    expectInputError(run(base + "--mooring.line='0.5 0.5 0 0 5'"), out,
                     {"mooring.line", "attachment point", "not on the solid"});
    expectInputError(run(base + "--mooring.line='0.1525 0.0825 0.5 0 5'"), out,
                     {"mooring.line", "anchor", "outside the tank"});
    expectInputError(run(base + "--mooring.line='0.1525 0.0825 0 0'"), out,
                     {"mooring.line", "XA YA XB YB STIFFNESS"});
    expectInputError(run(base + "--mooring.line='0.1525 0.0825 0 0 5 -1'"), out,
                     {"mooring.line", "rest length"});
    expectInputError(run(base + "--load.point='0.2 0.3 0 -1'"), out,
                     {"load.point", "not on the solid"});
    expectInputError(run(base + "--load.point='0.2 0.11 0 nan'"), out,
                     {"load.point", "not a number"});
    expectInputError(run(base + "--load.point='0.2 0.11 0'"), out,
                     {"load.point", "X Y FX FY [RAMP_TIME]"});
    expectInputError(run(base + "--load.point='0.2 0.11 0 -1 -2'"), out,
                     {"load.point", "ramp time"});
    expectInputError(run(base + "--probes.probe='t2 mooring_tension 2'"), out,
                     {"probes.probe", "mooring_tension", "1 to 1"});
    expectInputError(run(base + "--probes.probe='fx flexure 0.5'"), out,
                     {"probes.probe", "fx", "not within one spacing"});
}

TEST(FloeCli, FloesOutsideTheTankOrTooCloseAreRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string outside = tinyFloe(out);
    replace(outside, "plate = 0.15 0.08 0.25 0.11", "plate = 0.35 0.08 0.45 0.11");
    expectInputError(run("run " + writeCase(tmp.path(), outside).string()), out,
                     {"case.ini:16", "solid.plate"});
    // (an override of a repeatable key replaces all its values: both plates are given)
    const std::string base = "run " + writeCase(tmp.path(), tinyFloe(out)).string() +
                             " --solid.plate='0.15 0.08 0.25 0.11' ";
    // 0.005 m apart: closer than the solid kernel's reach, not touching
    expectInputError(run(base + "--solid.plate='0.255 0.08 0.3 0.11'"), out,
                     {"command line", "solid.plate", "reach"});
    expectInputError(run(base + "--solid.plate='0.2 0.09 0.3 0.11'"), out,
                     {"solid.plate", "overlaps an earlier plate"});
    expectInputError(run(base + "--solid.plate='0.3 -0.01 0.35 0.03'"), out,
                     {"solid.plate", "overlaps the wall"});
}

TEST(FloeCli, TwoFloesAreTwoBodiesAndTouchingPlatesAreOne) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyFloe(out));
    const std::string base =
        "run " + f.string() + " --no-progress --no-plots --solid.plate='0.15 0.08 0.25 0.11' ";
    Result r = run(base + "--solid.plate='0.3 0.08 0.35 0.11' --probes.probe='h2 heave 0.32 0.1'");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(slurp(out / "run.json").find("\"bodies\": 2"), std::string::npos);
    r = run(base + "--solid.plate='0.25 0.08 0.3 0.11' --coupling.two_sided_dummies=false");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(slurp(out / "run.json").find("\"bodies\": 1"), std::string::npos);
}

TEST(FloeCli, AFloeThatLeavesTheTankEndsTheRunNamingTheBodyAndTheTime) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyFloe(out);
    // in the air above the water, under a sideways "gravity" that carries it out in ~20 ms
    replace(text, "plate = 0.15 0.08 0.25 0.11", "plate = 0.15 0.15 0.25 0.18\ngravity = 2000 0");
    replace(text, "line = 0.1525 0.0825 0.0 0.0 100 0.5\n", "");
    replace(text, "point = 0.2 0.11 0 -1 0.002\n", "");
    replace(text, "probe = flexure_mid flexure 0.2\n", "");
    replace(text, "probe = tension mooring_tension 1\n", "");
    replace(text, "t_end = 0.004", "t_end = 0.05");
    const auto f = writeCase(tmp.path(), text);
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("body_1 left the tank at t = "), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(out / "probes.csv"));
    EXPECT_NE(slurp(out / "run.json").find("\"status\": \"failed: body_1 left the tank"),
              std::string::npos);
}

// Solid mode: a plate hanging from a slack line released at its rest length swings between
// slack and twice its weight (an undamped spring–mass), so the largest tension is 2 m g.
TEST(FloeCli, AMooringLineHoldsAHangingPlateInSolidMode) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::ostringstream s;
    s << "[case]\nmode = solid\ndx = 0.005\nt_end = 0.4\n"
         "[solid]\nrho0 = 1000\nE = 1e6\nnu = 0.3\ngravity = 0 -9.81\n"
         "plate = 0 0 0.1 0.02\n"
         "[mooring]\nline = 0.0525 0.0175 0.0525 0.5175 1000\n"
         "[probes]\nprobe = tension mooring_tension 1\nprobe = heave heave\ninterval = 0.0005\n"
         "[output]\ndir = "
      << out.string() << "\n";
    const auto f = writeCase(tmp.path(), s.str());
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    auto p = readProbes(out / "probes.csv");
    const double weight = 1000 * 0.1 * 0.02 * 9.81; // 19.62 N/m
    const double top = *std::max_element(p["tension"].begin(), p["tension"].end());
    const double lowest = *std::min_element(p["heave"].begin(), p["heave"].end());
    EXPECT_NEAR(top, 2.0 * weight, 0.05 * weight);
    EXPECT_NEAR(lowest, -2.0 * weight / 1000.0, 0.05 * 2.0 * weight / 1000.0);
}

// The momentum and energy account of a floe at rest: placed at its Archimedes draft
// (ρ = 500 kg/m³, 0.02 m thick: 0.01 m deep), the water carries its weight, and the solid's
// energy changes only by the interface's work (less what its artificial viscosity dissipates).
TEST(FloeCli, AFloeAtRestIsCarriedByTheWaterAndItsEnergyIsAccountedFor) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyFloe(out);
    replace(text, "plate = 0.15 0.08 0.25 0.11", "plate = 0.15 0.09 0.25 0.11");
    replace(text, "line = 0.1525 0.0825 0.0 0.0 100 0.5\n", "");
    replace(text, "point = 0.2 0.11 0 -1 0.002\n", "");
    replace(text, "probe = tension mooring_tension 1\n", "");
    replace(text, "t_end = 0.004", "t_end = 0.1");
    const auto f = writeCase(tmp.path(), text);
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    auto p = readProbes(out / "probes.csv");
    const double weight = 500 * 0.1 * 0.02 * 9.81; // 9.81 N/m
    double load = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < p["t"].size(); ++k)
        if (p["t"][k] >= 0.05) {
            load += p["load_y"][k];
            ++n;
        }
    ASSERT_GT(n, 10);
    EXPECT_NEAR(load / n, weight, 0.01 * weight);
    const std::size_t last = p["t"].size() - 1;
    auto energy = [&](std::size_t k) {
        return p["E_solid_kin"][k] + p["E_solid_el"][k] + p["E_solid_pot"][k];
    };
    const double change = energy(last) - energy(0);
    const double work = p["W_interface"][last] + p["W_external"][last];
    // The interface's work shows up in the solid, less what the solid dissipates; the scale is
    // the weight's work over the heave, m g |Δy| (measured: ΔE − W = −0.06 % of it).
    const double scale = weight * std::max(1e-4, std::abs(p["heave"][last]));
    EXPECT_LT(change - work, 0.005 * scale);
    EXPECT_GT(change - work, -0.05 * scale);
}
