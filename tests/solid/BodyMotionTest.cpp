#include "solid/BodyMotion.hpp"

#include "solid/PlateBuilder.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe;

namespace {
Vec v2(Real x, Real y) {
    Vec v = Vec::Zero();
    v[0] = x;
    v[kUp] = y;
    return v;
}

SolidParticles iceFloe() {
    return PlateBuilder::rectangle(v2(0, 0), v2(0.3, 0.05), 0.01, 890.0);
}

Vec rotate(const Vec& r, Real a) {
    return v2(std::cos(a) * r[0] - std::sin(a) * r[kUp], std::sin(a) * r[0] + std::cos(a) * r[kUp]);
}
} // namespace

TEST(BodyMotion, PureTranslationGivesTheShiftAndNoRotationOrDeformation) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    SolidParticles p = iceFloe();
    const SolidBody b{"f", 0, p.size()};
    for (Vec& x : p.position)
        x += v2(0.7, -0.03);
    const RigidFit f = rigidFit(p, b);
    EXPECT_NEAR(f.centroid[0] - f.centroid0[0], 0.7, 1e-12);
    EXPECT_NEAR(f.centroid[kUp] - f.centroid0[kUp], -0.03, 1e-12);
    EXPECT_NEAR(f.angle, 0.0, 1e-12);
    EXPECT_LT(largestDeviation(p, b, f), 1e-12);
}

TEST(BodyMotion, PureRotationGivesTheAngle) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    for (Real a : {0.35, -0.35, 1.2, 3.0}) {
        SolidParticles p = iceFloe();
        const SolidBody b{"f", 0, p.size()};
        const Vec c0 = v2(0.15, 0.025);
        for (std::size_t i = 0; i < p.size(); ++i)
            p.position[i] = c0 + v2(0.2, 0.1) + rotate(p.initialPosition[i] - c0, a);
        const RigidFit f = rigidFit(p, b);
        EXPECT_NEAR(f.angle, a, 1e-12);
        EXPECT_NEAR((f.centroid - f.centroid0 - v2(0.2, 0.1)).norm(), 0.0, 1e-12);
        EXPECT_LT(largestDeviation(p, b, f), 1e-12);
    }
}

// A symmetric bend w(x) = A (x − xc)² − mean: the rigid fit takes no rotation and the
// deviation at the middle is what the bend gives there, minus the mean (the fit's heave).
TEST(BodyMotion, SymmetricBendingHasNoPitch) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    SolidParticles p = iceFloe();
    const SolidBody b{"f", 0, p.size()};
    const Real A = 0.05;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Real s = p.initialPosition[i][0] - 0.15;
        p.position[i][kUp] += A * s * s;
    }
    const RigidFit f = rigidFit(p, b);
    EXPECT_NEAR(f.angle, 0.0, 1e-4); // small: the bend's horizontal shortening is not modelled
    Real mean = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Real s = p.initialPosition[i][0] - 0.15;
        mean += A * s * s / static_cast<Real>(p.size());
    }
    EXPECT_NEAR(f.centroid[kUp] - f.centroid0[kUp], mean, 1e-12);
}

TEST(BodyMotion, BodiesAreMeasuredApart) {
    SolidParticles p = iceFloe();
    const std::size_t n = p.size();
    const SolidBody first{"a", 0, n / 2}, second{"b", n / 2, n};
    for (std::size_t i = n / 2; i < n; ++i)
        p.position[i] += v2(0.0, 0.1);
    EXPECT_NEAR(rigidFit(p, first).centroid[kUp] - rigidFit(p, first).centroid0[kUp], 0.0, 1e-14);
    EXPECT_NEAR(rigidFit(p, second).centroid[kUp] - rigidFit(p, second).centroid0[kUp], 0.1, 1e-12);
    p.velocity.assign(n, v2(1.0, 2.0));
    EXPECT_NEAR((bodyVelocity(p, second) - v2(1.0, 2.0)).norm(), 0.0, 1e-14);
}
