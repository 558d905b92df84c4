/// End-to-end checks of `floesph run` in coupled mode and of `floesph compare`: bad scheme
/// names, out-of-range scheme constants and a solid overlapping a wall give one line naming
/// file:line and key, exit code 2 and no output; a tiny gate runs and writes the interface and
/// energy columns; compare writes its table.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"
#include "apps/TipError.hpp"
#include "coupling/SchemeTable.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

namespace {

/// tinyGate with a [reference] section of `lines` (from line 27 on) before [output].
std::string withReferences(const fs::path& out, const std::string& lines) {
    std::string text = tinyGate(out);
    replace(text, "[output]\n", "[reference]\n" + lines + "[output]\n");
    return text;
}

/// Two synthetic references over the tiny gate's 2 ms: "aa" on both tip probes, "bb" on tip_dx.
void writeReferenceFiles(const fs::path& dir) {
    std::ofstream(dir / "aa_dx.txt") << "# t dx\n0 0\n0.001 0.0001\n0.002 0.0002\n";
    std::ofstream(dir / "aa_dy.txt") << "0 0\n0.001 -0.00002\n0.002 -0.00001\n";
    std::ofstream(dir / "bb_dx.txt") << "0.0005 0.00001\n0.0015 0.00003\n";
}
const char* kTwoReferences = "primary = aa\n"
                             "series = aa tip_dx aa_dx.txt\n"
                             "series = aa tip_dy aa_dy.txt\n"
                             "series = bb tip_dx bb_dx.txt\n";

} // namespace

TEST(CoupledCli, BadReferenceSeriesAreRejectedNamingLineKeyAndFile) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    writeReferenceFiles(tmp.path());
    auto check = [&](const std::string& lines, std::initializer_list<const char*> words,
                     const std::string& extra = "") {
        SCOPED_TRACE(lines + extra);
        const auto f = writeCase(tmp.path(), withReferences(out, lines));
        expectInputError(run("run " + f.string() + extra), out, words);
    };
    // a missing file, a file with an unreadable line (its own line named)
    check("series = aa tip_dx nosuch.txt\n", {"case.ini:27", "reference.series", "nosuch.txt"});
    std::ofstream(tmp.path() / "bad.txt") << "0.0 0.0\n0.1 x\n";
    check("series = aa tip_dx bad.txt\n",
          {"case.ini:27", "reference.series", "bad.txt:2", "two numbers"});
    // a reference with no tip probe of its name (speed is a max_speed probe)
    check("series = aa tip_dz aa_dx.txt\n",
          {"case.ini:27", "reference.series", "'tip_dz'", "tip_dx, tip_dy"});
    check("series = aa speed aa_dx.txt\n", {"case.ini:27", "'speed'", "tip_dx, tip_dy"});
    // one label twice on one axis; a label that cannot name a column; too few words
    check("series = aa tip_dx aa_dx.txt\nseries = aa tip_dx bb_dx.txt\n",
          {"case.ini:28", "'aa'", "horizontal", "case.ini:27"});
    check("series = Aa-1 tip_dx aa_dx.txt\n", {"case.ini:27", "label 'Aa-1'", "lower-case"});
    check("series = aa tip_dx\n", {"case.ini:27", "LABEL PROBE FILE"});
    // a primary label no series has; the keys of the one-reference syntax that this replaced
    check(std::string(kTwoReferences) + "", {"command line", "reference.primary", "cc", "aa bb"},
          " --reference.primary=cc");
    check("tip_dx = aa_dx.txt\n", {"case.ini:27", "reference.tip_dx", "reference.series"});
    // the override of a repeatable key replaces the file's lines, and is checked the same way
    check(kTwoReferences, {"command line", "reference.series", "nosuch.txt"},
          " '--reference.series=aa tip_dx nosuch.txt'");
    // compare checks them before its first run (after naming that run's scheme): exit 2,
    // nothing written
    const auto f = writeCase(tmp.path(), withReferences(out, "series = aa tip_dx nosuch.txt\n"));
    const Result r = run("compare " + f.string() + " --schemes zhang2019,he2017");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("case.ini:27: reference.series = 'aa tip_dx nosuch.txt'"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(CoupledCli, SolidPlaneSetsTheLawAndTheTimeStepAndMisspellingsAreRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    // The solid's sound speed follows the plane state: √(K/ρ) in plane strain, √(K_c/ρ) with
    // K_c = Eν/(1 − ν²) + 2G/3 in plane stress (E = 1 MPa, ν = 0.4, ρ = 1100 in tinyGate).
    auto soundSpeed = [&](const std::string& plane) {
        const auto f = writeCase(tmp.path(), tinyGate(out));
        const Result r = run("run " + f.string() + " --no-progress --no-plots --case.t_end=0.0005" +
                             " --solid.plane=" + plane);
        EXPECT_EQ(r.code, 0) << r.output;
        std::stringstream json;
        json << std::ifstream(out / "run.json").rdbuf();
        const std::string j = json.str();
        const auto at = j.find("\"solid_sound_speed\": ");
        EXPECT_NE(at, std::string::npos) << j;
        fs::remove_all(out);
        return at == std::string::npos ? 0.0 : std::stod(j.substr(at + 21));
    };
    const double E = 1e6, nu = 0.4, rho = 1100, G = E / (2 * (1 + nu));
    EXPECT_NEAR(soundSpeed("strain"), std::sqrt(E / (3 * (1 - 2 * nu)) / rho), 1e-9);
    EXPECT_NEAR(soundSpeed("stress"), std::sqrt((E * nu / (1 - nu * nu) + 2 * G / 3) / rho), 1e-9);

    std::string text = tinyGate(out);
    replace(text, "nu = 0.4\n", "nu = 0.4\nplane = strian\n");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out,
                     {"case.ini:16", "solid.plane", "strian", "allowed: strain", "stress"});
    const auto g = writeCase(tmp.path(), tinyGate(out));
    expectInputError(run("run " + g.string() + " --solid.plane=plane_stress"), out,
                     {"command line", "solid.plane", "plane_stress"});
}

