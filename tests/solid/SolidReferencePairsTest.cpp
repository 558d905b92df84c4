// SolidPairs::Reference: the total-Lagrangian solid's viscosity over its reference pairs and
// its density from J, with no current-configuration list. Checked: no list is built; the
// density follows the continuity density of the default (SolidPairs::Current) under
// compression; the motion is the default's to a small fraction of the displacement; bit for
// bit on one and two threads and across a restart; refused with the updated-Lagrangian forms.
#include "GatePlate.hpp"
#include "SolidBytes.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

using namespace floe;
using floe::test::expectBitIdentical;

namespace {

// The elastic gate's plate (8 particles through the thickness, 1088 particles: enough for a
// team), clamped at the top, swaying and squeezed (GatePlate::swaying). On the lattice: the
// reference configuration is the initial one either way.
using floe::test::GatePlate;

struct PlateRun {
    SolidParticles start, end;
    long long listBuilds = 0;
};

PlateRun run(SolidPairs pairs, int steps, int threads = 1, Real sway = 0.5, Real squeeze = 0.5,
             SolidSolver::ThreadPolicy policy = SolidSolver::ThreadPolicy::Team, Real alpha = 0.1) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    SolidSolver solver = GatePlate::swaying(pairs, sway, squeeze, alpha);
    solver.setThreadPolicy(policy);
    PlateRun r{solver.particles(), {}, 0};
    GatePlate::stepUnderLoad(solver, steps);
    omp_set_num_threads(before);
    r.end = solver.particles();
    r.listBuilds = solver.listBuilds();
    return r;
}

} // namespace

TEST(SolidReferencePairs, BuildsNoCurrentList) {
    EXPECT_EQ(run(SolidPairs::Reference, 50).listBuilds, 0);
    EXPECT_EQ(run(SolidPairs::Current, 50).listBuilds, 51); // the first evaluation, each step
}

TEST(SolidReferencePairs, DensityIsExactForAnAffineMotion) {
    // A free plate (no clamp, gravity, force or viscosity) at rest in stress, given the
    // velocity field v = D (x − x_c): the first step moves it affinely, x¹ = (I + Δt D) x + b,
    // which the SFDI fit of F reproduces at every particle, corners included, so ρ¹ must be
    // ρ⁰ / det(I + Δt D) to round-off. (The continuity sum is not exact at the free surfaces.)
    const Real width = 0.005, height = 0.02, dx = width / 8;
    const ElasticMaterial material(12.0e6, 0.4, 1100.0);
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    hi[0] = width;
    hi[kUp] = height;
    SolidParticles particles = PlateBuilder::rectangle(lo, hi, dx, material.referenceDensity());
    Mat D = Mat::Zero();
    D(0, 0) = -40.0;
    D(kUp, kUp) = 25.0;
    D(0, kUp) = 10.0;
    const Vec centre = 0.5 * (lo + hi);
    for (std::size_t i = 0; i < particles.size(); ++i)
        particles.velocity[i] = D * (particles.position[i] - centre);
    SolidParameters p;
    p.alpha = 0.0;
    p.pairs = SolidPairs::Reference;
    SolidSolver solver(particles, material, dx, p);
    const Real dt = solver.stableTimeStep();
    solver.step(dt, Field<Vec>(particles.size(), Vec::Zero()));
    const Real expected = 1.0 / (Mat::Identity() + dt * D).determinant();
    Real worst = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const Real rho0 = particles.density[i];
        worst = std::max(worst, std::abs(solver.particles().density[i] / rho0 - expected));
    }
    ASSERT_GT(std::abs(expected - 1.0), 1e-5); // the motion changes the density measurably
    EXPECT_LT(worst, 1e-12) << "expected ratio " << expected;
}

TEST(SolidReferencePairs, DensityFollowsTheContinuityDensityInTheInterior) {
    // 300 steps of the squeeze (0.5 m/s against c_s = 135 m/s: a strain of up to ~0.2 %).
    // Compared away from the free surfaces and the clamp edge (2h), where the continuity sum
    // is consistent; at the surfaces the two differ by up to 40 % of the change (the kernel
    // sum's truncation there; the previous test shows J exact).
    const PlateRun ref = run(SolidPairs::Reference, 300), cur = run(SolidPairs::Current, 300);
    const Real h = 1.3 * 0.005 / 8;
    Real change = 0.0, gap = 0.0;
    for (std::size_t i = 0; i < cur.end.size(); ++i) {
        const Real x = cur.start.position[i][0], y = cur.start.position[i][kUp];
        if (x < 0.1 + 2.0 * h || x > 0.105 - 2.0 * h || y < 2.0 * h || y > 0.079 - 2.0 * h)
            continue;
        change = std::max(change, std::abs(cur.end.density[i] - cur.start.density[i]));
        gap = std::max(gap, std::abs(ref.end.density[i] - cur.end.density[i]));
    }
    ASSERT_GT(change, 1.0); // kg/m³: the squeeze compresses the plate
    // A density left at ρ0 would be a gap of 100 % of the change; measured 5.3 % (2026-12-21).
    EXPECT_LT(gap, 0.10 * change) << "change " << change << " gap " << gap;
}

