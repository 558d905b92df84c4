/// `fluid.pair_loops = half` (each fluid pair evaluated once and added to both particles,
/// core/ColouredPairs.hpp) through the app: the dam break gives the default loops' results to
/// round-off, and the same file for one and for two threads; a bad value is bad input.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kCases = std::string(FLOESPH_SOURCE_DIR) + "/cases/";

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The last row of probes.csv as numbers.
std::vector<double> lastRow(const std::filesystem::path& probes) {
    std::ifstream in(probes);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    std::vector<double> v;
    std::stringstream s(last);
    std::string cell;
    while (std::getline(s, cell, ','))
        v.push_back(std::stod(cell));
    return v;
}

std::filesystem::path runDamBreak(const floe::test::TempDir& dir, const std::string& name,
                                  const std::string& extra) {
    const auto out = dir.path() / name;
    const auto r = floe::test::runFloesph(
        "run " + kCases + "dam_break/case.ini --case.dx=0.0028575 --case.t_end=0.1 " + extra +
        " --no-plots --no-progress --output.dir=" + out.string());
    EXPECT_EQ(r.code, 0) << r.output;
    return out / "probes.csv";
}

} // namespace

TEST(FluidPairLoops, HalfGivesTheFullLoopsResultsToRoundOffForAnyThreadCount) {
    const floe::test::TempDir tmp("pair_loops");
    const auto full = runDamBreak(tmp, "full", "--threads 1");
    const auto half1 = runDamBreak(tmp, "half1", "--threads 1 --fluid.pair_loops=half");
    const auto half2 = runDamBreak(tmp, "half2", "--threads 2 --fluid.pair_loops=half");
    EXPECT_EQ(slurp(half1), slurp(half2));
    const auto a = lastRow(full), b = lastRow(half1);
    ASSERT_EQ(a.size(), 3u); // t, front_x, p_wall
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(a[0], b[0]);
    // the front has moved (0.057 -> 0.1 m) and the two agree far below the regression tolerances
    EXPECT_GT(a[1], 0.08);
    EXPECT_NEAR(b[1], a[1], 1e-8 * a[1]);
    EXPECT_NEAR(b[2], a[2], 1e-6 * std::abs(a[2]) + 1e-6);
    EXPECT_NE(slurp(full), slurp(half1)) << "the half loops did not run";
}

TEST(FluidPairLoops, UnknownValueIsBadInputNamingTheKeyAndTheValues) {
    const floe::test::TempDir tmp("pair_loops_bad");
    const auto out = tmp.path() / "out";
    floe::test::expectInputError(
        floe::test::runFloesph("run " + kCases +
                               "hydrostatic_tank/case.ini --case.dx=0.02 --fluid.pair_loops=both "
                               "--no-plots --no-progress --output.dir=" +
                               out.string()),
        out, {"command line", "fluid.pair_loops", "full half"});
}

TEST(FluidDeltaGradient, UnknownValueAndFullLoopsAreBadInputNamingTheKey) {
    const floe::test::TempDir tmp("delta_gradient_bad");
    const auto out = tmp.path() / "out";
    const std::string run = "run " + kCases + "hydrostatic_tank/case.ini --case.dx=0.02 ";
    const std::string tail = " --no-plots --no-progress --output.dir=" + out.string();
    floe::test::expectInputError(
        floe::test::runFloesph(run + "--fluid.pair_loops=half --fluid.delta_gradient=late" + tail),
        out, {"command line", "fluid.delta_gradient", "end_of_step mid_step"});
    floe::test::expectInputError(
        floe::test::runFloesph(run + "--fluid.delta_gradient=mid_step" + tail), out,
        {"fluid.delta_gradient", "fluid.pair_loops = half"});
}
