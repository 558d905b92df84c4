#include "solid/SolidSolver.hpp"
#include "solid/PlateBuilder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

using namespace floe;

namespace {
// Gray, Monaghan & Swift (2001) oscillating plate (reference README): clamp 0.06 m + free 0.2 m,
// thickness 0.02 m.
struct Plate {
    static constexpr Real L = 0.2, H = 0.02, clampLength = 0.06, kL = 1.875104;
    const ElasticMaterial material;
    SolidParticles particles;
    Field<Index> tip;
    Real dx;

    Plate(int layers, Real Vf, Real nu = 0.3975) : material(2.0e6, nu, 1000.0), dx(H / layers) {
        Vec lo = Vec::Zero(), hi = Vec::Constant(H);
        lo[0] = -clampLength;
        hi[0] = L;
        lo[1] = -H / 2;
        hi[1] = H / 2;
        particles = PlateBuilder::rectangle(lo, hi, dx, material.referenceDensity());
        Box clamp{lo, hi};
        clamp.hi[0] = 0.0;
        PlateBuilder::clamp(particles, clamp);
        Box end{lo, hi};
        end.lo[0] = L - dx;
        tip = PlateBuilder::select(particles, end);
        for (std::size_t i = 0; i < particles.size(); ++i)
            particles.velocity[i][1] = grayCantileverVelocity(particles.position[i][0], L, kL, Vf,
                                                              material.bulkSoundSpeed());
    }
    static Real period(const ElasticMaterial& m) {
        const Real k = kL / L;
        const Real E = m.youngsModulus(), nu = m.poissonRatio();
        const Real w2 = E * H * H * k * k * k * k / (12.0 * m.referenceDensity() * (1 - nu * nu));
        return 2.0 * std::numbers::pi / std::sqrt(w2);
    }
};

Vec meanOf(const Field<Vec>& f, const Field<Index>& idx) {
    Vec s = Vec::Zero();
    for (Index i : idx)
        s += f[i];
    return s / static_cast<Real>(idx.size());
}
} // namespace

TEST(SolidParticles, VisitFieldsListsEveryFieldOnceAndDrivesResizeAndPermute) {
    SolidParticles p;
    int count = 0;
    std::size_t bytes = 0;
    p.visitFields([&](std::string_view, auto& f) {
        ++count;
        bytes += sizeof(typename std::decay_t<decltype(f)>::value_type);
    });
    EXPECT_EQ(count, 11);
    EXPECT_EQ(sizeof(SolidParticles), 11 * sizeof(Field<Real>)); // no field outside the visitor
    p.resize(3);
    EXPECT_NO_THROW(p.checkConsistent());
    for (int i = 0; i < 3; ++i) {
        p.mass[i] = i + 1.0;
        p.position[i][0] = 10.0 * i;
    }
    const Field<Index> order = {2, 0, 1};
    p.permute(order);
    EXPECT_EQ(p.mass[0], 3.0);
    EXPECT_EQ(p.position[1][0], 0.0);
    EXPECT_EQ(p.mass[2], 2.0);
    p.density.pop_back();
    EXPECT_THROW(p.checkConsistent(), InputError);
}

TEST(SolidSolver, TimeStepFollowsZ19Eq20WithTheChosenSoundSpeed) {
    Plate plate(4, 0.0);
    SolidParameters bulk;
    SolidSolver s(plate.particles, plate.material, plate.dx, bulk);
    EXPECT_NEAR(s.stableTimeStep(), 0.3 * 1.3 * plate.dx / plate.material.bulkSoundSpeed(), 1e-15);
    SolidParameters pw;
    pw.soundSpeed = SoundSpeed::PWave;
    SolidSolver sp(plate.particles, plate.material, plate.dx, pw);
    EXPECT_NEAR(sp.stableTimeStep(), 0.3 * 1.3 * plate.dx / plate.material.pWaveSpeed(), 1e-15);
    EXPECT_LT(sp.stableTimeStep(), s.stableTimeStep());
}