TEST(SolidReferencePairs, MovesAsTheCurrentPairsDo) {
    const PlateRun ref = run(SolidPairs::Reference, 300), cur = run(SolidPairs::Current, 300);
    Real moved = 0.0, gap = 0.0;
    for (std::size_t i = 0; i < cur.end.size(); ++i) {
        moved = std::max(moved, (cur.end.position[i] - cur.start.position[i]).norm());
        gap = std::max(gap, (ref.end.position[i] - cur.end.position[i]).norm());
    }
    ASSERT_GT(moved, 1e-4);
    EXPECT_LT(gap, 1e-3 * moved) << "moved " << moved << " gap " << gap;
}

TEST(SolidReferencePairs, IsBitIdenticalOnOneAndTwoThreads) {
    const PlateRun one = run(SolidPairs::Reference, 100, 1);
    expectBitIdentical(one.end, run(SolidPairs::Reference, 100, 2).end);
    expectBitIdentical(
        one.end,
        run(SolidPairs::Reference, 100, 2, 0.5, 0.5, SolidSolver::ThreadPolicy::Adaptive).end);
}

TEST(SolidReferencePairs, RestoreContinuesBitForBit) {
    SolidSolver a = GatePlate::swaying(SolidPairs::Reference, 0.5, 0.5);
    const Field<Vec> force(a.particles().size(), Vec::Zero());
    const Real dt = a.stableTimeStep();
    for (int k = 0; k < 60; ++k)
        a.step(dt, force);
    const SolidSolverState mid = a.state();
    for (int k = 0; k < 60; ++k)
        a.step(dt, force);
    SolidSolver b = GatePlate::swaying(SolidPairs::Reference, 0.5, 0.5);
    b.restore(mid);
    for (int k = 0; k < 60; ++k)
        b.step(dt, force);
    expectBitIdentical(a.particles(), b.particles());
}

TEST(SolidReferencePairs, NeedsTheTotalLagrangianForm) {
    SolidParameters p;
    p.pairs = SolidPairs::Reference;
    EXPECT_NO_THROW(p.validate());
    p.momentumForm = MomentumForm::Z19;
    EXPECT_THROW(p.validate(), InputError);
    p.momentumForm = MomentumForm::SfdiAdjoint;
    EXPECT_THROW(p.validate(), InputError);
}

// The viscosity is evaluated once per reference pair and handed to both particles
// (SolidSolver::viscousPairPass). Its share of the acceleration (α = 1 less α = 0) after one
// step of 1e-12 s — so that the positions, and the density the two kinds of pairs compute
// differently, are still those of the lattice, where the current pairs are the reference
// pairs — must be the current pairs' share (which evaluate each pair from both sides) to
// round-off. Seen failing with each pair's term given to the wrong entry, and with its sign
// not flipped.
TEST(SolidReferencePairs, ViscosityEvaluatedOncePerPairMatchesBothSidesEvaluatingIt) {
    const auto acceleration = [](SolidPairs pairs, Real alpha) {
        SolidSolver solver = GatePlate::swaying(pairs, 2.0, 2.0, alpha);
        solver.setThreadPolicy(SolidSolver::ThreadPolicy::One);
        solver.step(1e-12, Field<Vec>(solver.particles().size(), Vec::Zero()));
        return solver.particles().acceleration;
    };
    const Field<Vec> refWith = acceleration(SolidPairs::Reference, 1.0);
    const Field<Vec> refWithout = acceleration(SolidPairs::Reference, 0.0);
    const Field<Vec> curWith = acceleration(SolidPairs::Current, 1.0);
    const Field<Vec> curWithout = acceleration(SolidPairs::Current, 0.0);
    Real largest = 0.0, gap = 0.0;
    for (std::size_t i = 0; i < curWith.size(); ++i) {
        const Vec cur = curWith[i] - curWithout[i], ref = refWith[i] - refWithout[i];
        largest = std::max(largest, cur.norm());
        gap = std::max(gap, (ref - cur).norm());
    }
    ASSERT_GT(largest, 1.0);
    EXPECT_LT(gap, 1e-9 * largest) << "largest " << largest << " gap " << gap;
}
