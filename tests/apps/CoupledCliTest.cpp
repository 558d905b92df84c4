/// End-to-end checks of `floesph run` in coupled mode and of `floesph compare`: bad scheme
/// names, out-of-range scheme constants and a solid overlapping a wall give one line naming
/// file:line and key, exit code 2 and no output; a tiny gate runs and writes the interface and
/// energy columns; compare writes its table.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"
#include "coupling/SchemeTable.hpp"

#include <gtest/gtest.h>

#include <fstream>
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

/// A water column 0.04 × 0.06 m behind a rubber gate 0.04 m high (4 layers of 2.5 mm), clamped
/// over its top 5 mm under a wall block; 2 ms of simulated time.
std::string tinyGate(const fs::path& out) {
    std::ostringstream s;
    s << "[case]\n"                           // 1
         "mode = coupled\n"                   // 2
         "dx = 0.005\n"                       // 3
         "t_end = 0.002\n"                    // 4
         "kappa = 1.5\n"                      // 5
         "[fluid]\n"                          // 6
         "u_max = 1.1\n"                      // 7
         "[geometry]\n"                       // 8
         "tank = 0 0 0.2 0.1\n"               // 9
         "fluid_block = 0 0 0.04 0.06\n"      // 10
         "wall_block = 0.04 0.04 0.06 0.08\n" // 11
         "[solid]\n"                          // 12
         "rho0 = 1100\n"                      // 13
         "E = 1e6\n"                          // 14
         "nu = 0.4\n"                         // 15
         "dx = 0.0025\n"                      // 16
         "plate = 0.04 0 0.05 0.04\n"         // 17
         "clamp = 0.04 0.035 0.05 0.04\n"     // 18
         "[coupling]\n"                       // 19
         "scheme = zhang2019\n"               // 20
         "[probes]\n"                         // 21
         "probe = tip_dx tip_dx 0.045 0\n"    // 22
         "probe = tip_dy tip_dy 0.045 0\n"    // 23
         "probe = speed max_speed\n"          // 24
         "interval = 0.0005\n"                // 25
         "[output]\n"                         // 26
         "dir = "
      << out.string() << "\nsnapshot_interval = 0.001\n";
    return s.str();
}

} // namespace

TEST(CoupledCli, UnknownSchemeListsTheValidOnes) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyGate(out);
    replace(text, "scheme = zhang2019", "scheme = zhang2020");
    const auto f = writeCase(tmp.path(), text);
    std::vector<const char*> words = {"case.ini:20", "coupling.scheme", "zhang2020"};
    const Result r = run("run " + f.string());
    expectInputError(r, out, {"case.ini:20", "coupling.scheme", "zhang2020"});
    for (const auto& e : floe::schemeTable())
        EXPECT_NE(r.output.find(e.name), std::string::npos) << r.output;
}

TEST(CoupledCli, SolidOverlappingAWallIsRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyGate(out);
    replace(text, "wall_block = 0.04 0.04 0.06 0.08", "wall_block = 0.04 0.03 0.06 0.08");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out, {"case.ini:17", "solid.plate", "overlaps"});
}

TEST(CoupledCli, MissingOrMalformedReferenceIsRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyGate(out);
    replace(text, "[output]\n", "[reference]\ntip_dx = nosuch.txt\n[output]\n");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out,
                     {"case.ini:27", "reference.tip_dx", "nosuch.txt"});
    std::ofstream(tmp.path() / "bad.txt") << "0.0 0.0\n0.1 x\n";
    expectInputError(run("run " + f.string() + " --reference.tip_dx=bad.txt"), out,
                     {"reference.tip_dx", "bad.txt:2"});
}

TEST(CoupledCli, SchemeConstantsOutOfRangeAreRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyGate(out));
    expectInputError(run("run " + f.string() + " --coupling.acceleration_relaxation=0"), out,
                     {"command line", "coupling.acceleration_relaxation"});
    expectInputError(run("run " + f.string() + " --coupling.two_sided_dummies=maybe"), out,
                     {"command line", "coupling.two_sided_dummies"});
    for (const auto& e : floe::schemeTable())
        for (const auto& c : e.constants) {
            std::ostringstream bad;
            bad << (c.max + 1.0 + 10.0 * std::abs(c.max));
            const std::string key = "coupling." + c.key;
            SCOPED_TRACE(e.name + " " + key);
            expectInputError(run("run " + f.string() + " --coupling.scheme=" + e.name + " --" +
                                 key + "=" + bad.str()),
                             out, {"command line", key.c_str()});
        }
}

TEST(CoupledCli, TinyGateRunsAndWritesTheEnergyAccount) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyGate(out));
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream probes(out / "probes.csv");
    std::string header, line, last;
    std::getline(probes, header);
    EXPECT_EQ(header, "t,speed,tip_dx,tip_dy,load_x,load_y,substeps,E_fluid_kin,E_fluid_pot,"
                      "E_fluid_int,E_solid_kin,E_solid_el,E_solid_pot,W_interface,W_external");
    while (std::getline(probes, line))
        if (!line.empty()) last = line;
    // The water pushes the gate downstream: positive load and tip displacement, work done.
    std::vector<double> v;
    std::istringstream cols(last);
    for (std::string c; std::getline(cols, c, ',');)
        v.push_back(std::stod(c));
    ASSERT_EQ(v.size(), 15u);
    EXPECT_NEAR(v[0], 0.002, 1e-12);
    EXPECT_GT(v[2], 0.0) << last;
    EXPECT_GT(v[4], 0.0) << last;
    EXPECT_GE(v[6], 1.0) << last;
    EXPECT_GT(v[13], 0.0) << last;
    EXPECT_EQ(v[14], 0.0) << last; // no external loads
    std::stringstream json;
    json << std::ifstream(out / "run.json").rdbuf();
    EXPECT_NE(json.str().find("\"scheme\": \"zhang2019\""), std::string::npos) << json.str();
    EXPECT_NE(json.str().find("\"two_sided_dummies\": true"), std::string::npos) << json.str();
    EXPECT_NE(json.str().find("\"status\": \"completed\""), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "snap_000000.h5"));
}

TEST(CoupledCli, CompareRejectsUnknownSchemesAndWritesItsTable) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyGate(out));
    const Result bad = run("compare " + f.string() + " --schemes zhang2019,nosuch");
    EXPECT_EQ(bad.code, 2) << bad.output;
    EXPECT_NE(bad.output.find("nosuch"), std::string::npos) << bad.output;
    EXPECT_FALSE(fs::exists(out));
    const Result r = run("compare " + f.string() + " --schemes zhang2019 --no-progress --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "zhang2019" / "probes.csv"));
    std::stringstream md;
    md << std::ifstream(out / "comparison.md").rdbuf();
    EXPECT_NE(md.str().find("| zhang2019 | completed |"), std::string::npos) << md.str();
    EXPECT_NE(md.str().find("coupling.two_sided_dummies = true"), std::string::npos) << md.str();
    EXPECT_TRUE(fs::exists(out / "comparison.csv"));
}
