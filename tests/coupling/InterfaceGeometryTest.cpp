#include "coupling/InterfaceGeometry.hpp"

#include "core/Error.hpp"
#include "solid/PlateBuilder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace floe;

namespace {
Vec v2(Real x, Real y) {
    Vec v = Vec::Zero();
    v[0] = x;
    v[1] = y;
    return v;
}
} // namespace

TEST(InterfaceGeometry, PlateSurfaceLoopNormalsAndDepths) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    const Real dx = 0.01;
    // 10 × 4 particles: 2·10 + 2·2 = 24 on the surface.
    const SolidParticles s = PlateBuilder::rectangle(v2(0, 0), v2(0.1, 0.04), dx, 1000.0);
    InterfaceGeometry g(s.initialPosition, dx);
    ASSERT_EQ(g.loop().size(), 24u);
    Real perimeter = 0.0;
    for (std::size_t k = 0; k < g.loop().size(); ++k) {
        const Vec x = s.position[static_cast<std::size_t>(g.loop()[k])];
        const Vec n = g.normal()[k];
        EXPECT_NEAR(n.norm(), 1.0, 1e-14);
        // Outward: the normal points away from the centre (0.05, 0.02).
        EXPECT_GT(n.dot(x - v2(0.05, 0.02)), 0.0);
        // Mid-side particles have axis normals.
        if (std::abs(x[1] - 0.035) < 1e-12 && x[0] > 0.011 && x[0] < 0.089) {
            EXPECT_NEAR(n[1], 1.0, 1e-12);
        }
        perimeter += g.length()[k];
    }
    // The loop runs through the particle centres, corners included: 2 (0.09 + 0.03).
    EXPECT_NEAR(perimeter, 2 * (0.09 + 0.03), 1e-12);
    // Depths: rows 0 and 3 are surface, rows 1 and 2 one layer in.
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Real y = s.position[i][1];
        const Real x = s.position[i][0];
        const bool edge = x < 0.01 || x > 0.09 || y < 0.01 || y > 0.03;
        EXPECT_EQ(g.depth()[i], edge ? 0 : 1) << i;
    }
}

TEST(InterfaceGeometry, NormalsFollowARotation) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    const Real dx = 0.01;
    const SolidParticles s = PlateBuilder::rectangle(v2(0, 0), v2(0.1, 0.03), dx, 1000.0);
    InterfaceGeometry g(s.initialPosition, dx);
    const Field<Vec> n0 = g.normal();
    const Real a = 0.4;
    Mat R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    Field<Vec> x(s.size());
    for (std::size_t i = 0; i < s.size(); ++i)
        x[i] = R * s.position[i];
    g.update(x);
    for (std::size_t k = 0; k < n0.size(); ++k)
        EXPECT_NEAR((g.normal()[k] - R * n0[k]).norm(), 0.0, 1e-12);
}

TEST(InterfaceGeometry, NonConvexBodyIsRejected) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    // An L shape: its surface ordered by angle jumps across the notch.
    const Real dx = 0.01;
    SolidParticles s = PlateBuilder::rectangle(v2(0, 0), v2(0.1, 0.02), dx, 1000.0);
    const SolidParticles t = PlateBuilder::rectangle(v2(0, 0.02), v2(0.02, 0.1), dx, 1000.0);
    Field<Vec> pts = s.initialPosition;
    pts.insert(pts.end(), t.initialPosition.begin(), t.initialPosition.end());
    EXPECT_THROW(InterfaceGeometry(pts, dx), InputError);
}

TEST(InterfaceGeometry, OppositeSurfaceIsTheOtherFaceOfTheRow) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    const Real dx = 0.01;
    // A standing plate 4 wide and 12 high: away from the ends, a particle nearer the left face
    // has its opposite on the right face in its own row, and the other way round.
    const SolidParticles s = PlateBuilder::rectangle(v2(0, 0), v2(0.04, 0.12), dx, 1000.0);
    InterfaceGeometry g(s.initialPosition, dx);
    int checked = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec x = s.initialPosition[i];
        if (x[1] < 0.03 || x[1] > 0.09) continue;
        const Vec own = s.initialPosition[static_cast<std::size_t>(g.loop()[g.surfaceOf()[i]])];
        const Vec far = s.initialPosition[static_cast<std::size_t>(g.loop()[g.oppositeOf()[i]])];
        EXPECT_NEAR(far[1], x[1], 1e-12) << i;
        EXPECT_NEAR(far[0], x[0] < 0.02 ? 0.035 : 0.005, 1e-12) << i;
        EXPECT_LT(g.normal()[g.surfaceOf()[i]].dot(g.normal()[g.oppositeOf()[i]]), 0.0);
        EXPECT_NE(own[0], far[0]);
        ++checked;
    }
    EXPECT_EQ(checked, 4 * 6); // rows y = 0.035 … 0.085
}