TEST(CoupledCli, TinyGateReportsTheErrorAgainstEveryReference) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    writeReferenceFiles(tmp.path());
    const auto f = writeCase(tmp.path(), withReferences(out, kTwoReferences));
    const Result r = run("run " + f.string() + " --no-progress --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("against aa (primary): horizontal "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("against bb: horizontal "), std::string::npos) << r.output;

    // Every probe/reference pair's Er_d, recomputed here from probes.csv and the files.
    std::ifstream probes(out / "probes.csv");
    std::string line;
    std::getline(probes, line);
    ASSERT_EQ(line.rfind("t,speed,tip_dx,tip_dy,", 0), 0u) << line;
    floe::app::Series dx, dy;
    while (std::getline(probes, line)) {
        std::vector<double> v;
        std::istringstream cols(line);
        for (std::string c; std::getline(cols, c, ',');)
            v.push_back(std::stod(c));
        if (v.size() < 4) continue;
        dx.t.push_back(v[0]);
        dx.value.push_back(v[2]);
        dy.t.push_back(v[0]);
        dy.value.push_back(v[3]);
    }
    std::stringstream json;
    json << std::ifstream(out / "run.json").rdbuf();
    const std::string j = json.str();
    auto number = [&](const std::string& key) {
        const auto at = j.find("\"" + key + "\": ");
        EXPECT_NE(at, std::string::npos) << key << " in " << j;
        return at == std::string::npos ? -1.0 : std::stod(j.substr(at + key.size() + 4));
    };
    const double tMax = 0.002;
    const auto expectEr = [&](const std::string& key, const floe::app::Series& sim,
                              const char* file) {
        const double want =
            floe::app::relativeError(sim, floe::app::readSeries(tmp.path() / file), tMax);
        ASSERT_TRUE(std::isfinite(want)) << key;
        EXPECT_GT(want, 0.0) << key;
        EXPECT_NEAR(number(key), want, 1e-12 * want) << key;
    };
    expectEr("er_d_horizontal_aa", dx, "aa_dx.txt");
    expectEr("er_d_vertical_aa", dy, "aa_dy.txt");
    expectEr("er_d_horizontal_bb", dx, "bb_dx.txt");
    EXPECT_EQ(j.find("er_d_vertical_bb"), std::string::npos) << "bb has no vertical series";
    EXPECT_NE(j.find("\"reference_primary\": \"aa\""), std::string::npos) << j;
    EXPECT_NE(j.find("\"samples_compared\": 3"), std::string::npos) << j;
    EXPECT_EQ(j.find("\"er_d_horizontal\""), std::string::npos) << "unlabelled key gone";
}

TEST(CoupledCli, SchemeConstantsOutOfRangeAreRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyGate(out));
    expectInputError(run("run " + f.string() + " --coupling.acceleration_relaxation=0"), out,
                     {"command line", "coupling.acceleration_relaxation"});
    expectInputError(run("run " + f.string() + " --coupling.two_sided_dummies=maybe"), out,
                     {"command line", "coupling.two_sided_dummies"});
    expectInputError(run("run " + f.string() + " --coupling.cfl=1.5"), out,
                     {"command line", "coupling.cfl", "[0, 1]"});
    expectInputError(run("run " + f.string() + " --coupling.cfl=-0.1"), out,
                     {"command line", "coupling.cfl"});
    expectInputError(run("run " + f.string() + " --coupling.interface_stiffness=-1"), out,
                     {"command line", "coupling.interface_stiffness", "[0, 100]"});
    expectInputError(run("run " + f.string() + " --coupling.interface_stiffness=soft"), out,
                     {"command line", "coupling.interface_stiffness"});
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

