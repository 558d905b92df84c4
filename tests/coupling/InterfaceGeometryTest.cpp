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

namespace {
/// x rotated by angle about c.
Vec rotated(const Vec& x, const Vec& c, Real angle) {
    const Vec r = x - c;
    return c + v2(std::cos(angle) * r[0] - std::sin(angle) * r[1],
                  std::sin(angle) * r[0] + std::cos(angle) * r[1]);
}
} // namespace

// A floe pitched by 25° (steep waves give ±20° and more): every side normal of the top and
// bottom faces turns with the body, so two-sided dummies keep the water on the right side.
TEST(InterfaceGeometry, NormalsFollowARotatedPlate) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    const Real dx = 0.01;
    const SolidParticles s = PlateBuilder::rectangle(v2(0, 0), v2(0.3, 0.05), dx, 890.0);
    InterfaceGeometry g(s.initialPosition, dx);
    const Vec c = v2(0.15, 0.025);
    for (Real angle : {0.44, -0.44, 2.0}) {
        Field<Vec> x(s.size());
        for (std::size_t i = 0; i < s.size(); ++i)
            x[i] = rotated(s.initialPosition[i], c, angle) + v2(1.0, -0.2);
        g.update(x);
        const Vec up = v2(-std::sin(angle), std::cos(angle)); // the rotated top-face normal
        for (std::size_t k = 0; k < g.loop().size(); ++k) {
            const Vec& X = s.initialPosition[static_cast<std::size_t>(g.loop()[k])];
            if (X[0] < 0.011 || X[0] > 0.289) continue; // end faces and corners
            const Real side = X[1] > 0.025 ? 1.0 : -1.0;
            EXPECT_NEAR(g.normal()[k].dot(side * up), 1.0, 1e-12) << "angle " << angle;
        }
    }
}

// A plate bent into a circular arc of radius R: the face normals are the arc's radial
// directions at each particle, to the accuracy of the three-point tangent (O((dx/R)²)).
TEST(InterfaceGeometry, NormalsFollowABentPlate) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    const Real dx = 0.01, R = 0.5;
    const SolidParticles s = PlateBuilder::rectangle(v2(-0.2, 0), v2(0.2, 0.04), dx, 890.0);
    InterfaceGeometry g(s.initialPosition, dx);
    // Bend: the line y = const maps onto the circle of radius R + y about (0, R) ... sagging.
    const Vec centre = v2(0.0, R);
    Field<Vec> x(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec& X = s.initialPosition[i];
        const Real r = R - X[1], phi = X[0] / R;
        x[i] = centre + r * v2(std::sin(phi), -std::cos(phi));
    }
    g.update(x);
    for (std::size_t k = 0; k < g.loop().size(); ++k) {
        const auto i = static_cast<std::size_t>(g.loop()[k]);
        const Vec& X = s.initialPosition[i];
        if (X[0] < -0.189 || X[0] > 0.189) continue;
        const Vec radial = (x[i] - centre).normalized(); // points away from the centre: down
        const Real side = X[1] > 0.02 ? -1.0 : 1.0;      // top face: towards the centre
        EXPECT_NEAR(g.normal()[k].dot(side * radial), 1.0, 1e-3);
    }
}

// Two floes are two loops; answers for a particle never point into the other floe.
TEST(InterfaceGeometry, SeparateBodiesHaveSeparateLoops) {
    if constexpr (kDim != 2) GTEST_SKIP() << "2-D only";
    const Real dx = 0.01;
    SolidParticles s = PlateBuilder::rectangle(v2(0, 0), v2(0.1, 0.04), dx, 900.0);
    const SolidParticles b = PlateBuilder::rectangle(v2(0.3, 0), v2(0.36, 0.03), dx, 900.0);
    const std::size_t n0 = s.size();
    s.append(b);
    const SolidBody bodies[] = {{"a", 0, n0}, {"b", n0, s.size()}};
    InterfaceGeometry g(s.initialPosition, dx, bodies);
    ASSERT_EQ(g.bodyLoopStart().size(), 3u);
    EXPECT_EQ(g.bodyLoopStart()[1], 24);   // 10 × 4: 24 surface particles
    EXPECT_EQ(g.loop().size(), 24u + 14u); // 6 × 3: 14
    for (std::size_t i = 0; i < s.size(); ++i) {
        const bool inA = i < n0;
        const auto k = static_cast<std::size_t>(g.surfaceOf()[i]);
        const auto q = static_cast<std::size_t>(g.oppositeOf()[i]);
        EXPECT_EQ(static_cast<std::size_t>(g.loop()[k]) < n0, inA);
        EXPECT_EQ(static_cast<std::size_t>(g.loop()[q]) < n0, inA);
    }
    for (std::size_t k = 0; k < g.loop().size(); ++k) {
        const Vec x = s.position[static_cast<std::size_t>(g.loop()[k])];
        const Vec c = k < 24 ? v2(0.05, 0.02) : v2(0.33, 0.015);
        EXPECT_GT(g.normal()[k].dot(x - c), 0.0); // outward of its own body
    }
    // One body made of both (as without `bodies`) is not a simple loop.
    EXPECT_THROW(InterfaceGeometry(s.initialPosition, dx), InputError);
}
