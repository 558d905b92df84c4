/// The interface springs (CoupledStepper::setInterfaceStiffness): off changes nothing; on, each
/// solid particle's stiffness is β ρ_f V_i w_i / τ² with w_i its kernel share in water, the
/// springs oppose the solid's departure from the dummy layer's path, count in the momentum
/// imbalance, and raise the sub-steps when they are stiff; with their reaction the water gets
/// their impulse back, to the right particles across a re-sort of the fluid's store.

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

namespace {

Vec solidMomentum(const SolidParticles& s) {
    Vec p = Vec::Zero();
    for (std::size_t i = 0; i < s.size(); ++i)
        p += s.mass[i] * s.velocity[i];
    return p;
}

/// The blob against the block (BlobAgainstBlock's re-sort interval and spin) with springs.
struct SprungBlob : BlobAgainstBlock {
    CoupledStepper stepper;
    SprungBlob(bool reaction, int reorder, Real spin = 0.0)
        : BlobAgainstBlock(reorder, spin),
          stepper(fluid, solid, makeScheme("zhang2019"), 1.0, false) {
        stepper.setInterfaceStiffness(20.0);
        stepper.setSpringReaction(reaction);
        stepper.initialise();
    }
};

} // namespace

TEST(InterfaceSprings, TheirReactionOnTheWaterKeepsTheMomentumExact) {
    // No gravity, no walls: water and block together keep their momentum (zero) when the
    // interface is exact. The springs alone break that; with their reaction it holds to
    // round-off at every step, and the block moves exactly as without the reaction.
    SprungBlob alone(false, 0), paired(true, 0);
    const Real dt = alone.fluid.stableTimeStep();
    Real loadScale = 0.0;
    for (int k = 0; k < 5; ++k) {
        const CoupledStepReport ra = alone.stepper.step(dt), rb = paired.stepper.step(dt);
        ASSERT_GT(rb.springOnSolid.norm(), 1e-3 * rb.loadOnSolid.norm());
        loadScale = std::max(loadScale, rb.loadOnSolid.norm() * dt);
        EXPECT_LT(rb.momentumImbalance, 1e-12 * loadScale) << k;
        EXPECT_GT(ra.momentumImbalance, 1e-3 * loadScale) << k;
        const Vec total =
            momentum(paired.fluid.particles()) + solidMomentum(paired.solid.particles());
        EXPECT_LT(total.norm(), 1e-12 * loadScale) << k;
        const Vec without =
            momentum(alone.fluid.particles()) + solidMomentum(alone.solid.particles());
        EXPECT_GT(without.norm(), 1e-4 * loadScale) << k;
    }
    // The first step's block is the same: the reaction reaches the water after the sub-steps.
    SprungBlob a(false, 0), b(true, 0);
    a.stepper.step(dt);
    b.stepper.step(dt);
    for (std::size_t i = 0; i < a.solid.particles().size(); ++i)
        EXPECT_EQ(a.solid.particles().position[i], b.solid.particles().position[i]) << i;
}

TEST(InterfaceSprings, TheirReactionFindsItsParticlesAfterTheFluidIsResorted) {
    // Two copies, the same but for one re-sorting its store at the end of step 40 (the other
    // never after its start): until then they are the same bit for bit, and in step 40 the
    // reaction reaches the water after the re-sort. Found by their original ids, the particles
    // of both must then have the same velocities bit for bit: the impulses went to the particles
    // they were weighted for, not to those that took their places in the store.
    const int steps = 40;
    SprungBlob still(true, 0, 15.0), sorted(true, steps, 15.0);
    const Real dt = still.fluid.stableTimeStep();
    const long long sorts = sorted.fluid.reorders();
    for (int k = 0; k < steps; ++k) {
        const CoupledStepReport r = still.stepper.step(dt);
        sorted.stepper.step(dt);
        ASSERT_GT(r.springOnSolid.norm(), 0.0);
    }
    ASSERT_EQ(sorted.fluid.reorders(), sorts + 1);
    const FluidParticles &a = still.fluid.particles(), &b = sorted.fluid.particles();
    std::vector<std::size_t> indexOf(a.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        indexOf[static_cast<std::size_t>(still.fluid.ids()[k])] = k;
    std::size_t moved = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
        const std::size_t j = indexOf[static_cast<std::size_t>(sorted.fluid.ids()[k])];
        EXPECT_EQ(b.velocity[k], a.velocity[j]) << k;
        moved += (j != k);
    }
    EXPECT_GT(moved, 0u); // the re-sort did change the order
}