// The progress line shows the solid sub-steps of the last step (it showed 1 in every run
// from the one-loop rewrite until this test).
TEST(CoupledCli, ProgressLineShowsTheSolidSubSteps) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyGate(out));
    const Result r = run("run " + f.string() + " --no-plots");
    ASSERT_EQ(r.code, 0) << r.output;
    const auto at = r.output.rfind("sub-steps ");
    ASSERT_NE(at, std::string::npos) << r.output;
    const int shown = std::stoi(r.output.substr(at + 10));
    std::ifstream probes(out / "probes.csv");
    std::string line, last;
    while (std::getline(probes, line))
        if (!line.empty()) last = line;
    std::istringstream cols(last);
    std::string c;
    for (int k = 0; k <= 6; ++k)
        std::getline(cols, c, ','); // column 6: substeps
    EXPECT_EQ(shown, std::stoi(c)) << r.output << "\n" << last;
    EXPECT_GT(shown, 1) << r.output;
}

TEST(CoupledCli, CompareRejectsUnknownSchemesAndWritesItsTable) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    writeReferenceFiles(tmp.path());
    const auto f = writeCase(tmp.path(), withReferences(out, kTwoReferences));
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
    // one Er_d column pair per reference, the primary first, named after its label
    EXPECT_NE(
        md.str().find("| Er_d dx aa [%] | Er_d dy aa [%] | Er_d dx bb [%] | Er_d dy bb [%] |"),
        std::string::npos)
        << md.str();
    EXPECT_NE(md.str().find("(primary: aa)"), std::string::npos) << md.str();
    std::ifstream csv(out / "comparison.csv");
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_EQ(header, "scheme,status,t_reached,er_d_horizontal_aa,er_d_vertical_aa,"
                      "er_d_horizontal_bb,er_d_vertical_bb,peak_dx,t_peak_dx,peak_dy,t_peak_dy,"
                      "wall_seconds,solid_share,substeps_mean,substeps_max,momentum_imbalance,"
                      "fluid_particles,solid_particles,steps");
    // bb has no vertical series: its column is there, empty of a number
    std::vector<std::string> cells;
    std::istringstream cols(row);
    for (std::string c; std::getline(cols, c, ',');)
        cells.push_back(c);
    ASSERT_EQ(cells.size(), 19u) << row;
    EXPECT_EQ(cells[0], "zhang2019");
    EXPECT_GT(std::stod(cells[3]), 0.0) << row;
    EXPECT_GT(std::stod(cells[5]), 0.0) << row;
    EXPECT_EQ(cells[6], "nan") << row;
}

