// Verlet lists for the solid (SolidParameters::neighbourSkin > 0): the lists hold every pair
// within the support whenever a sum reads them, and the results do not depend on the skin, on
// when the lists were rebuilt, on the thread count or on a restart; against the rebuild at
// every step (skin 0) they differ by the summation order only.
#include "GatePlate.hpp"
#include "SolidBytes.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

using namespace floe;
using floe::test::expectBitIdentical;

namespace {

// The elastic gate's plate with 8 particles through the thickness (1088 particles, enough for
// a team). The particles are moved off the lattice by up to 0.15 dx, so that pair distances
// lie anywhere near the support radius and the particles' small vibrations carry pairs across
// it; the free part sways at up to 1 m/s (zero at the clamp), so that the lists must be rebuilt
// every few tens of steps at a 2 % skin; random velocities of 0.2 m/s on top; gravity and a
// force on every particle.
SolidSolver gatePlate(const SolidParameters& parameters, Real sway = 1.0, Real squeeze = 0.0) {
    using floe::test::GatePlate;
    const Real height = GatePlate::height, dx = GatePlate::dx;
    const ElasticMaterial material = GatePlate::material();
    SolidParticles particles = GatePlate::particles();
    std::mt19937 rng(11);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (particles.clamped[i]) continue;
        for (int d = 0; d < kDim; ++d) {
            particles.position[i][d] += 0.15 * dx * u(rng);
            particles.velocity[i][d] = 0.2 * u(rng);
        }
        particles.velocity[i][0] += sway * (1.0 - particles.position[i][kUp] / height);
        particles.velocity[i][kUp] += particles.position[i][kUp] < 0.04 ? squeeze : -squeeze;
    }
    return SolidSolver(std::move(particles), material, dx, parameters);
}

Field<Vec> forceOn(std::size_t n) {
    Field<Vec> force(n, Vec::Zero());
    for (std::size_t i = 0; i < n; ++i) {
        force[i][0] = 1.0e-3 * static_cast<Real>(i % 7);
        force[i][kUp] = -2.0e-3 * static_cast<Real>(i % 5);
    }
    return force;
}

SolidParameters withSkin(SolidParameters p, Real skin) {
    p.neighbourSkin = skin;
    return p;
}

SolidParameters totalLagrangian() {
    SolidParameters p;
    p.alpha = 0.1;
    p.gravity[kUp] = -9.81;
    return p;
}

SolidParameters z19Everything() {
    SolidParameters p;
    p.momentumForm = MomentumForm::Z19;
    p.alpha = 0.5;
    p.beta = 0.5;
    p.artificialStressEpsilon = 0.3;
    p.xsph = 0.3;
    p.gravity[kUp] = -9.81;
    return p;
}

struct RunResult {
    SolidParticles particles;
    long long listBuilds = 0;
};

RunResult run(const SolidParameters& parameters, int threads, int steps,
              SolidSolver::ThreadPolicy policy = SolidSolver::ThreadPolicy::Team) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    SolidSolver solver = gatePlate(parameters);
    solver.setThreadPolicy(policy);
    const Field<Vec> force = forceOn(solver.particles().size());
    const Real dt = solver.stableTimeStep();
    for (int k = 0; k < steps; ++k)
        solver.step(dt, force);
    omp_set_num_threads(before);
    return {solver.particles(), solver.listBuilds()};
}

} // namespace

TEST(SolidVerletList, HoldsEveryPairWithinTheSupportAfterEachStep) {
    // The halves below and above y = 40 mm squeezed together at 0.5 m/s each: the compression
    // (strain about v/c = 0.4 %) brings pairs within the support from beyond the list radius
    // of a 0.2 % skin (3.3 µm); lists that are never rebuilt miss one (pair 837–851 by step 125).
    // (The criterion is conservative: at twice or four times half the skin none is missed here; the
    // next test, whose sums would see a missed pair, catches those.)
    SolidSolver solver = gatePlate(withSkin(totalLagrangian(), 0.002), 0.0, 0.5);
    const Field<Vec> force = forceOn(solver.particles().size());
    const Real support = solver.kernel().support();
    const std::size_t n = solver.particles().size();
    for (int k = 0; k < 300; ++k) {
        solver.step(solver.stableTimeStep(), force);
        const auto& x = solver.particles().position;
        // every particle every 25 steps, those near the squeezed line at every step
        const bool all = k % 25 == 24;
        for (std::size_t i = 0; i < n; ++i) {
            if (!all && std::abs(x[i][kUp] - 0.04) > 0.004) continue;
            const auto nb = solver.neighbours().of(i);
            ASSERT_TRUE(std::is_sorted(nb.begin(), nb.end())) << "particle " << i;
            for (std::size_t j = 0; j < n; ++j) {
                if (j == i || (x[i] - x[j]).norm() >= support) continue;
                ASSERT_TRUE(std::binary_search(nb.begin(), nb.end(), static_cast<Index>(j)))
                    << "step " << k + 1 << ": pair (" << i << ", " << j << ") missing";
            }
        }
    }
    // the lists were rebuilt, but not at every step
    EXPECT_GT(solver.listBuilds(), 2);
    EXPECT_LT(solver.listBuilds(), 300);
}

