/// The interface springs (CoupledStepper::setInterfaceStiffness): off changes nothing; on, each
/// solid particle's stiffness is β ρ_f V_i w_i / τ² with w_i its kernel share in water, the
/// springs oppose the solid's departure from the dummy layer's path, count in the momentum
/// imbalance, and raise the sub-steps when they are stiff.

#include "CouplingFixtures.hpp"
#include "coupling/CoupledStepper.hpp"
#include "coupling/SchemeTable.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe;
using namespace floe::test;

namespace {

/// Two copies of the blob against the block: one stepped without springs, one with β.
struct PlainAndSprung {
    BlobAgainstBlock a, b;
    CoupledStepper plain{a.fluid, a.solid, makeScheme("zhang2019"), 1.0, false};
    CoupledStepper sprung{b.fluid, b.solid, makeScheme("zhang2019"), 1.0, false};
    explicit PlainAndSprung(Real beta) {
        sprung.setInterfaceStiffness(beta);
        plain.initialise();
        sprung.initialise();
    }
};

} // namespace

TEST(InterfaceSprings, OffIsBitForBitTheStepWithout) {
    PlainAndSprung p(0.0);
    const BlobAgainstBlock &a = p.a, &b = p.b;
    CoupledStepper &plain = p.plain, &off = p.sprung;
    const Real dt = a.fluid.stableTimeStep();
    for (int k = 0; k < 5; ++k) {
        const CoupledStepReport ra = plain.step(dt), rb = off.step(dt);
        EXPECT_EQ(ra.momentumImbalance, rb.momentumImbalance);
        EXPECT_EQ(rb.springOnSolid, Vec::Zero());
    }
    for (std::size_t i = 0; i < a.solid.particles().size(); ++i) {
        EXPECT_EQ(a.solid.particles().position[i], b.solid.particles().position[i]) << i;
        EXPECT_EQ(a.solid.particles().velocity[i], b.solid.particles().velocity[i]) << i;
    }
    EXPECT_TRUE(off.springStiffness().empty());
}

TEST(InterfaceSprings, StiffnessIsTheWettedShareOfTheWatersStiffness) {
    BlobAgainstBlock blob;
    CoupledStepper stepper(blob.fluid, blob.solid, makeScheme("zhang2019"), 1.0, false);
    const Real beta = 20.0;
    stepper.setInterfaceStiffness(beta);
    stepper.initialise();
    // The springs of a step are those of the solid and fluid at its start.
    const SolidParticles s0 = blob.solid.particles();
    const FluidParticles f0 = blob.fluid.particles();
    const Real tau = blob.fluid.acousticTimeScale();
    stepper.step(blob.fluid.stableTimeStep());
    const Field<Real>& k = stepper.springStiffness();
    ASSERT_EQ(k.size(), s0.size());
    const WendlandC2& W = blob.fluid.kernel();
    std::size_t wet = 0, dry = 0;
    for (std::size_t i = 0; i < s0.size(); ++i) {
        Real w = 0.0; // by brute force over every fluid particle
        for (std::size_t j = 0; j < f0.size(); ++j)
            w += f0.mass[j] / f0.density[j] * W.W((s0.position[i] - f0.position[j]).norm());
        const Real expected = beta * 1000.0 * s0.volume(i) * w / (tau * tau);
        EXPECT_NEAR(k[i], expected, 1e-9 * (1.0 + expected)) << i;
        (w > 0.0 ? wet : dry) += 1;
    }
    // The block is 8 particles deep, the water's kernel reaches 2 h_f = 3 cm = 6 of them.
    EXPECT_GT(wet, 0u);
    EXPECT_GT(dry, 0u);
}

TEST(InterfaceSprings, OpposeTheDepartureAndCountInTheMomentumImbalance) {
    // The blob is compressed by 1 %, so its pressure pushes the block (+x) from rest. The dummy
    // layer's path in the first step is the block at rest, so the block's departure is +x and
    // the springs pull back; the load itself is the same (the fluid steps first).
    PlainAndSprung p(20.0);
    const BlobAgainstBlock &a = p.a, &b = p.b;
    const Real dt = a.fluid.stableTimeStep();
    CoupledStepper &plain = p.plain, &sprung = p.sprung;
    const CoupledStepReport ra = plain.step(dt), rb = sprung.step(dt);
    ASSERT_GT(ra.loadOnSolid.x(), 0.0);
    EXPECT_EQ(ra.loadOnSolid, rb.loadOnSolid);
    EXPECT_LT(rb.springOnSolid.x(), 0.0);
    EXPECT_LT(rb.springOnSolid.norm(), rb.loadOnSolid.norm());
    Real shiftPlain = 0.0, shiftSprung = 0.0;
    for (std::size_t i = 0; i < a.solid.particles().size(); ++i) {
        shiftPlain +=
            a.solid.particles().position[i].x() - a.solid.particles().initialPosition[i].x();
        shiftSprung +=
            b.solid.particles().position[i].x() - b.solid.particles().initialPosition[i].x();
    }
    EXPECT_GT(shiftSprung, 0.0);
    EXPECT_LT(shiftSprung, shiftPlain);
    // zhang2019 is momentum-exact without the springs; with them the imbalance is theirs.
    EXPECT_LT(ra.momentumImbalance, 1e-12 * ra.loadOnSolid.norm() * dt);
    EXPECT_NEAR(rb.momentumImbalance, rb.springOnSolid.norm() * dt,
                1e-9 * rb.springOnSolid.norm() * dt);
}

TEST(InterfaceSprings, StiffSpringsRaiseTheSubSteps) {
    BlobAgainstBlock blob;
    CoupledStepper stepper(blob.fluid, blob.solid, makeScheme("zhang2019"), 1.0, false);
    stepper.setInterfaceStiffness(1.0e5);
    stepper.initialise();
    const Real dt = blob.fluid.stableTimeStep();
    const int own = stepper.subStepsFor(dt);
    const CoupledStepReport r = stepper.step(dt);
    Real omega = 0.0;
    for (std::size_t i = 0; i < blob.solid.particles().size(); ++i)
        omega = std::max(omega,
                         std::sqrt(stepper.springStiffness()[i] / blob.solid.particles().mass[i]));
    EXPECT_GT(r.subSteps, own);
    EXPECT_LE(omega * dt / r.subSteps, 0.5);
    EXPECT_GT(omega * dt / (r.subSteps - 1), 0.5);
}