TEST(SolidSolver, PatchTestUniformStrainRateGivesHookeStressEverywhere) {
    // Free block with v = D x, zero stress, no viscosity: the first kick adds nothing, the mid-step
    // velocity field is linear in the mid-step positions with gradient D (I + ½Δt D)⁻¹, so every
    // particle's stress after one step is Δt C:sym of that, exactly. This holds for every
    // gradient that is exact for linear fields: SFDI (updated or total Lagrangian, where
    // L = Ḟ F⁻¹ with F = I + ½Δt D) and the renormalised kernel gradient.
    struct Variant {
        MomentumForm form;
        VelocityGradient gradient;
    };
    for (const Variant var : {Variant{MomentumForm::Z19, VelocityGradient::Sfdi},
                              Variant{MomentumForm::Z19, VelocityGradient::KernelCorrected},
                              Variant{MomentumForm::SfdiAdjoint, VelocityGradient::Sfdi},
                              Variant{MomentumForm::TotalLagrangian, VelocityGradient::Sfdi}}) {
        const ElasticMaterial m(1.4e6, 0.4, 1000.0);
        const Real dx = 0.01;
        Vec hi = Vec::Constant(5 * dx);
        hi[0] = 10 * dx;
        hi[1] = 6 * dx;
        SolidParticles p = PlateBuilder::rectangle(Vec::Zero(), hi, dx, 1000.0);
        Mat D = Mat::Zero();
        D(0, 0) = 0.1;
        D(1, 1) = -0.03;
        D(0, 1) = D(1, 0) = 0.05;
        for (std::size_t i = 0; i < p.size(); ++i)
            p.velocity[i] = D * p.position[i];
        SolidParameters par;
        par.alpha = 0.0;
        par.momentumForm = var.form;
        par.velocityGradient = var.gradient;
        SolidSolver s(p, m, dx, par);
        const Real dt = 1e-5;
        s.step(dt);
        const Mat Lmid = D * (Mat::Identity() + 0.5 * dt * D).inverse();
        const Mat E = 0.5 * (Lmid + Lmid.transpose());
        const Real G = m.shearModulus(), lambda = m.bulkModulus() - 2.0 * G / 3.0;
        const Mat expected = dt * (lambda * E.trace() * Mat::Identity() + 2.0 * G * E);
        for (std::size_t i = 0; i < p.size(); ++i) {
            EXPECT_LT((s.particles().stress[i] - expected).norm(), 1e-9 * expected.norm())
                << "particle " << i << " form " << static_cast<int>(var.form) << " gradient "
                << static_cast<int>(var.gradient);
            EXPECT_LT((s.particles().strainRate[i] - E).norm(), 1e-9 * E.norm());
        }
    }
}

