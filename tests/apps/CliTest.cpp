/// End-to-end checks of `floesph run` on tiny cases: bad input gives one clear line, exit code
/// 2 and no output; a blow-up gives exit code 1 and keeps what was written; runs reproduce.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using floe::test::expectInputError;
using floe::test::lineCount;
using floe::test::writeCase;
using Result = floe::test::RunResult;

namespace {
Result run(const std::string& args) {
    return floe::test::runFloesph(args);
}
} // namespace

namespace {

/// A tiny dam break: 8 × 16 particles, a short time.
std::string tinyCase(const fs::path& out, const std::string& extra = "") {
    std::ostringstream s;
    s << "[case]\n"
         "dx = 0.01\n"
         "t_end = 0.02\n"
         "[fluid]\n"
         "u_max = 1.0\n"
         "[geometry]\n"
         "tank = 0 0 0.3 0.3\n"
         "fluid_block = 0 0 0.08 0.16\n"
         "[probes]\n"
         "probe = front front 0 0\n"
         "probe = p_wall pressure 0 0.02\n"
         "[output]\n"
         "dir = "
      << out.string() << "\nsnapshot_interval = 0.01\n"
      << extra;
    return s.str();
}

} // namespace

TEST(Cli, UnknownKeyNamesFileLineKeyAndAllowedKeys) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyCase(out);
    text.replace(text.find("t_end"), 5, "t_ned");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out, {"case.ini:3", "case.t_ned", "case.t_end"});
}

TEST(Cli, MalformedNumberNamesLineAndKey) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyCase(out);
    text.replace(text.find("dx = 0.01"), 9, "dx = 0.0x1");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out,
                     {"case.ini:2", "case.dx", "0.0x1", "not a number"});
}

TEST(Cli, NonPositiveDxIsRejected) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyCase(out));
    expectInputError(run("run " + f.string() + " --case.dx=-0.01"), out,
                     {"command line", "case.dx", "positive"});
    expectInputError(run("run " + f.string() + " --case.dx=0"), out, {"case.dx", "positive"});
}

// Found by tests/fuzz/fuzz_cases.py: dx = 1e-9 asked for 1e17 lattice sites and ended in
// "internal error: vector::reserve" (exit 4); it is bad input, named by its key.
TEST(Cli, SpacingFarBelowTheGeometryIsBadInput) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyCase(out));
    expectInputError(run("run " + f.string() + " --case.dx=1e-9"), out,
                     {"case.dx", "particle sites", "at most"});
}

TEST(Cli, MissingOrUnreadableCaseFile) {
    floe::test::TempDir tmp;
    expectInputError(run("run " + (tmp.path() / "nope.ini").string()), tmp.path() / "out",
                     {"nope.ini", "cannot read"});
    // a folder is not a readable case file
    expectInputError(run("run " + tmp.path().string()), tmp.path() / "out", {"cannot read"});
}

TEST(Cli, FluidBlockOutsideTheWalls) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    std::string text = tinyCase(out);
    text.replace(text.find("fluid_block = 0 0 0.08 0.16"), 27, "fluid_block = 0 0 0.08 0.36");
    const auto f = writeCase(tmp.path(), text);
    expectInputError(run("run " + f.string()), out,
                     {"case.ini:8", "geometry.fluid_block", "outside the tank"});
}

TEST(Cli, UnknownOverrideAndBadProbe) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyCase(out));
    expectInputError(run("run " + f.string() + " --fluid.alfa=0.1"), out,
                     {"command line", "fluid.alfa", "fluid.alpha"});
    std::string text = tinyCase(out, "[probes]\nprobe = q nonsense 1 2\n");
    // the appended [probes] section repeats one: still one message naming the bad probe line
    const auto g = writeCase(tmp.path(), text);
    expectInputError(run("run " + g.string()), out, {"probes.probe", "nonsense"});
}

TEST(Cli, BlowUpStopsWithExitOneAndKeepsSnapshots) {
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    // A sound speed of 0.5 m/s cannot hold a 16 cm column: the density leaves [0.5, 1.5] ρ0.
    std::string text = tinyCase(out);
    text.replace(text.find("u_max = 1.0"), 11, "u_max = 0.05");
    text.replace(text.find("t_end = 0.02"), 12, "t_end = 2.0");
    const auto f = writeCase(tmp.path(), text);
    const Result r = run("run " + f.string() + " --no-progress --output.snapshot_interval=0.01");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("density"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("fluid particle"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("t = "), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(out / "snap_000000.h5"));
    EXPECT_TRUE(fs::exists(out / "particles.xmf"));
    EXPECT_TRUE(fs::exists(out / "probes.csv"));
    std::ifstream json(out / "run.json");
    std::stringstream js;
    js << json.rdbuf();
    EXPECT_NE(js.str().find("\"status\": \"failed"), std::string::npos) << js.str();
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_NE(e.path().extension(), ".tmp") << "half-written file " << e.path();
}

TEST(Cli, RunsReproduceWhateverTheThreadCount) {
    floe::test::TempDir tmp;
    const auto f1 = writeCase(tmp.path(), tinyCase(tmp.path() / "one"));
    ASSERT_EQ(run("run " + f1.string() + " --no-progress --threads 1").code, 0);
    const auto f2 = writeCase(tmp.path(), tinyCase(tmp.path() / "two"));
    ASSERT_EQ(run("run " + f2.string() + " --no-progress --threads 2").code, 0);
    auto slurp = [](const fs::path& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    const std::string a = slurp(tmp.path() / "one" / "probes.csv");
    EXPECT_GT(lineCount(a), 10u);
    EXPECT_EQ(a, slurp(tmp.path() / "two" / "probes.csv"));
}

TEST(Cli, RunReportAndVersionNameTheSourceCommit) {
    // run.json's "source" is the commit the binary was built from (12 hex digits, "-dirty"
    // when tracked files differed), or "unknown" outside a git checkout; --version says the same.
    floe::test::TempDir tmp;
    const fs::path out = tmp.path() / "out";
    const auto f = writeCase(tmp.path(), tinyCase(out));
    ASSERT_EQ(run("run " + f.string() + " --no-progress").code, 0);
    std::ifstream json(out / "run.json");
    std::stringstream js;
    js << json.rdbuf();
    std::smatch m;
    const std::string text = js.str();
    ASSERT_TRUE(
        std::regex_search(text, m, std::regex("\"source\": \"([0-9a-f]{12}(-dirty)?|unknown)\"")))
        << text;
    const Result v = run("--version");
    EXPECT_EQ(v.code, 0);
    EXPECT_NE(v.output.find("(source " + m[1].str() + ")"), std::string::npos) << v.output;
}
