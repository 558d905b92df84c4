// PlateLattice: the reference pairs' sums by lattice slot (SolidSolver::setPlateLattice).
// Checked: which solids are laid out (plates apart, not plates that touch or particles out of
// the builder's order); the lattice's motion, stress and density are the pair lists' to
// round-off on the gate plate and on a free floe under load; bit for bit on one and two
// threads and across a restart; not used with XSPH or hourglass control.
#include "solid/PlateLattice.hpp"
#include "GatePlate.hpp"
#include "SolidBytes.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <utility>

using namespace floe;
using floe::test::expectBitIdentical;

namespace {

SolidParticles join(SolidParticles a, const SolidParticles& b) {
    a.append(b);
    return a;
}

SolidParticles plate(Real x0, Real y0, Real x1, Real y1, Real dx) {
    return PlateBuilder::rectangle(Vec(x0, y0), Vec(x1, y1), dx, 500.0);
}

SolidParameters referenceParameters(Real kappa) {
    SolidParameters p;
    p.kappa = kappa;
    p.pairs = SolidPairs::Reference;
    p.gravity[kUp] = -9.81;
    return p;
}

SolidSolver solverOf(SolidParticles particles, Real dx, Real kappa = 1.0) {
    return SolidSolver(std::move(particles), ElasticMaterial(500.0e6, 0.3, 500.0), dx,
                       referenceParameters(kappa));
}

// The gate plate swaying and squeezed (GatePlate::swaying, as in SolidReferencePairsTest),
// `steps` steps under GatePlate::stepUnderLoad on `threads` threads.
SolidParticles gateRun(bool lattice, int steps, int threads = 1) {
    using floe::test::GatePlate;
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    SolidSolver solver = GatePlate::swaying(SolidPairs::Reference, 0.5, 0.5);
    solver.setThreadPolicy(SolidSolver::ThreadPolicy::Team);
    solver.setPlateLattice(lattice);
    EXPECT_EQ(solver.usesPlateLattice(), lattice);
    GatePlate::stepUnderLoad(solver, steps);
    omp_set_num_threads(before);
    return solver.particles();
}

// Largest differences between two runs, against the largest displacement and stress.
struct Gap {
    Real position = 0.0, displacement = 0.0, stress = 0.0, stressScale = 0.0, density = 0.0;
};
Gap gapOf(const SolidParticles& a, const SolidParticles& b) {
    Gap g;
    for (std::size_t i = 0; i < a.size(); ++i) {
        g.position = std::max(g.position, (a.position[i] - b.position[i]).norm());
        g.displacement = std::max(g.displacement, (a.position[i] - a.initialPosition[i]).norm());
        g.stress = std::max(g.stress, (a.stress[i] - b.stress[i]).norm());
        g.stressScale = std::max(g.stressScale, a.stress[i].norm());
        g.density = std::max(g.density, std::abs(a.density[i] - b.density[i]) / a.density[i]);
    }
    return g;
}

} // namespace

TEST(PlateLattice, LaysOutPlatesApartButNotPlatesThatTouch) {
    const Real dx = 0.0025;
    // one plate, 4 layers, h = dx: the 8 neighbours (the axis neighbours at 2 dx = 2h are
    // outside the support, or on its edge with W = 0 and in the list by round-off: 12 slots)
    SolidSolver one = solverOf(plate(0.0, 0.0, 0.1, 0.01, dx), dx);
    EXPECT_TRUE(one.usesPlateLattice());
    // two plates apart: one block each
    SolidSolver two =
        solverOf(join(plate(0.0, 0.0, 0.1, 0.01, dx), plate(0.2, 0.0, 0.25, 0.005, dx)), dx);
    EXPECT_TRUE(two.usesPlateLattice());
    // two plates that touch (pairs between them): the pair lists
    SolidSolver touching =
        solverOf(join(plate(0.0, 0.0, 0.1, 0.01, dx), plate(0.1, 0.0, 0.15, 0.005, dx)), dx);
    EXPECT_FALSE(touching.usesPlateLattice());
    // the particles of one plate in another order: the pair lists
    SolidParticles shuffled = plate(0.0, 0.0, 0.1, 0.01, dx);
    std::swap(shuffled.position[3], shuffled.position[50]);
    std::swap(shuffled.initialPosition[3], shuffled.initialPosition[50]);
    EXPECT_FALSE(solverOf(std::move(shuffled), dx).usesPlateLattice());
    // h = 1.3 dx: 20 slots
    EXPECT_TRUE(solverOf(plate(0.0, 0.0, 0.1, 0.01, dx), dx, 1.3).usesPlateLattice());
}

