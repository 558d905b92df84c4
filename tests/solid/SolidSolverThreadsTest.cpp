// The solid step gives bit-for-bit the same particles on one thread and on two (the project's
// promise for any thread count), and the team-built neighbour list is NeighbourList's.
#include "GatePlate.hpp"
#include "SolidBytes.hpp"
#include "core/CellGrid.hpp"
#include "core/NeighbourList.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"
#include "solid/TeamPairList.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

using namespace floe;
using floe::test::expectBitIdentical;

namespace {

// The elastic gate's plate (5 mm x 85 mm, clamped over its top 6 mm) with 8 particles through
// the thickness: 1088 particles, enough for the step to run on a team (SolidSolver.cpp,
// kParallelMin). Random velocities make
// the particles cross cells and change neighbours during the run.
SolidSolver gatePlate(const SolidParameters& parameters) {
    using floe::test::GatePlate;
    const Real dx = GatePlate::dx;
    const ElasticMaterial material = GatePlate::material();
    SolidParticles particles = GatePlate::particles();
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (!particles.clamped[i])
            for (int d = 0; d < kDim; ++d)
                particles.velocity[i][d] = 0.2 * u(rng);
    return SolidSolver(std::move(particles), material, dx, parameters);
}

// Run `steps` steps on `threads` threads with gravity and an external force on every particle
// (ThreadPolicy::Team, so that a busy machine does not make the solver fall back to one thread).
SolidParticles run(const SolidParameters& parameters, int threads, int steps,
                   SolidSolver::ThreadPolicy policy = SolidSolver::ThreadPolicy::Team) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    SolidSolver solver = gatePlate(parameters);
    solver.setThreadPolicy(policy);
    Field<Vec> force(solver.particles().size(), Vec::Zero());
    for (std::size_t i = 0; i < force.size(); ++i) {
        force[i][0] = 1.0e-3 * static_cast<Real>(i % 7);
        force[i][kUp] = -2.0e-3 * static_cast<Real>(i % 5);
    }
    const Real dt = solver.stableTimeStep();
    for (int k = 0; k < steps; ++k) {
        solver.step(dt, force);
        if (policy == SolidSolver::ThreadPolicy::Team) {
            EXPECT_EQ(solver.lastTeamSize(), threads);
        }
    }
    omp_set_num_threads(before);
    return solver.particles();
}

SolidParameters withEverything(MomentumForm form) {
    SolidParameters p;
    p.momentumForm = form;
    p.alpha = 0.5;
    p.beta = 0.5;
    p.artificialStressEpsilon = 0.3;
    p.gravity[kUp] = -9.81;
    return p;
}

} // namespace

TEST(SolidSolverThreads, TotalLagrangianIsBitIdenticalOnOneAndTwoThreads) {
    SolidParameters p = withEverything(MomentumForm::TotalLagrangian);
    p.hourglassStiffness = 0.05;
    expectBitIdentical(run(p, 1, 50), run(p, 2, 50));
    // The default parameters (no artificial stress: separating pairs are skipped).
    SolidParameters plain;
    plain.alpha = 0.1;
    plain.gravity[kUp] = -9.81;
    expectBitIdentical(run(plain, 1, 50), run(plain, 2, 50));
    // The default policy switches between one thread and the team as they time: the same bits.
    expectBitIdentical(run(plain, 1, 200), run(plain, 2, 200, SolidSolver::ThreadPolicy::Adaptive));
}

TEST(SolidSolverThreads, UpdatedLagrangianFormsAreBitIdenticalOnOneAndTwoThreads) {
    SolidParameters z19 = withEverything(MomentumForm::Z19);
    z19.xsph = 0.3;
    expectBitIdentical(run(z19, 1, 50), run(z19, 2, 50));
    z19.velocityGradient = VelocityGradient::KernelCorrected;
    expectBitIdentical(run(z19, 1, 50), run(z19, 2, 50));
    const SolidParameters adjoint = withEverything(MomentumForm::SfdiAdjoint);
    expectBitIdentical(run(adjoint, 1, 50), run(adjoint, 2, 50));
}

TEST(SolidSolverThreads, EnergiesDoNotDependOnTheThreadCount) {
    SolidParameters p = withEverything(MomentumForm::TotalLagrangian);
    Real e[2][3];
    for (int t = 1; t <= 2; ++t) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(t);
        SolidSolver s = gatePlate(p);
        s.setThreadPolicy(SolidSolver::ThreadPolicy::Team);
        for (int k = 0; k < 20; ++k)
            s.step(s.stableTimeStep());
        e[t - 1][0] = s.kineticEnergy();
        e[t - 1][1] = s.elasticEnergy();
        e[t - 1][2] = s.gravityPotentialEnergy();
        omp_set_num_threads(before);
    }
    for (int k = 0; k < 3; ++k)
        EXPECT_EQ(std::memcmp(&e[0][k], &e[1][k], sizeof(Real)), 0) << "energy " << k;
}

TEST(TeamPairList, GivesNeighbourListsListsOnOneThreadAndOnATeam) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<Real> u(0.0, 1.0);
    Field<Vec> points(3000);
    for (Vec& x : points)
        for (int d = 0; d < kDim; ++d)
            x[d] = u(rng);
    const Real radius = 0.04;
    CellGrid grid;
    grid.build(points, radius);
    NeighbourList reference;
    reference.buildSelf(points, grid, radius);
    for (int threads : {1, 2, 3}) {
        TeamPairList list;
        list.prepare(threads, points.size());
#pragma omp parallel num_threads(threads)
        list.buildSelf(points, grid, radius);
        ASSERT_EQ(list.size(), reference.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto a = list.of(i), b = reference.of(i);
            ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()))
                << "point " << i << ", " << threads << " threads";
        }
    }
}
