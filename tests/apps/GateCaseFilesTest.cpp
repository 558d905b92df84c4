/// The elastic gate ships at two materials (project issue 14): case.ini at Antoci's measured
/// rubber (E = 12 MPa, nu = 0.4) and soft.ini at the one SPHinXsys runs (E = 7.8 MPa,
/// nu = 0.47). soft.ini is a copy, so this test keeps it the very same case otherwise: only the
/// material, the title, the references and the output folder may differ.

#include "apps/CaseConfig.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;

TEST(GateCaseFiles, TheSoftGateDiffersFromTheCaseOnlyInItsMaterialAndReferences) {
    const fs::path dir = fs::path(FLOESPH_SOURCE_DIR) / "cases" / "elastic_gate";
    const auto gate = floe::app::CaseConfig::load(dir / "case.ini", {}).flattened();
    const auto soft = floe::app::CaseConfig::load(dir / "soft.ini", {}).flattened();
    const std::set<std::string> own = {"solid.E",          "solid.nu",          "case.title",
                                       "reference.series", "reference.primary", "output.dir"};
    std::size_t compared = 0;
    for (const auto& [key, value] : gate) {
        if (own.count(key)) continue;
        ++compared;
        ASSERT_TRUE(soft.count(key)) << key << " missing from soft.ini";
        EXPECT_EQ(soft.at(key), value) << key;
    }
    for (const auto& [key, value] : soft) {
        if (!own.count(key)) {
            EXPECT_TRUE(gate.count(key)) << key << " only in soft.ini";
        }
    }
    EXPECT_GT(compared, 20u);

    // The material of issue 14 (SPHinXsys test_2d_elastic_gate), the density shared.
    EXPECT_EQ(soft.at("solid.E"), "7.8e6");
    EXPECT_EQ(soft.at("solid.nu"), "0.47");
    EXPECT_EQ(soft.at("solid.rho0"), "1100");
    EXPECT_EQ(gate.at("solid.E"), "12e6");
    EXPECT_EQ(gate.at("solid.nu"), "0.4");
    // Each setup's primary reference, and the two runs write to different folders.
    EXPECT_EQ(soft.at("reference.primary"), "experiment");
    EXPECT_EQ(gate.at("reference.primary"), "yang2012_sphfem");
    EXPECT_NE(soft.at("output.dir"), gate.at("output.dir"));
}