TEST(PlateLattice, BlocksAndSlots) {
    const Real dx = 0.0025;
    const SolidParticles p = join(plate(0.0, 0.0, 0.1, 0.01, dx), plate(0.2, 0.0, 0.25, 0.005, dx));
    CellGrid grid;
    const Real support = 2.6 * dx; // h = 1.3 dx
    grid.build(p.position, support);
    NeighbourList list;
    list.buildSelf(p.position, grid, support);
    const Field<Vec> weight(list.pairCount(), Vec::Zero());
    PlateLattice lattice;
    ASSERT_TRUE(lattice.build(p.position, list, weight, weight, dx));
    EXPECT_EQ(lattice.blockCount(), 2u);
    EXPECT_EQ(lattice.slotCount(), 20u); // |(a, b)| < 2.6: 4 + 4 + 4 + 8
    EXPECT_EQ(lattice.size(), p.size());
    // the wrong spacing: no lattice
    EXPECT_FALSE(lattice.build(p.position, list, weight, weight, 0.9 * dx));
    EXPECT_FALSE(lattice.active());
}

// The floe plate at h_s = dx_s: its lists reach (±2, 0) and (0, ±2), at the support radius,
// where g⁰ is 1e-52 (q = r/h a round-off below 2), so F and Ḟ sum over 8 of the 12 slots (the
// momentum's viscosity over all 12); the free-floe test below ties the result to the pair
// lists'. Every slot of the gate plate (h = 1.3 dx) carries weight: it keeps its 20.
TEST(PlateLattice, GradientSumsSkipTheSlotsWithoutWeights) {
    const Real dx = 0.0025;
    SolidSolver floe = solverOf(plate(1.0, 0.245, 1.3, 0.255, dx), dx);
    floe.setPlateLattice(true);
    floe.step(floe.stableTimeStep(), {});
    ASSERT_TRUE(floe.usesPlateLattice());
    EXPECT_EQ(floe.plateLattice().slotCount(), 12u);
    EXPECT_EQ(floe.plateLattice().gradientSlotCount(), 8u);
    SolidSolver gate = floe::test::GatePlate::swaying(SolidPairs::Reference, 0.5, 0.5);
    gate.setPlateLattice(true);
    gate.step(gate.stableTimeStep(), {});
    ASSERT_TRUE(gate.usesPlateLattice());
    EXPECT_EQ(gate.plateLattice().gradientSlotCount(), gate.plateLattice().slotCount());
}

// The same terms in another order: the motion agrees with the pair lists' to round-off over
// 300 steps of a plate that sways, is squeezed, loaded and clamped. Seen failing (gaps of the
// order of the motion itself) with the back weights g⁰_ji swapped for g⁰_ij.
TEST(PlateLattice, MovesAsThePairListsDo) {
    const SolidParticles list = gateRun(false, 300), lattice = gateRun(true, 300);
    const Gap g = gapOf(list, lattice);
    ASSERT_GT(g.displacement, 1.0e-4);
    EXPECT_LT(g.position, 1.0e-9 * g.displacement) << g.position << " of " << g.displacement;
    EXPECT_LT(g.stress, 1.0e-8 * g.stressScale) << g.stress << " of " << g.stressScale;
    EXPECT_LT(g.density, 1.0e-12);
}

// Free floes of three plates apart, under gravity and a load on their bottom rows: the lattice
// of three blocks against the pair lists. The third plate is two particles wide, so that a
// slot that wraps to the next row (i + 1 from the row's end) lands within the support: seen
// failing there with the viscosity of the pairs that are not in the list left in.
TEST(PlateLattice, FreeFloesMoveAsThePairListsDo) {
    const Real dx = 0.0025;
    auto runOf = [&](bool lattice) {
        SolidSolver solver = solverOf(
            join(join(plate(1.0, 0.245, 1.3, 0.255, dx), plate(1.4, 0.245, 1.5, 0.2525, dx)),
                 plate(1.6, 0.245, 1.6 + 2 * dx, 0.255, dx)),
            dx);
        solver.setPlateLattice(lattice);
        EXPECT_EQ(solver.usesPlateLattice(), lattice);
        Field<Vec> load(solver.particles().size(), Vec::Zero());
        for (std::size_t i = 0; i < load.size(); ++i) {
            const Vec& x = solver.particles().position[i];
            if (x[kUp] < 0.245 + dx) load[i][kUp] = 1000.0 * 9.81 * 0.006 * dx * (1.0 + x[0]);
        }
        for (int k = 0; k < 400; ++k)
            solver.step(solver.stableTimeStep(), load);
        return solver.particles();
    };
    const SolidParticles list = runOf(false), lattice = runOf(true);
    const Gap g = gapOf(list, lattice);
    ASSERT_GT(g.displacement, 1.0e-7);
    EXPECT_LT(g.position, 1.0e-8 * g.displacement) << g.position << " of " << g.displacement;
    EXPECT_LT(g.stress, 1.0e-8 * g.stressScale) << g.stress << " of " << g.stressScale;
}

