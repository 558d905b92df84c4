#include "apps/TipError.hpp"

#include "TempDir.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace floe::app;

TEST(TipError, ExactSimulationHasZeroErrorAndOffsetIsSubtracted) {
    Series ref{{0.0, 0.1, 0.2, 0.3}, {0.5, 0.6, 0.9, 1.3}}; // offset 0.5
    Series sim{{0.0, 0.05, 0.1, 0.2, 0.3}, {0.0, 0.05, 0.1, 0.4, 0.8}};
    EXPECT_NEAR(relativeError(sim, ref, 0.4), 0.0, 1e-15);
    // Twice the displacement: Er_d = 1.
    Series twice = sim;
    for (auto& v : twice.value)
        v *= 2.0;
    EXPECT_NEAR(relativeError(twice, ref, 0.4), 1.0, 1e-14);
}

TEST(TipError, OnlySamplesWithinTheWindowAndTheSimulationCount) {
    Series ref{{0.0, 0.1, 0.2, 0.5}, {0.0, 1.0, 2.0, 100.0}};
    Series sim{{0.0, 0.2}, {0.0, 2.2}}; // linear: 1.1 at 0.1
    const floe::Real expected = std::sqrt(0.01 + 0.04) / std::sqrt(1.0 + 4.0);
    EXPECT_NEAR(relativeError(sim, ref, 0.4), expected, 1e-14);
    EXPECT_TRUE(std::isnan(relativeError(Series{}, ref, 0.4)));
}

TEST(TipError, TheFirstValueIsAnOffsetOnlyWhenSampledNearTheStart) {
    // Sampled within 5 ms of t = 0 (the experiment's first sample is at 2.4 ms): subtracted.
    const Series early{{0.004, 0.1, 0.2}, {0.5, 0.6, 0.9}};
    EXPECT_EQ(referenceOffset(early), 0.5);
    // Later (Yang et al. 2012's dx curve starts at 0.014 s at 1.3 mm): a real displacement.
    const Series late{{0.014, 0.1, 0.2}, {0.0013, 0.6, 0.9}};
    EXPECT_EQ(referenceOffset(late), 0.0);
    const Series sim{{0.0, 0.3}, {0.0, 3.0}}; // d = 10 t
    EXPECT_NEAR(relativeError(sim, Series{{0.014, 0.1, 0.2}, {0.14, 1.0, 2.0}}, 0.4), 0.0, 1e-14);
    const ErrorMeasure m = measureError(sim, late, 0.15);
    EXPECT_EQ(m.samples, 2);
    EXPECT_TRUE(std::isnan(measureError(Series{}, late, 0.4).value));
}

TEST(TipError, MalformedFilesNameTheLine) {
    floe::test::TempDir tmp;
    const auto f = tmp.path() / "ref.txt";
    std::ofstream(f) << "# t d\n0.0 0.1\n0.1 oops\n";
    try {
        (void)readSeries(f);
        FAIL();
    } catch (const floe::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ref.txt:3"), std::string::npos) << e.what();
    }
    std::ofstream(f) << "0.1 0.1\n0.05 0.2\n";
    EXPECT_THROW((void)readSeries(f), floe::InputError);
    std::ofstream(f) << "0.0 1.0\n0.1 2.0\n";
    const Series s = readSeries(f);
    ASSERT_EQ(s.t.size(), 2u);
    EXPECT_EQ(s.value[1], 2.0);
}
