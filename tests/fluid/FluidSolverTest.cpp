#include "fluid/FluidSolver.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace floe;

namespace {
FluidParticles patch(int n, Real dx) {
    FluidParticles p;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            Vec x = Vec::Zero();
            x[0] = (i + 0.5) * dx;
            x[kUp] = (j + 0.5) * dx;
            p.add(x, 1000.0, 1000.0 * std::pow(dx, kDim));
            // a smooth divergence-free swirl
            const Real L = n * dx;
            p.velocity.back()[0] = 0.05 * std::sin(std::numbers::pi * x[kUp] / L);
            p.velocity.back()[kUp] = 0.05 * std::sin(std::numbers::pi * x[0] / L);
        }
    return p;
}

FluidParameters params(Real dx, Real xsph = 0.1) {
    FluidParameters fp;
    fp.dx = dx;
    fp.soundSpeed = 5.0;
    fp.alpha = 0.05;
    fp.delta = 0.1;
    fp.xsph = xsph;
    fp.reorderInterval = 0;
    return fp;
}

Vec fluidMomentum(const FluidSolver& s) {
    Vec m = Vec::Zero();
    for (std::size_t i = 0; i < s.particles().size(); ++i)
        m += s.particles().mass[i] * s.particles().velocity[i];
    return m;
}

std::vector<Vec> runTo(Real tEnd, int steps) {
    const Real dx = 0.01;
    // XSPH is off: its correction lags one step by design (first order in that small term).
    FluidSolver s(params(dx, 0.0), patch(12, dx));
    s.initialise();
    const Real dt = tEnd / steps;
    for (int k = 0; k < steps; ++k)
        s.step(dt);
    return s.particles().position;
}
} // namespace

TEST(FluidSolver, IntegratorIsSecondOrderInTime) {
    // A free patch with viscosity and the δ-term active: the error against a fine-step
    // reference falls by ≈ 4 when the step halves.
    const Real T = 0.02; // dt = 1e-3 … 2.5e-4 < CFL step (≈ 5e-4 · 0.2 / 0.2)
    const auto ref = runTo(T, 320);
    auto err = [&](int steps) {
        const auto x = runTo(T, steps);
        Real e = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i)
            e = std::max(e, (x[i] - ref[i]).norm());
        return e;
    };
    const Real e1 = err(20), e2 = err(40), e3 = err(80);
    const Real order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
    EXPECT_GT(order1, 1.8) << e1 << " " << e2;
    EXPECT_LT(order1, 2.5) << e1 << " " << e2;
    EXPECT_GT(order2, 1.8) << e2 << " " << e3;
}

TEST(FluidSolver, FreePatchConservesMomentumAndMass) {
    const Real dx = 0.01;
    FluidSolver s(params(dx), patch(12, dx));
    s.initialise();
    auto momentum = [&] { return fluidMomentum(s); };
    const Vec m0 = momentum();
    for (int k = 0; k < 50; ++k)
        s.step(0.5 * s.stableTimeStep());
    // Pairwise antisymmetric forces: momentum is conserved to round-off.
    EXPECT_LT((momentum() - m0).norm(), 1e-12 * 1000.0 * 0.0144 * 0.05);
}

TEST(FluidSolver, WatchdogNamesQuantityParticleAndTime) {
    const Real dx = 0.01;
    FluidParticles p = patch(4, dx);
    p.density[5] = 2100.0; // outside [0.5, 1.5] ρ0
    FluidSolver s(params(dx), std::move(p));
    s.initialise();
    try {
        s.step(1e-5);
        FAIL() << "no error";
    } catch (const NumericalError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("density"), std::string::npos) << m;
        EXPECT_NE(m.find("particle 5"), std::string::npos) << m;
        EXPECT_NE(m.find("t = "), std::string::npos) << m;
    }
}