TEST(SolidSolver, PlainKernelGradientIsAccurateInsideAndDeficientAtTheSurface) {
    // L_i = Σ_j V_j (v_j − v_i) ⊗ ∇_i W_ij (VelocityGradient::Kernel) approximates ∇v in the
    // interior of a lattice (Σ_j V_j r_ji ⊗ ∇_i W_ij ≈ I there) but not where the kernel
    // support is cut by a free surface, which is why it is not the default.
    const ElasticMaterial m(1.4e6, 0.4, 1000.0);
    const Real dx = 0.01;
    Vec hi = Vec::Constant(8 * dx);
    hi[0] = 12 * dx;
    hi[1] = 10 * dx;
    SolidParticles p = PlateBuilder::rectangle(Vec::Zero(), hi, dx, 1000.0);
    Mat D = Mat::Zero();
    D(0, 0) = 0.1;
    for (std::size_t i = 0; i < p.size(); ++i)
        p.velocity[i] = D * p.position[i];
    SolidParameters par;
    par.alpha = 0.0;
    par.momentumForm = MomentumForm::Z19;
    par.velocityGradient = VelocityGradient::Kernel;
    SolidSolver s(p, m, dx, par);
    s.step(1e-7);
    Real worstInside = 0.0, worstSurface = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Real err = std::abs(s.particles().strainRate[i](0, 0) / D(0, 0) - 1.0);
        const Vec x = p.position[i];
        bool inside = true;
        for (int d = 0; d < kDim; ++d)
            inside = inside && x[d] > 3 * dx && x[d] < hi[d] - 3 * dx; // beyond 2h = 2.6 dx
        if (inside)
            worstInside = std::max(worstInside, err);
        else if (x[0] < dx) // the column at the x = 0 face, whose normal is along v
            worstSurface = std::max(worstSurface, err);
    }
    // Inside: measured 2.6 % low at h = 1.3 Δx (the lattice sum Σ V_j r_ji ⊗ ∇W is not exactly I
    // for so small a support), itself a 5 % stiffness loss for this option.
    EXPECT_LT(worstInside, 0.04);
    EXPECT_GT(worstSurface, 0.2);
}

TEST(SolidSolver, ClampedParticlesNeverMoveButCarryStress) {
    Plate plate(4, 0.02);
    SolidParameters par;
    par.gravity[kUp] = -9.81;
    SolidSolver s(plate.particles, plate.material, plate.dx, par);
    const Field<Vec> x0 = s.particles().position;
    Field<Vec> push(s.particles().size(), Vec::Constant(1.0e-3)); // pushes clamped ones too
    const Real dt = s.stableTimeStep();
    for (int n = 0; n < 300; ++n)
        s.step(dt, push);
    const SolidParticles& p = s.particles();
    std::size_t clamped = 0;
    Real maxClampStress = 0.0, maxFreeMove = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.clamped[i]) {
            ++clamped;
            EXPECT_EQ(p.position[i], x0[i]) << "particle " << i;
            EXPECT_EQ(p.velocity[i], Vec::Zero());
            maxClampStress = std::max(maxClampStress, p.stress[i].norm());
        } else {
            maxFreeMove = std::max(maxFreeMove, (p.position[i] - x0[i]).norm());
        }
    }
    EXPECT_EQ(clamped, 12u * 4u);
    EXPECT_GT(maxFreeMove, 1e-4);
    EXPECT_GT(maxClampStress, 100.0); // the root transmits the bending moment
}

TEST(SolidSolver, WatchdogNamesQuantityParticleAndTime) {
    Plate plate(4, 0.0);
    {
        SolidSolver s(plate.particles, plate.material, plate.dx);
        s.step(s.stableTimeStep());
        s.mutableParticles().density[7] = 400.0;
        try {
            s.step(s.stableTimeStep());
            FAIL() << "no NumericalError";
        } catch (const NumericalError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find("particle 7 "), std::string::npos) << msg;
            EXPECT_NE(msg.find("density"), std::string::npos) << msg;
            EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
        }
    }
    {
        SolidSolver s(plate.particles, plate.material, plate.dx);
        s.mutableParticles().velocity[100][0] = NAN;
        EXPECT_THROW(s.step(s.stableTimeStep()), NumericalError);
    }
    // Each entry the check reads, one at a time: an infinite (or NaN) stress component, σ_zz,
    // position, velocity and an out-of-range density are each found. On particle 0 (clamped,
    // at the plate's root) the message names it, as no lower-indexed neighbour it spoils within
    // the step can be found first; a clamped particle's velocity is reset by the kick, so the
    // velocity is spoiled on the last (free) particle and only the error is asked for.
    const auto expectFound = [&](auto spoil, const char* what, bool particle0) {
        SolidSolver s(plate.particles, plate.material, plate.dx);
        s.step(s.stableTimeStep());
        spoil(s.mutableParticles());
        try {
            s.step(s.stableTimeStep());
            ADD_FAILURE() << "no NumericalError for " << what;
        } catch (const NumericalError& e) {
            const std::string msg = e.what();
            if (particle0) {
                EXPECT_NE(msg.find("particle 0 "), std::string::npos) << msg;
            }
            EXPECT_NE(msg.find(what), std::string::npos) << msg;
        }
    };
    const Real inf = std::numeric_limits<Real>::infinity();
    const std::size_t last = plate.particles.size() - 1;
    ASSERT_TRUE(plate.particles.clamped[0]);
    ASSERT_FALSE(plate.particles.clamped[last]);
    expectFound([&](SolidParticles& p) { p.stress[0](0, 1) = inf; }, "stress is not finite", true);
    expectFound([&](SolidParticles& p) { p.stress[0](1, 1) = -inf; }, "stress is not finite", true);
    expectFound([&](SolidParticles& p) { p.stressZZ[0] = NAN; }, "stress is not finite", true);
    // A non-finite position meets the grid of the fresh evaluation first (mutableParticles()
    // invalidates the rates), whose error names it ("cell grid: position of point 0 is not
    // finite").
    expectFound([&](SolidParticles& p) { p.position[0][1] = inf; }, "point 0 is not finite", false);
    expectFound([&](SolidParticles& p) { p.density[0] = 1.0e9; }, "density", true);
    expectFound([&](SolidParticles& p) { p.velocity[last][1] = -inf; }, "not finite", false);
}