// The added-mass limit (CoupledStepper::setAddedMassLimit): run.json reports the gate's mass per
// area and the added-mass number of the fluid's step factor, a fluid factor above the measured
// divergence is warned about, and coupling.cfl keeps the step below it.
TEST(CoupledCli, AddedMassNumberIsReportedWarnedAboutAndLimited) {
    floe::test::TempDir tmp;
    auto json = [](const fs::path& dir) {
        std::stringstream j;
        j << std::ifstream(dir / "run.json").rdbuf();
        return j.str();
    };
    auto number = [](const std::string& text, const std::string& key) {
        const auto at = text.find("\"" + key + "\": ");
        EXPECT_NE(at, std::string::npos) << key << " in " << text;
        return std::stod(text.substr(at + key.size() + 4));
    };
    for (const char* d : {"ca", "cb", "cc"})
        fs::create_directories(tmp.path() / d);
    // Rubber 10 mm thick at 1100 kg/m³: 11 kg/m²; h_f = 1.5 × 5 mm, so at fluid.cfl = 0.2 the
    // number is 0.2 √(1000 × 0.0075 / 11) = 0.165.
    const fs::path a = tmp.path() / "a";
    const Result ra = run("run " + writeCase(tmp.path() / "ca", tinyGate(a)).string() +
                          " --no-progress --no-plots");
    ASSERT_EQ(ra.code, 0) << ra.output;
    EXPECT_EQ(ra.output.find("added-mass"), std::string::npos) << ra.output;
    const std::string ja = json(a);
    EXPECT_NEAR(number(ja, "interface_mass_per_area"), 11.0, 1e-9);
    EXPECT_NEAR(number(ja, "added_mass_number"), 0.2 * std::sqrt(1000.0 * 0.0075 / 11.0), 1e-9);
    EXPECT_EQ(number(ja, "coupling_cfl"), 0.0);
    const long long stepsA = static_cast<long long>(number(ja, "steps"));

    // fluid.cfl = 0.6: number 0.50, warned about; with coupling.cfl = 0.1 the step is the
    // limit's, 0.1/0.165 of the 0.2 run's, so about 1.65 times its steps.
    const fs::path b = tmp.path() / "b";
    const Result rb = run("run " + writeCase(tmp.path() / "cb", tinyGate(b)).string() +
                          " --no-progress --no-plots --fluid.cfl=0.6 --case.t_end=0.0005");
    ASSERT_EQ(rb.code, 0) << rb.output;
    EXPECT_NE(rb.output.find("warning: the coupled step's added-mass number is 0.49"),
              std::string::npos)
        << rb.output;
    const fs::path c = tmp.path() / "c";
    const Result rc = run("run " + writeCase(tmp.path() / "cc", tinyGate(c)).string() +
                          " --no-progress --no-plots --fluid.cfl=0.6 --coupling.cfl=0.1");
    ASSERT_EQ(rc.code, 0) << rc.output;
    EXPECT_EQ(rc.output.find("added-mass"), std::string::npos) << rc.output;
    const long long stepsC = static_cast<long long>(number(json(c), "steps"));
    EXPECT_NEAR(static_cast<double>(stepsC) / static_cast<double>(stepsA),
                0.2 * std::sqrt(1000.0 * 0.0075 / 11.0) / 0.1, 0.1)
        << stepsA << " and " << stepsC << " steps";
    EXPECT_EQ(number(ja, "coupling_interface_stiffness"), 0.0);
    EXPECT_EQ(number(ja, "interface_spring_impulse_relative"), 0.0);

    // With the interface springs the warning moves to 0.5 (0.49 passes) and run.json reports
    // β and the springs' net impulse, which is not zero.
    fs::create_directories(tmp.path() / "cd");
    const fs::path d = tmp.path() / "d";
    const Result rd = run("run " + writeCase(tmp.path() / "cd", tinyGate(d)).string() +
                          " --no-progress --no-plots --fluid.cfl=0.6 --case.t_end=0.0005"
                          " --coupling.interface_stiffness=20");
    ASSERT_EQ(rd.code, 0) << rd.output;
    EXPECT_EQ(rd.output.find("added-mass"), std::string::npos) << rd.output;
    const std::string jd = json(d);
    EXPECT_EQ(number(jd, "coupling_interface_stiffness"), 20.0);
    EXPECT_GT(number(jd, "interface_spring_impulse_relative"), 0.0);
    EXPECT_GT(number(jd, "momentum_imbalance_relative"), 0.0);
    EXPECT_NE(jd.find("\"coupling_spring_reaction\": false"), std::string::npos) << jd;
    // With their reaction on the water the interface is momentum-exact again.
    fs::create_directories(tmp.path() / "cr");
    const fs::path rr = tmp.path() / "r";
    const Result rrr = run("run " + writeCase(tmp.path() / "cr", tinyGate(rr)).string() +
                           " --no-progress --no-plots --fluid.cfl=0.6 --case.t_end=0.0005"
                           " --coupling.interface_stiffness=20 --coupling.spring_reaction=true");
    ASSERT_EQ(rrr.code, 0) << rrr.output;
    const std::string jr = json(rr);
    EXPECT_NE(jr.find("\"coupling_spring_reaction\": true"), std::string::npos) << jr;
    EXPECT_GT(number(jr, "interface_spring_impulse_relative"), 0.0);
    EXPECT_LT(number(jr, "momentum_imbalance_relative"), 1e-12);
    const Result bad = run("run " + writeCase(tmp.path() / "cr", tinyGate(rr)).string() +
                           " --no-progress --no-plots --coupling.spring_reaction=maybe");
    EXPECT_EQ(bad.code, 2) << bad.output;
    EXPECT_NE(bad.output.find("coupling.spring_reaction"), std::string::npos) << bad.output;
    const Result alone = run("run " + writeCase(tmp.path() / "cr", tinyGate(rr)).string() +
                             " --no-progress --no-plots --coupling.spring_reaction=true");
    EXPECT_EQ(alone.code, 2) << alone.output;
    EXPECT_NE(alone.output.find("coupling.interface_stiffness > 0"), std::string::npos)
        << alone.output;
    // fluid.cfl = 0.8: 0.66, beyond what whole runs verified with the springs.
    fs::create_directories(tmp.path() / "ce");
    const Result re =
        run("run " + writeCase(tmp.path() / "ce", tinyGate(tmp.path() / "e")).string() +
            " --no-progress --no-plots --fluid.cfl=0.8 --case.t_end=0.0005"
            " --coupling.interface_stiffness=20");
    ASSERT_EQ(re.code, 0) << re.output;
    EXPECT_NE(re.output.find("added-mass number is 0.66"), std::string::npos) << re.output;
    EXPECT_NE(re.output.find("beyond 0.5"), std::string::npos) << re.output;
}