TEST(FluidSolver, TwoSidedBoundaryForceIsTheExactReaction) {
    // Water on both faces of a two-dummy-thick plate, compressed more on the left, no gravity:
    // the only external force on the fluid is the plate's, so over one step the fluid's
    // momentum change is −Δt Σ_j F_j (the recorded reaction), pair by pair the same front/back
    // choice, to round-off; and the plate is pushed to the right.
    const Real dx = 0.01;
    FluidParticles f;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 4; ++i)
            for (int side : {-1, 1}) {
                Vec x = Vec::Zero();
                x[0] = side * (dx + (i + 0.5) * dx);
                x[kUp] = (j + 0.5) * dx;
                f.add(x, side < 0 ? 1010.0 : 1001.0, 1000.0 * std::pow(dx, kDim));
            }
    FluidSolver s(params(dx, 0.0), std::move(f));
    BoundaryParticles plate;
    plate.name = "plate";
    for (int j = -2; j < 10; ++j)
        for (int side : {-1, 1}) {
            Vec x = Vec::Zero(), n = Vec::Zero();
            x[0] = side * 0.5 * dx;
            x[kUp] = (j + 0.5) * dx;
            n[0] = side;
            plate.add(x, std::pow(dx, kDim));
            plate.sideNormal.push_back(n);
        }
    plate.backPressure.assign(plate.size(), 0.0);
    plate.recordForce = true;
    BoundaryParticles& b = s.addBoundary(std::move(plate));
    s.initialise();
    auto momentum = [&] { return fluidMomentum(s); };
    const Vec m0 = momentum();
    const Real dt = 0.5 * s.stableTimeStep();
    s.step(dt);
    Vec reaction = Vec::Zero();
    for (const Vec& F : b.force)
        reaction += F;
    EXPECT_GT(reaction[0], 0.0);
    EXPECT_LT((momentum() - m0 + dt * reaction).norm(), 1e-10 * dt * reaction.norm());
    // Each face's dummies show their own water's pressure in front, the other's behind.
    for (std::size_t j = 0; j < b.size(); ++j) {
        // Beside the water only (below it and above it one side may see no fluid at all).
        if (b.position[j][kUp] < 0.0 || b.position[j][kUp] > 0.08) continue;
        if (b.position[j][0] < 0.0)
            EXPECT_GT(b.pressure[j], b.backPressure[j]) << j;
        else
            EXPECT_LT(b.pressure[j], b.backPressure[j]) << j;
    }
}

namespace {
// A jittered patch in a box of wall particles, every rate term active (pressure, viscosity,
// δ-term, XSPH, walls).
FluidSolver boxedPatch(bool halfPairs, Real dx = 0.01, bool midStepGradient = false) {
    FluidParticles p = patch(14, dx);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.position[i][0] += 0.13 * dx * std::sin(17.0 * static_cast<Real>(i));
        p.position[i][kUp] += 0.11 * dx * std::cos(11.0 * static_cast<Real>(i));
        p.density[i] = 1000.0 * (1.0 + 0.004 * std::sin(5.0 * static_cast<Real>(i)));
    }
    FluidParameters fp = params(dx);
    fp.gravity[kUp] = -9.81;
    fp.halfPairs = halfPairs;
    fp.midStepDensityGradient = midStepGradient;
    FluidSolver s(fp, std::move(p));
    BoundaryParticles wall;
    wall.name = "floor";
    for (int k = -3; k < 17; ++k)
        for (int layer = 1; layer <= 3; ++layer) {
            Vec x = Vec::Zero();
            x[0] = (k + 0.5) * dx;
            x[kUp] = (0.5 - layer) * dx;
            wall.add(x, std::pow(dx, kDim));
        }
    s.addBoundary(std::move(wall));
    return s;
}
} // namespace

TEST(FluidSolverHalfPairs, RatesEqualThoseOfTheFullLoopsToRoundOff) {
    FluidSolver full = boxedPatch(false), half = boxedPatch(true);
    full.initialise();
    half.initialise();
    for (int k = 0; k < 20; ++k) {
        const Real dt = 0.5 * full.stableTimeStep();
        full.step(dt);
        half.step(dt);
    }
    const FluidParticles &a = full.particles(), &b = half.particles();
    ASSERT_EQ(a.size(), b.size());
    Real accScale = 0.0, rateScale = 0.0, xsphScale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        accScale = std::max(accScale, a.acceleration[i].norm());
        rateScale = std::max(rateScale, std::abs(a.densityRate[i]));
        xsphScale = std::max(xsphScale, a.xsphVelocity[i].norm());
    }
    ASSERT_GT(accScale, 1.0);
    ASSERT_GT(rateScale, 0.0);
    ASSERT_GT(xsphScale, 0.0);
    bool anyDifferent = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        // Same particles, same order: only the summation order of each sum differs.
        EXPECT_LT((a.acceleration[i] - b.acceleration[i]).norm(), 1e-11 * accScale) << i;
        EXPECT_LT(std::abs(a.densityRate[i] - b.densityRate[i]), 1e-10 * rateScale) << i;
        EXPECT_LT((a.xsphVelocity[i] - b.xsphVelocity[i]).norm(), 1e-11 * xsphScale) << i;
        EXPECT_LT((a.position[i] - b.position[i]).norm(), 1e-13) << i;
        anyDifferent = anyDifferent || a.acceleration[i] != b.acceleration[i];
    }
    EXPECT_TRUE(anyDifferent) << "the half loops did not run";
}