TEST(SolidSolver, RejectsBadStepAndForceSize) {
    Plate plate(4, 0.0);
    SolidSolver s(plate.particles, plate.material, plate.dx);
    EXPECT_THROW(s.step(0.0), InputError);
    Field<Vec> f(3, Vec::Zero());
    EXPECT_THROW(s.step(1e-6, f), InputError);
    EXPECT_THROW(SolidSolver(plate.particles, plate.material, -1.0), InputError);
}

TEST(SolidSolver, ElasticEnergyOfAUniformStress) {
    // One stressed particle: V [s:s/(4G) + p²/(2K)].
    const ElasticMaterial m(1.0e6, 0.25, 1000.0);
    SolidParticles p;
    p.resize(1);
    p.mass[0] = 1000.0 * 1e-4;
    p.density[0] = 1000.0;
    p.stress[0](0, 0) = 3.0e4; // uniaxial in-plane, σ_zz = 0
    SolidSolver s(p, m, 0.01);
    const Real pr = -1.0e4, G = m.shearModulus(), K = m.bulkModulus();
    // deviator: (2e4, −1e4, −1e4)
    const Real ss = 4e8 + 1e8 + (kDim == 2 ? 1e8 : 1e8);
    EXPECT_NEAR(s.elasticEnergy(), 1e-4 * (ss / (4 * G) + pr * pr / (2 * K)), 1e-12);
}

namespace {
struct PlateRun {
    Real vTip0, ke0, tTurn = -1.0, maxRise = 0.0, maxEnergyError = 0.0, riseAtT20 = 0.0, vEnd = 0.0;
};
// Coarse (4 particles through the thickness) Gray plate, V_f = 0.01, for tEnd.
PlateRun runPlate(const SolidParameters& par, Real tEnd) {
    const Real Vf = 0.01;
    Plate plate(4, Vf);
    SolidSolver s(plate.particles, plate.material, plate.dx, par);
    const Real T = Plate::period(plate.material);
    PlateRun r;
    r.vTip0 = meanOf(s.particles().velocity, plate.tip)[1];
    r.ke0 = s.kineticEnergy();
    const Real dt = s.stableTimeStep();
    const Real y0 = meanOf(s.particles().initialPosition, plate.tip)[1];
    while (s.time() < tEnd) {
        s.step(dt);
        const Real v = meanOf(s.particles().velocity, plate.tip)[1];
        const Real rise = meanOf(s.particles().position, plate.tip)[1] - y0;
        if (s.time() <= T / 20) r.riseAtT20 = rise;
        r.maxRise = std::max(r.maxRise, rise);
        if (s.steps() % 20 == 0)
            r.maxEnergyError = std::max(
                r.maxEnergyError, std::abs(s.kineticEnergy() + s.elasticEnergy() - r.ke0) / r.ke0);
        if (r.tTurn < 0 && v <= 0.0) r.tTurn = s.time();
        r.vEnd = v;
    }
    return r;
}
SolidParameters noArtificialStress() {
    SolidParameters p;
    p.artificialStressEpsilon = 0.0; // the default now; explicit, as these tests are about it
    return p;
}
} // namespace