TEST(SolidVerletList, ResultsDoNotDependOnTheSkinOrWhenTheListsWereRebuilt) {
    for (const SolidParameters& p : {totalLagrangian(), z19Everything()}) {
        const RunResult tight = run(withSkin(p, 0.02), 1, 150);
        const RunResult wide = run(withSkin(p, 1.0), 1, 150);
        EXPECT_GT(tight.listBuilds, wide.listBuilds + 2); // rebuilt at different steps
        expectBitIdentical(tight.particles, wide.particles);
    }
}

TEST(SolidVerletList, IsRebuiltForTheMidStepPositionsToo) {
    // One step with a large force on one particle moves its mid-step position (which the
    // drift's sums read) 0.3 mm towards its neighbours: with a 2 % skin (32 µm) only a list
    // rebuilt at the mid-step positions holds the pairs it comes within the support of.
    auto kicked = [](Real skin) {
        SolidSolver solver = gatePlate(withSkin(totalLagrangian(), skin), 0.0);
        Field<Vec> force = forceOn(solver.particles().size());
        const Real dt = solver.stableTimeStep();
        for (int k = 0; k < 20; ++k)
            solver.step(dt, force);
        const std::size_t hit = 500;
        // mid-step displacement ≈ ¼ dt² F/m
        force[hit][0] = 4.0 * 3.0e-4 * solver.particles().mass[hit] / (dt * dt);
        solver.step(dt, force);
        return RunResult{solver.particles(), solver.listBuilds()};
    };
    expectBitIdentical(kicked(0.02).particles, kicked(1.0).particles);
}

TEST(SolidVerletList, IsBitIdenticalOnOneAndTwoThreads) {
    const SolidParameters p = withSkin(totalLagrangian(), 0.05);
    const RunResult one = run(p, 1, 100);
    expectBitIdentical(one.particles, run(p, 2, 100).particles);
    expectBitIdentical(one.particles,
                       run(p, 2, 100, SolidSolver::ThreadPolicy::Adaptive).particles);
    const SolidParameters z = withSkin(z19Everything(), 0.05);
    expectBitIdentical(run(z, 1, 50).particles, run(z, 2, 50).particles);
}

TEST(SolidVerletList, DiffersFromTheRebuildAtEveryStepByRoundOffOnly) {
    const RunResult verlet = run(withSkin(totalLagrangian(), 0.05), 1, 100);
    const RunResult every = run(totalLagrangian(), 1, 100);
    EXPECT_EQ(every.listBuilds, 101); // the first evaluation and one per step
    Real dx = 0.0, dv = 0.0;
    for (std::size_t i = 0; i < verlet.particles.size(); ++i) {
        dx = std::max(dx, (verlet.particles.position[i] - every.particles.position[i]).norm());
        dv = std::max(dv, (verlet.particles.velocity[i] - every.particles.velocity[i]).norm());
    }
    // 100 steps of about 2 µs at up to 1 m/s: displacements of ~2e-4 m; round-off is ~1e-18 m
    EXPECT_LT(dx, 1e-14);
    EXPECT_LT(dv, 1e-8);
}

TEST(SolidVerletList, RestoreContinuesBitForBit) {
    const SolidParameters p = withSkin(totalLagrangian(), 0.05);
    SolidSolver a = gatePlate(p);
    const Field<Vec> force = forceOn(a.particles().size());
    const Real dt = a.stableTimeStep();
    for (int k = 0; k < 60; ++k)
        a.step(dt, force);
    const SolidSolverState mid = a.state();
    for (int k = 0; k < 60; ++k)
        a.step(dt, force);
    SolidSolver b = gatePlate(p);
    b.restore(mid);
    for (int k = 0; k < 60; ++k)
        b.step(dt, force);
    expectBitIdentical(a.particles(), b.particles());
}

TEST(SolidVerletList, SkinOutOfRangeIsRefused) {
    SolidParameters p;
    p.neighbourSkin = -0.1;
    EXPECT_THROW(p.validate(), InputError);
    p.neighbourSkin = 1.5;
    EXPECT_THROW(p.validate(), InputError);
}
