#include "solid/ExternalLoad.hpp"
#include "solid/MooringLine.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/PointLoad.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace floe;

namespace {
Vec v2(Real x, Real y) {
    Vec v = Vec::Zero();
    v[0] = x;
    v[kUp] = y;
    return v;
}
SolidParticles plate() {
    return PlateBuilder::rectangle(v2(0, 0), v2(0.1, 0.02), 0.01, 900.0);
}
} // namespace

TEST(MooringLine, SlackGivesNothingTautGivesStiffnessTimesStretch) {
    SolidParticles p = plate();
    // the particle at (0.005, 0.005), the plate's lower left corner
    Field<Index> at = nearestMaterialPoint(p, v2(0.005, 0.005), 0.01, 0.01);
    ASSERT_EQ(at.size(), 1u);
    const Vec anchor = v2(-0.5, 0.005); // 0.505 m to the left
    MooringLine line(at, anchor, 200.0, 0.6);
    Field<Vec> force(p.size(), Vec::Zero());
    line.addForce(0.0, p, force);
    EXPECT_EQ(line.tension(), 0.0); // l = 0.505 < l0 = 0.6: slack
    for (const Vec& f : force)
        EXPECT_EQ(f.norm(), 0.0);
    for (Vec& x : p.position)
        x[0] += 0.2; // l = 0.705: stretch 0.105
    line.addForce(0.0, p, force);
    EXPECT_NEAR(line.tension(), 200.0 * 0.105, 1e-10);
    const Vec& f = force[static_cast<std::size_t>(at[0])];
    EXPECT_NEAR(f[0], -200.0 * 0.105, 1e-10); // pulls towards the anchor
    EXPECT_NEAR(f[kUp], 0.0, 1e-12);
    // the anchor feels the equal and opposite force
    EXPECT_NEAR((line.reaction() + f).norm(), 0.0, 1e-12);
    EXPECT_NEAR((line.applied() - f).norm(), 0.0, 1e-12);
    EXPECT_EQ(line.tensionAt(0.59), 0.0);
    EXPECT_NEAR(line.tensionAt(0.61), 2.0, 1e-10);
}

TEST(MooringLine, ForceSharedByTheTiedAttachmentParticles) {
    SolidParticles p = plate();
    // the plate's mid-thickness at its left end lies between two rows: both carry the line
    Field<Index> at = nearestMaterialPoint(p, v2(0.005, 0.01), 0.01, 0.01);
    ASSERT_EQ(at.size(), 2u);
    MooringLine line(at, v2(0.005, -1.0), 10.0, 0.5);
    Field<Vec> force(p.size(), Vec::Zero());
    line.addForce(0.0, p, force);
    Vec total = Vec::Zero();
    for (const Vec& f : force)
        total += f;
    EXPECT_NEAR(total[kUp], -10.0 * (1.01 - 0.5), 1e-10);
    EXPECT_NEAR(force[static_cast<std::size_t>(at[0])][kUp], 0.5 * total[kUp], 1e-12);
    EXPECT_NEAR((total + line.reaction()).norm(), 0.0, 1e-12);
}

TEST(MooringLine, BadValuesAreRefused) {
    EXPECT_THROW(MooringLine({}, v2(0, 0), 1.0, 1.0), InputError);
    EXPECT_THROW(MooringLine({0}, v2(0, 0), -1.0, 1.0), InputError);
    EXPECT_THROW(MooringLine({0}, v2(0, 0), 1.0, -1.0), InputError);
}

TEST(PointLoad, RampsOnSmoothlyToTheFullLoad) {
    SolidParticles p = plate();
    PointLoad load(nearestMaterialPoint(p, v2(0.05, 0.01), 0.01, 0.01), v2(0.0, -30.0), 2.0);
    EXPECT_EQ(load.ramp(0.0), 0.0);
    EXPECT_NEAR(load.ramp(1.0), 0.5, 1e-14);
    EXPECT_EQ(load.ramp(2.0), 1.0);
    EXPECT_EQ(load.ramp(5.0), 1.0);
    // zero slope at both ends of the ramp
    EXPECT_LT(load.ramp(1e-3), 1e-6);
    EXPECT_GT(load.ramp(2.0 - 1e-3), 1.0 - 1e-6);
    Field<Vec> force;
    ExternalLoads all;
    all.add(std::make_unique<PointLoad>(nearestMaterialPoint(p, v2(0.05, 0.01), 0.01, 0.01),
                                        v2(0.0, -30.0), 0.0));
    all.evaluate(0.0, p, force);
    ASSERT_EQ(force.size(), p.size());
    Vec total = Vec::Zero();
    int loaded = 0;
    for (const Vec& f : force) {
        total += f;
        loaded += f.norm() > 0.0;
    }
    EXPECT_NEAR(total[kUp], -30.0, 1e-12);
    EXPECT_EQ(loaded, 4); // (0.05, 0.01) is equidistant from four particles
    EXPECT_NEAR((all[0].reaction() - v2(0.0, 30.0)).norm(), 0.0, 1e-12);
}

TEST(NearestMaterialPoint, NothingWithinReachIsEmpty) {
    const SolidParticles p = plate();
    EXPECT_TRUE(nearestMaterialPoint(p, v2(0.3, 0.3), 0.01, 0.01).empty());
    EXPECT_EQ(nearestMaterialPoint(p, v2(0.095, 0.015), 0.01, 0.01).size(), 1u);
}

TEST(ExternalLoads, EvaluatingTheLoadedParticlesOnlyGivesEvaluatesField) {
    // The coupled sub-steps reset and sum only the particles some load writes to: through a
    // ramp and a line that goes taut and slack again, the field equals a full evaluation's.
    SolidParticles p = plate();
    ExternalLoads all;
    Field<Index> corner = nearestMaterialPoint(p, v2(0.005, 0.005), 0.01, 0.01);
    all.add(std::make_unique<MooringLine>(corner, v2(-0.5, 0.005), 200.0, 0.6));
    all.add(std::make_unique<PointLoad>(nearestMaterialPoint(p, v2(0.05, 0.01), 0.01, 0.01),
                                        v2(0.0, -30.0), 2.0));
    all.add(std::make_unique<PointLoad>(corner, v2(5.0, 0.0), 0.0)); // shares the corner
    ASSERT_EQ(all.particles().size(), 5u);                           // ascending, the corner once
    EXPECT_TRUE(std::is_sorted(all.particles().begin(), all.particles().end()));
    Field<Vec> sparse, full;
    const Real shifts[] = {0.0, 0.2, 0.2, -0.4, 0.0}; // slack, taut, taut, slack, slack
    for (int k = 0; k < 5; ++k) {
        for (Vec& x : p.position)
            x[0] += shifts[k];
        all.evaluateLoaded(0.5 * k, p, sparse);
        all.evaluate(0.5 * k, p, full);
        ASSERT_EQ(sparse.size(), p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
            EXPECT_EQ(sparse[i], full[i]) << "evaluation " << k << ", particle " << i;
    }
}