TEST(SolidSolver, OscillatingPlateTipMovesUpAtTheRightSpeedAndComesBack) {
    const ElasticMaterial mat(2.0e6, 0.3975, 1000.0);
    const Real T = Plate::period(mat);
    ASSERT_NEAR(T, 0.2541, 5e-4);
    const Real vTip0 = 0.01 * mat.bulkSoundSpeed();
    const PlateRun r = runPlate(noArtificialStress(), 0.5 * T);
    // Initial tip speed V_f c_s, upwards.
    EXPECT_NEAR(r.vTip0, vTip0, 0.02 * vTip0);
    // Over the first T/20 the tip moves up at nearly that speed: harmonic motion gives
    // sin(ωt)/ω = 0.98 t at ωt = π/10.
    const Real t20 = T / 20;
    EXPECT_NEAR(r.riseAtT20, 0.98 * vTip0 * t20, 0.1 * vTip0 * t20);
    // It turns before T/2 and is on its way down; the largest rise is v0/ω_SPH with ω_SPH the
    // frequency implied by the turning time (a consistency check of harmonic motion).
    ASSERT_GT(r.tTurn, 0.0);
    EXPECT_LT(r.vEnd, 0.0);
    const Real ampImplied = vTip0 * r.tTurn * 2.0 / std::numbers::pi;
    EXPECT_NEAR(r.maxRise, ampImplied, 0.15 * ampImplied);
}

// These three were DISABLED_ with MomentumForm::Z19 (then the default); they pass with the
// default MomentumForm::TotalLagrangian, tolerances unchanged (docs/SOLID_VALIDATION_NOTES.md).
// (1) Z19 (17) + updated-Lagrangian SFDI: the tip turned at ≈ 0.081 s (4 layers) instead of
//     T/4 = 0.0635 s. Total Lagrangian: ≈ 0.074 s at 4 layers (the linearised operator's own
//     first-mode period is 1.17 T at 4 layers, 1.06 T at 8).
TEST(SolidSolver, OscillatingPlateTurnsNearAQuarterPeriod) {
    const ElasticMaterial mat(2.0e6, 0.3975, 1000.0);
    const Real T = Plate::period(mat);
    const PlateRun r = runPlate(noArtificialStress(), 0.5 * T);
    EXPECT_NEAR(r.tTurn, 0.25 * T, 0.2 * 0.25 * T);
}
// (2) Z19 (17): kinetic + strain energy wandered by up to 18 % within half a period (the SFDI
//     gradient is not the adjoint of that divergence). Total Lagrangian is its adjoint.
TEST(SolidSolver, OscillatingPlateConservesEnergy) {
    const ElasticMaterial mat(2.0e6, 0.3975, 1000.0);
    const PlateRun r = runPlate(noArtificialStress(), 0.5 * Plate::period(mat));
    EXPECT_LT(r.maxEnergyError, 0.1);
}
// (3) Z19 (17) with artificial stress (ε = 0.3, n = 4): an odd–even stress mode pumped energy in
//     (×7 by T/3).
TEST(SolidSolver, OscillatingPlateConservesEnergyWithArtificialStress) {
    const ElasticMaterial mat(2.0e6, 0.3975, 1000.0);
    SolidParameters par;
    par.artificialStressEpsilon = 0.3; // Z19's value (the default is now 0)
    const PlateRun r = runPlate(par, 0.5 * Plate::period(mat));
    EXPECT_LT(r.maxEnergyError, 0.1);
}