TEST(PlateLattice, IsBitIdenticalOnOneAndTwoThreads) {
    expectBitIdentical(gateRun(true, 100, 1), gateRun(true, 100, 2));
}

TEST(PlateLattice, RestoreContinuesBitForBit) {
    using floe::test::GatePlate;
    auto make = [] {
        SolidParameters p;
        p.alpha = 0.1;
        p.pairs = SolidPairs::Reference;
        SolidParticles particles = GatePlate::particles();
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (!particles.clamped[i]) particles.velocity[i][0] = 0.3;
        return SolidSolver(std::move(particles), GatePlate::material(), GatePlate::dx, p);
    };
    SolidSolver a = make();
    const Real dt = a.stableTimeStep();
    for (int k = 0; k < 40; ++k)
        a.step(dt);
    const SolidSolverState s = a.state();
    for (int k = 0; k < 40; ++k)
        a.step(dt);
    SolidSolver b = make();
    b.restore(s);
    for (int k = 0; k < 40; ++k)
        b.step(dt);
    ASSERT_TRUE(b.usesPlateLattice());
    expectBitIdentical(a.particles(), b.particles());
}

TEST(PlateLattice, NotUsedWithXsphOrHourglassControl) {
    const Real dx = 0.0025;
    SolidParameters p = referenceParameters(1.0);
    p.xsph = 0.5;
    const ElasticMaterial m(500.0e6, 0.3, 500.0);
    EXPECT_FALSE(SolidSolver(plate(0.0, 0.0, 0.1, 0.01, dx), m, dx, p).usesPlateLattice());
    p.xsph = 0.0;
    p.hourglassStiffness = 0.1;
    EXPECT_FALSE(SolidSolver(plate(0.0, 0.0, 0.1, 0.01, dx), m, dx, p).usesPlateLattice());
    p.hourglassStiffness = 0.0;
    p.pairs = SolidPairs::Current;
    EXPECT_FALSE(SolidSolver(plate(0.0, 0.0, 0.1, 0.01, dx), m, dx, p).usesPlateLattice());
}

// The watchdog of the lattice's vectorised updates (SolidSolver::firstBad) against the pair
// lists' per-particle one: the squeezed gate plate with densityMax just above 1 stops at the
// same step on the same particle (step 3, particle 506). Seen failing with firstBad reporting no
// particle (the run then went on past the bound).
TEST(PlateLattice, WatchdogStopsWhereThePairListsStop) {
    using floe::test::GatePlate;
    auto stopOf = [](bool lattice) -> std::string {
        SolidParticles p = GatePlate::particles();
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!p.clamped[i]) p.velocity[i][kUp] = p.position[i][kUp] < 0.04 ? 0.5 : -0.5;
        SolidParameters parameters;
        parameters.pairs = SolidPairs::Reference;
        parameters.densityMax = 1.003;
        SolidSolver solver(std::move(p), GatePlate::material(), GatePlate::dx, parameters);
        solver.setPlateLattice(lattice);
        EXPECT_EQ(solver.usesPlateLattice(), lattice);
        const Real dt = solver.stableTimeStep();
        for (int k = 0; k < 2000; ++k) {
            try {
                solver.step(dt);
            } catch (const NumericalError& e) {
                return e.what();
            }
        }
        return "no stop";
    };
    const std::string list = stopOf(false), lattice = stopOf(true);
    EXPECT_NE(list, "no stop");
    EXPECT_NE(list.find("density"), std::string::npos) << list;
    EXPECT_EQ(lattice, list);
}
