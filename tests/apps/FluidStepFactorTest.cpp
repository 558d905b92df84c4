/// The fluid's measured stability limit in its step factor C_f (`fluid.cfl`, Δt = C_f h/(c + v),
/// Z19 (21) uses 0.2; docs/PERFORMANCE.md "Fluid step factor"): the dam break and the still tank
/// at their regression resolutions run to the end at 1.2 and are stopped by the watchdog at 1.6
/// (measured: stable to 1.4, the dam break fails at 1.5 late, at its impact, so 1.2 keeps a margin
/// for other compilers' rounding). A change to the integrator that moved the limit shows here.

#include "FloesphRunner.hpp"
#include "TempDir.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

const std::string kCases = std::string(FLOESPH_SOURCE_DIR) + "/cases/";

floe::test::RunResult runAt(const std::string& caseName, const std::string& overrides, double cfl,
                            const floe::test::TempDir& dir) {
    return floe::test::runFloesph("run " + kCases + caseName + "/case.ini " + overrides +
                                  " --fluid.cfl=" + std::to_string(cfl) + " --threads 1" +
                                  " --no-plots --no-progress --output.dir=" +
                                  (dir.path() / ("cfl_" + std::to_string(cfl))).string());
}

} // namespace

TEST(FluidStepFactor, DamBreakRunsAtOnePointTwoAndBlowsUpAtOnePointSix) {
    // a/20 (800 particles) to t = 0.5 s, the column's collapse and the front along the floor
    const floe::test::TempDir tmp("fluid_cfl_dam_break");
    const std::string dx = "--case.dx=0.0028575";
    const auto stable = runAt("dam_break", dx, 1.2, tmp);
    EXPECT_EQ(stable.code, 0) << stable.output;
    const auto unstable = runAt("dam_break", dx, 1.6, tmp);
    EXPECT_EQ(unstable.code, 1) << unstable.output;
    EXPECT_NE(unstable.output.find("density"), std::string::npos) << unstable.output;
}

TEST(FluidStepFactor, StillTankRunsAtOnePointTwoAndBlowsUpAtOnePointSix) {
    // dx = 0.02 m (1250 particles), 0.5 m deep; at 1.6 the watchdog stops it by t = 0.1 s
    const floe::test::TempDir tmp("fluid_cfl_still_tank");
    const std::string args = "--case.dx=0.02 --case.t_end=0.5";
    const auto stable = runAt("hydrostatic_tank", args, 1.2, tmp);
    EXPECT_EQ(stable.code, 0) << stable.output;
    const auto unstable = runAt("hydrostatic_tank", args, 1.6, tmp);
    EXPECT_EQ(unstable.code, 1) << unstable.output;
}

TEST(FluidStepFactor, OutOfRangeIsBadInputNamingTheKeyAndTheRange) {
    const floe::test::TempDir tmp("fluid_cfl_bad");
    const auto out = tmp.path() / "out";
    const std::string run = "run " + kCases + "hydrostatic_tank/case.ini --case.dx=0.02 " +
                            "--no-plots --no-progress --output.dir=" + out.string();
    floe::test::expectInputError(floe::test::runFloesph(run + " --fluid.cfl=2.5"), out,
                                 {"command line", "fluid.cfl", "(0, 2]"});
    floe::test::expectInputError(floe::test::runFloesph(run + " --fluid.cfl=0"), out,
                                 {"command line", "fluid.cfl", "(0, 2]"});
}