namespace {
// A free, randomly perturbed block with random velocities and random symmetric stresses.
SolidParticles randomBlock(unsigned seed) {
    const Real dx = 0.01;
    Vec hi = Vec::Constant(4 * dx);
    hi[0] = 8 * dx;
    hi[1] = 5 * dx;
    SolidParticles p = PlateBuilder::rectangle(Vec::Zero(), hi, dx, 1000.0);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (int d = 0; d < kDim; ++d) {
            p.position[i][d] += 0.2 * dx * u(rng);
            p.velocity[i][d] = 0.05 * u(rng);
        }
        Mat s;
        for (int a = 0; a < kDim; ++a)
            for (int b = 0; b < kDim; ++b)
                s(a, b) = 1.0e4 * u(rng);
        p.stress[i] = 0.5 * (s + s.transpose());
    }
    return p;
}
} // namespace

TEST(SolidSolver, InternalForcesConserveLinearMomentumInEveryMomentumForm) {
    // Every pair term is antisymmetric, so Σ m_i a_i = 0 to round-off (gravity off).
    const ElasticMaterial m(1.4e6, 0.4, 1000.0);
    for (MomentumForm form :
         {MomentumForm::Z19, MomentumForm::SfdiAdjoint, MomentumForm::TotalLagrangian}) {
        SolidParameters par;
        par.momentumForm = form;
        SolidSolver s(randomBlock(3), m, 0.01, par);
        s.step(1e-6);
        Vec total = Vec::Zero();
        Real scale = 0.0;
        for (std::size_t i = 0; i < s.particles().size(); ++i) {
            total += s.particles().mass[i] * s.particles().acceleration[i];
            scale += s.particles().mass[i] * s.particles().acceleration[i].norm();
        }
        EXPECT_LT(total.norm(), 1e-12 * scale) << "form " << static_cast<int>(form);
        EXPECT_GT(scale, 0.0);
    }
}

TEST(SolidSolver, AdjointMomentumFormConservesEnergyOnThePlate) {
    // Without viscosity and artificial stress, kinetic + strain energy of the SFDI-adjoint form
    // changes only by time-discretisation error (measured +0.06 % over 1.5 periods at 4 layers).
    SolidParameters par;
    par.alpha = 0.0;
    par.artificialStressEpsilon = 0.0;
    par.momentumForm = MomentumForm::SfdiAdjoint;
    const ElasticMaterial mat(2.0e6, 0.3975, 1000.0);
    const PlateRun r = runPlate(par, 0.5 * Plate::period(mat));
    EXPECT_LT(r.maxEnergyError, 0.01);
}

TEST(SolidSolver, TotalLagrangianConservesEnergyOnThePlate) {
    SolidParameters par;
    par.alpha = 0.0;
    par.artificialStressEpsilon = 0.0;
    par.momentumForm = MomentumForm::TotalLagrangian;
    const ElasticMaterial mat(2.0e6, 0.3975, 1000.0);
    const PlateRun r = runPlate(par, 0.5 * Plate::period(mat));
    EXPECT_LT(r.maxEnergyError, 0.001); // measured 2e-5 over 0.6 T at 4 and 8 layers
}

