/// The floe_kinematics tank without the floe (no_floe.ini) measures the incident wave of the
/// floe's RAOs, so it must be the very same tank as case.ini: same resolution, water, piston
/// and sponge. This test keeps the two files from drifting apart.

#include "apps/CaseConfig.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

TEST(FloeCaseFiles, TheNoFloeTankIsTheFloeTank) {
    const fs::path dir = fs::path(FLOESPH_SOURCE_DIR) / "cases" / "floe_kinematics";
    const auto floe = floe::app::CaseConfig::load(dir / "case.ini", {}).flattened();
    const auto tank = floe::app::CaseConfig::load(dir / "no_floe.ini", {}).flattened();
    std::size_t compared = 0;
    for (const auto& [key, value] : floe) {
        const bool shared = key.rfind("fluid.", 0) == 0 || key.rfind("geometry.", 0) == 0 ||
                            key.rfind("wavemaker.", 0) == 0 || key.rfind("sponge.", 0) == 0 ||
                            key == "case.dx" || key == "case.t_end" || key == "case.kappa";
        if (!shared) continue;
        ++compared;
        ASSERT_TRUE(tank.count(key)) << key << " missing from no_floe.ini";
        EXPECT_EQ(tank.at(key), value) << key;
    }
    for (const auto& [key, value] : tank) {
        const bool own =
            key.rfind("probes.", 0) == 0 || key.rfind("output.", 0) == 0 || key == "case.title";
        if (!own) {
            EXPECT_TRUE(floe.count(key)) << key << " only in no_floe.ini";
        }
    }
    EXPECT_GT(compared, 15u);
    EXPECT_FALSE(tank.count("case.mode"));
}