TEST(FluidSolverHalfPairs, ConservesMomentumAndIsTheSameForAnyThreadCount) {
    auto run = [](int threads) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        FluidParameters fp = params(0.01);
        fp.halfPairs = true;
        FluidSolver h(fp, patch(14, 0.01));
        h.initialise();
        const Vec m0 = fluidMomentum(h);
        for (int k = 0; k < 30; ++k)
            h.step(0.5 * h.stableTimeStep());
        EXPECT_LT((fluidMomentum(h) - m0).norm(), 1e-12 * 1000.0 * 0.0196 * 0.05);
        omp_set_num_threads(before);
        return h.particles().position;
    };
    const auto one = run(1);
    EXPECT_EQ(run(2), one);
    EXPECT_EQ(run(3), one);
}

// fluid.delta_gradient = mid_step: the δ-term's renormalised density gradient summed by the
// mid-step force pass instead of a pass of its own at the end state.
namespace {
Real rateScale(const FluidSolver& s) {
    Real m = 0.0;
    for (Real r : s.particles().densityRate)
        m = std::max(m, std::abs(r));
    return m;
}

/// max_i |Dρ_i(mid-step gradient) − Dρ_i(end-of-step gradient)| after one step of `dt`.
Real lagAfterOneStep(Real dtFactor) {
    FluidSolver end = boxedPatch(true), mid = boxedPatch(true, 0.01, true);
    end.initialise();
    mid.initialise();
    const Real dt = dtFactor * end.stableTimeStep();
    end.step(dt);
    mid.step(dt);
    Real d = 0.0;
    for (std::size_t i = 0; i < end.particles().size(); ++i)
        d = std::max(d, std::abs(end.particles().densityRate[i] - mid.particles().densityRate[i]));
    return d;
}
} // namespace

TEST(FluidSolverMidStepGradient, AtOneStateItIsTheGradientPassGradient) {
    // initialise() evaluates the forces and the continuity rate at one state, so there the
    // force pass's gradient sums must give the rate of the gradient's own pass.
    FluidSolver end = boxedPatch(true), mid = boxedPatch(true, 0.01, true);
    end.initialise();
    mid.initialise();
    const Real scale = rateScale(end);
    ASSERT_GT(scale, 0.0);
    for (std::size_t i = 0; i < end.particles().size(); ++i)
        EXPECT_NEAR(mid.particles().densityRate[i], end.particles().densityRate[i], 1e-12 * scale)
            << i;
}

TEST(FluidSolverMidStepGradient, ItsLagIsFirstOrderInTheStep) {
    // After a step the gradient is half a step old: the rates differ by O(Δt), so halving the
    // step halves the difference. (Seen failing when the force pass's gradient is not used:
    // the difference is then zero.)
    const Real d1 = lagAfterOneStep(0.5), d2 = lagAfterOneStep(0.25);
    ASSERT_GT(d1, 0.0);
    EXPECT_GT(d2 / d1, 0.4);
    EXPECT_LT(d2 / d1, 0.6);
}

TEST(FluidSolverMidStepGradient, IsTheSameForAnyThreadCount) {
    auto run = [](int threads) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        FluidSolver s = boxedPatch(true, 0.01, true);
        s.initialise();
        for (int k = 0; k < 20; ++k)
            s.step(0.5 * s.stableTimeStep());
        omp_set_num_threads(before);
        return s.particles().density;
    };
    const auto one = run(1);
    EXPECT_EQ(run(2), one);
    EXPECT_EQ(run(3), one);
}

TEST(FluidSolverMidStepGradient, NeedsTheHalfPairLoops) {
    FluidSolver s = boxedPatch(false, 0.01, true);
    EXPECT_THROW(s.initialise(), std::invalid_argument);
}