TEST(SolidSolver, TotalLagrangianBendingPeriodDoesNotDependOnAmplitude) {
    // The tip amplitude at V_f = 0.01 (23 mm, 1.2 H) is still a small deflection for the beam
    // (w/L ≈ 0.12: a geometric period change well under 1 %), so the turning time must match
    // that of V_f = 1e-4 (the linearised operator). The updated-Lagrangian forms fail this: the
    // moving SFDI weights under stress destabilise particle-scale modes, which soften the plate
    // with amplitude and resolution (SfdiAdjoint at 4 layers: +3.5 %; at 8 layers, 1.06 T at
    // V_f = 1e-4 but 1.84 T at V_f = 0.01).
    SolidParameters par;
    par.alpha = 0.0;
    par.artificialStressEpsilon = 0.0;
    par.momentumForm = MomentumForm::TotalLagrangian;
    const ElasticMaterial mat(2.0e6, 0.3975, 1000.0);
    const Real T = Plate::period(mat);
    auto turn = [&](Real Vf) {
        Plate plate(4, Vf);
        SolidSolver s(plate.particles, plate.material, plate.dx, par);
        const Real dt = s.stableTimeStep();
        while (s.time() < 0.5 * T) {
            s.step(dt);
            if (meanOf(s.particles().velocity, plate.tip)[1] <= 0.0) return s.time();
        }
        return -1.0;
    };
    const Real tSmall = turn(1e-4), tLarge = turn(0.01);
    ASSERT_GT(tSmall, 0.0);
    EXPECT_NEAR(tLarge, tSmall, 0.02 * tSmall);
}

TEST(SolidSolver, TotalLagrangianStressDivergenceIsTheAdjointOfAnExactGradient) {
    // Virtual work: for any constant G, Σ_i m_i a_i · (G X_i) = −Σ_i V_i σ_i : G exactly when the
    // force is the adjoint of a gradient that is exact for linear fields (TotalLagrangian, at
    // F = I). With G = e_x ⊗ e_x this is the uniform-stretch check: the end forces of a free bar
    // with uniform σ_xx are the traction σ_xx H. Z19 (17) misses it through the kernel deficiency
    // at free surfaces and on disordered particles (measured 176 % on this perturbed block with
    // random stresses); at the plate's free surfaces that is the cause of its soft bending.
    const ElasticMaterial m(1.4e6, 0.4, 1000.0);
    Mat G;
    G << 0.3, -0.2, 0.7, 0.5;
    auto mismatch = [&](MomentumForm form) {
        SolidParticles p = randomBlock(5);
        for (std::size_t i = 0; i < p.size(); ++i)
            p.velocity[i].setZero();
        SolidParameters par;
        par.alpha = 0.0;
        par.momentumForm = form;
        SolidSolver s(p, m, 0.01, par);
        s.step(1e-12); // a^{n+1} at (to 1e-12) the initial state
        Real work = 0.0, stressPower = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            work += p.mass[i] * s.particles().acceleration[i].dot(G * p.position[i]);
            stressPower += p.volume(i) * (p.stress[i].cwiseProduct(G)).sum();
        }
        return std::abs(work + stressPower) / std::abs(stressPower);
    };
    EXPECT_LT(mismatch(MomentumForm::TotalLagrangian), 1e-6);
    EXPECT_GT(mismatch(MomentumForm::Z19), 0.05);
}

TEST(SolidSolver, HourglassControlIsZeroForAffineMotionAndConservesMomentum) {
    // Ganzenmüller (2015) hourglass force (SolidParameters::hourglassStiffness): it acts on the
    // part of x_j − x_i that F_i (X_j − X_i) does not explain, so an affinely deformed,
    // unstressed block feels nothing; on a random block it is a sum of pair forces.
    const ElasticMaterial m(1.4e6, 0.4, 1000.0);
    SolidParameters par;
    par.alpha = 0.0;
    par.hourglassStiffness = 5.0;
    {
        const Real dx = 0.01;
        Vec hi = Vec::Constant(5 * dx);
        hi[0] = 8 * dx;
        SolidParticles p = PlateBuilder::rectangle(Vec::Zero(), hi, dx, 1000.0);
        SolidSolver s(p, m, dx, par); // reference = the lattice
        Mat A = Mat::Identity();
        A(0, 0) = 1.05;
        A(0, 1) = 0.1;
        A(1, 0) = -0.04;
        for (std::size_t i = 0; i < p.size(); ++i)
            s.mutableParticles().position[i] = A * p.position[i];
        s.step(1e-12);
        for (std::size_t i = 0; i < p.size(); ++i)
            EXPECT_LT(s.particles().acceleration[i].norm(), 1e-6) << "particle " << i;
    }
    {
        SolidParticles p = randomBlock(7);
        SolidSolver s(p, m, 0.01, par);
        std::mt19937 rng(11);
        std::uniform_real_distribution<Real> u(-1.0, 1.0);
        for (std::size_t i = 0; i < p.size(); ++i)
            for (int d = 0; d < kDim; ++d)
                s.mutableParticles().position[i][d] += 0.1 * 0.01 * u(rng); // non-affine
        s.step(1e-12);
        Vec total = Vec::Zero();
        Real scale = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            total += p.mass[i] * s.particles().acceleration[i];
            scale += p.mass[i] * s.particles().acceleration[i].norm();
        }
        EXPECT_LT(total.norm(), 1e-12 * scale);
        EXPECT_GT(scale, 0.0);
    }
}

namespace {
/// Largest particle speed after `steps` steps of the 4- or 8-layer plate at the step factor
/// `factor` (Δt_s = factor h_s / c_s), or +inf when the solver's watchdog stops it.
Real speedAfter(int layers, Real alpha, Real factor, int steps, Real nu = 0.3975) {
    Plate plate(layers, 0.01, nu);
    SolidParameters par;
    par.alpha = alpha;
    par.dtFactor = factor;
    SolidSolver s(plate.particles, plate.material, plate.dx, par);
    try {
        for (int n = 0; n < steps; ++n)
            s.step(s.stableTimeStep());
    } catch (const NumericalError&) {
        return std::numeric_limits<Real>::infinity();
    }
    Real vmax = 0.0;
    for (const Vec& v : s.particles().velocity)
        vmax = std::max(vmax, v.norm());
    return vmax;
}
} // namespace

// The measured stability limit of the step factor (docs/PERFORMANCE.md, "Solid step factor"):
// the Gray plate (ν = 0.3975) runs at up to 0.65 with α = 1 (0.7 with α = 0.1) and blows up
// within a few dozen steps at 0.7 / 0.75 and above, at 4 and 8 layers alike; at the floes'
// ν = 0.3 the limit is 0.60–0.65 (α = 1), lower because c_s is the bulk sound speed, not the
// faster P wave. Z19 (20)'s default 0.3 is half the limit. This pins the margin: a change that
// shrinks it fails here.
TEST(SolidSolver, StepFactorStabilityLimitOfThePlate) {
    const Real v0 = 0.01 * Plate{4, 0.0}.material.bulkSoundSpeed(); // the tip's initial speed
    for (int layers : {4, 8}) {
        for (Real factor : {0.3, 0.45, 0.6})
            EXPECT_LT(speedAfter(layers, 1.0, factor, 150), 1.5 * v0)
                << layers << " layers, factor " << factor;
        EXPECT_GT(speedAfter(layers, 1.0, 0.8, 150), 10.0 * v0) << layers << " layers, 0.8";
        EXPECT_LT(speedAfter(layers, 0.1, 0.7, 150), 1.5 * v0) << layers << " layers, α 0.1";
        EXPECT_GT(speedAfter(layers, 0.1, 0.9, 150), 10.0 * v0) << layers << " layers, α 0.1";
    }
    const Real v03 = 0.01 * Plate{4, 0.0, 0.3}.material.bulkSoundSpeed();
    EXPECT_LT(speedAfter(4, 1.0, 0.55, 150, 0.3), 1.5 * v03) << "ν 0.3, factor 0.55";
    EXPECT_GT(speedAfter(4, 1.0, 0.75, 150, 0.3), 10.0 * v03) << "ν 0.3, factor 0.75";
}
