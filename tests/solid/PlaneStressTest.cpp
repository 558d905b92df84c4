/// Plane stress (PlaneState::Stress, `solid.plane = stress`) against the plane-strain default:
/// the moduli and wave speeds, the constitutive rate, a free bar pulled at its ends (uniaxial
/// stress: σ_xx = E ε_xx, lateral strain −ν ε_xx), and the Gray plate's bending period.

#include "solid/ElasticMaterial.hpp"
#include "solid/HookeJaumann.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace floe;

namespace {
constexpr Real kE = 1.0e6, kNu = 0.4, kRho = 1000.0;
} // namespace

TEST(PlaneStress, ModuliAndSpeedsUseTheInPlaneLaw) {
    const ElasticMaterial strain(kE, kNu, kRho);
    const ElasticMaterial stress(kE, kNu, kRho, PlaneState::Stress);
    EXPECT_EQ(strain.plane(), PlaneState::Strain);
    EXPECT_EQ(stress.plane(), PlaneState::Stress);
    // The 3-D moduli are the material's whatever the plane state.
    EXPECT_EQ(stress.shearModulus(), strain.shearModulus());
    EXPECT_EQ(stress.bulkModulus(), strain.bulkModulus());
    // Plane strain: K_c is K (the law as it always was).
    EXPECT_EQ(strain.constitutiveBulkModulus(), strain.bulkModulus());
    // Plane stress: λ* = Eν/(1 − ν²) = 2Gλ/(λ + 2G).
    const Real G = strain.shearModulus(), lambda = strain.bulkModulus() - 2.0 * G / 3.0;
    const Real lambdaStar = stress.constitutiveBulkModulus() - 2.0 * G / 3.0;
    EXPECT_NEAR(lambdaStar, kE * kNu / (1.0 - kNu * kNu), 1e-9 * kE);
    EXPECT_NEAR(lambdaStar, 2.0 * G * lambda / (lambda + 2.0 * G), 1e-9 * kE);
    // The fastest in-plane wave of a plate, √(E/((1 − ν²)ρ)), and the slower bulk speed.
    EXPECT_NEAR(stress.pWaveSpeed(), std::sqrt(kE / ((1.0 - kNu * kNu) * kRho)), 1e-12);
    EXPECT_NEAR(strain.pWaveSpeed(), std::sqrt((lambda + 2.0 * G) / kRho), 1e-12);
    EXPECT_LT(stress.bulkSoundSpeed(), strain.bulkSoundSpeed());
    EXPECT_NEAR(stress.bulkSoundSpeed(), std::sqrt((lambdaStar + 2.0 * G / 3.0) / kRho), 1e-12);
    EXPECT_NEAR(strain.bendingModulus(), kE / (1.0 - kNu * kNu), 1e-6);
    EXPECT_EQ(stress.bendingModulus(), kE);
}

TEST(PlaneStress, UniaxialStrainRateGivesTheUniaxialStressRate) {
    // ε̇ = diag(1, −ν) is the strain rate of a bar in uniaxial stress: plane stress must give
    // σ̇_xx = E, σ̇_yy = 0, σ̇_zz = 0. Plane strain gives the stiffer σ̇_xx = λ + 2G − λν, with
    // σ̇_yy = λ(1 − ν) − 2Gν ≠ 0 and σ̇_zz = λ(1 − ν).
    const ElasticMaterial stress(kE, kNu, kRho, PlaneState::Stress);
    const ElasticMaterial strain(kE, kNu, kRho);
    Mat L = Mat::Zero();
    L(0, 0) = 1.0;
    L(1, 1) = -kNu;
    const StressRate s = HookeJaumann(stress).rate(Mat::Zero(), L);
    EXPECT_NEAR(s.inPlane(0, 0), kE, 1e-9 * kE);
    EXPECT_NEAR(s.inPlane(1, 1), 0.0, 1e-9 * kE);
    EXPECT_NEAR(s.inPlane(0, 1), 0.0, 1e-9 * kE);
    EXPECT_EQ(s.zz, 0.0);
    const StressRate p = HookeJaumann(strain).rate(Mat::Zero(), L);
    const Real G = strain.shearModulus(), lambda = strain.bulkModulus() - 2.0 * G / 3.0;
    EXPECT_NEAR(p.inPlane(0, 0), lambda + 2.0 * G - lambda * kNu, 1e-9 * kE);
    EXPECT_NEAR(p.zz, lambda * (1.0 - kNu), 1e-9 * kE);
    // σ_zz is never built up in plane stress, also by advance().
    Mat sigma = Mat::Zero();
    Real szz = 0.0;
    HookeJaumann(stress).advance(sigma, szz, L, 1e-3);
    EXPECT_EQ(szz, 0.0);
    EXPECT_NEAR(sigma(0, 0), 1e-3 * kE, 1e-9 * kE);
}

namespace {
struct BarResult {
    Real sxx = 0, syy = 0, szz = 0; ///< mean stresses of the middle third
    Real exx = 0, eyy = 0;          ///< strains of the middle third, from the displacements
};

// A free bar 0.2 m × 0.04 m (dx = 5 mm, 40 × 8 particles) pulled by equal and opposite end
// loads σ0 H spread over its end columns, brought to rest by a mass-proportional damping
// force −γ m v (dynamic relaxation; γ = 600/s damps the first axial mode, ~540 rad/s, at ζ ≈
// 0.55, and 0.08 s is 24 e-folds of it). The middle third lies 1.7 H from the loaded ends.
BarResult pullBar(PlaneState plane, Real sigma0) {
    const Real L = 0.2, H = 0.04, dx = 0.005, gamma = 600.0;
    const ElasticMaterial m(kE, kNu, kRho, plane);
    Vec hi = Vec::Constant(H);
    hi[0] = L;
    hi[1] = H;
    SolidSolver s(PlateBuilder::rectangle(Vec::Zero(), hi, dx, kRho), m, dx);
    const SolidParticles& p = s.particles();
    const std::size_t n = p.size();
    std::size_t endCount = 0;
    for (std::size_t i = 0; i < n; ++i)
        endCount += p.initialPosition[i][0] > L - dx ? 1 : 0;
    const Real endForce = sigma0 * H / static_cast<Real>(endCount);
    Field<Vec> force(n, Vec::Zero());
    const Real dt = s.stableTimeStep();
    while (s.time() < 0.08) {
        for (std::size_t i = 0; i < n; ++i) {
            force[i] = -gamma * p.mass[i] * p.velocity[i];
            if (p.initialPosition[i][0] > L - dx) force[i][0] += endForce;
            if (p.initialPosition[i][0] < dx) force[i][0] -= endForce;
        }
        s.step(dt, force);
    }
    // Strains: least-squares slopes of u_x over X and of u_y over Y across the middle third
    // (14 columns). The end loads leave an odd–even (hourglass) pattern in u_x that the SFDI
    // strain does not see: ±0.9 µm from column to column against a mean step of 5 µm
    // (measured; SolidParameters::hourglassStiffness = 0.1 cuts it 20-fold), so two single
    // columns of opposite parity read ε_xx 2.8 % high, while the fit over an even number of
    // columns averages it out. Stresses averaged over the same particles.
    BarResult r;
    Real sx = 0, sy = 0, sxx = 0, syy = 0, sux = 0, suy = 0, sxux = 0, syuy = 0;
    int nMid = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec X = p.initialPosition[i];
        if (X[0] < L / 3 || X[0] > 2 * L / 3) continue;
        const Vec u = p.position[i] - X;
        sx += X[0];
        sy += X[1];
        sxx += X[0] * X[0];
        syy += X[1] * X[1];
        sux += u[0];
        suy += u[1];
        sxux += X[0] * u[0];
        syuy += X[1] * u[1];
        r.sxx += p.stress[i](0, 0);
        r.syy += p.stress[i](1, 1);
        r.szz += p.stressZZ[i];
        ++nMid;
    }
    EXPECT_EQ(nMid, 14 * 8);
    const Real cnt = nMid;
    r.exx = (cnt * sxux - sx * sux) / (cnt * sxx - sx * sx);
    r.eyy = (cnt * syuy - sy * suy) / (cnt * syy - sy * sy);
    r.sxx /= cnt;
    r.syy /= cnt;
    r.szz /= cnt;
    return r;
}
} // namespace

TEST(PlaneStress, FreeBarInUniaxialStressStretchesByEAndContractsByNu) {
    const Real sigma0 = 1.0e3; // ε ≈ 1e-3: small strain
    const BarResult r = pullBar(PlaneState::Stress, sigma0);
    EXPECT_NEAR(r.sxx, sigma0, 0.01 * sigma0);
    EXPECT_NEAR(r.syy, 0.0, 0.01 * sigma0);
    EXPECT_EQ(r.szz, 0.0);
    EXPECT_NEAR(r.exx, sigma0 / kE, 0.02 * sigma0 / kE); // σ_xx = E ε_xx
    EXPECT_NEAR(r.eyy / r.exx, -kNu, 0.02 * kNu);        // lateral strain −ν ε_xx

    // The same bar in plane strain is stiffer, E/(1 − ν²), and contracts by ν/(1 − ν), with
    // σ_zz = ν σ_xx: 16 % and 67 % away from the plane-stress figures, which the tolerances
    // above could not miss.
    const BarResult e = pullBar(PlaneState::Strain, sigma0);
    EXPECT_NEAR(e.sxx, sigma0, 0.01 * sigma0);
    EXPECT_NEAR(e.exx, (1.0 - kNu * kNu) * sigma0 / kE, 0.02 * sigma0 / kE);
    EXPECT_NEAR(e.eyy / e.exx, -kNu / (1.0 - kNu), 0.02 * kNu);
    EXPECT_NEAR(e.szz, kNu * sigma0, 0.02 * kNu * sigma0);
}

TEST(PlaneStress, TimeStepUsesThePlaneStressSoundSpeed) {
    const Real dx = 0.01;
    Vec hi = Vec::Constant(4 * dx);
    hi[0] = 10 * dx;
    const auto block = PlateBuilder::rectangle(Vec::Zero(), hi, dx, kRho);
    const ElasticMaterial stress(kE, kNu, kRho, PlaneState::Stress);
    const ElasticMaterial strain(kE, kNu, kRho);
    SolidSolver s(block, stress, dx);
    EXPECT_NEAR(s.soundSpeed(), stress.bulkSoundSpeed(), 1e-12);
    EXPECT_NEAR(s.stableTimeStep(), 0.3 * 1.3 * dx / stress.bulkSoundSpeed(), 1e-15);
    EXPECT_GT(s.stableTimeStep(), SolidSolver(block, strain, dx).stableTimeStep());
    SolidParameters pw;
    pw.soundSpeed = SoundSpeed::PWave;
    EXPECT_NEAR(SolidSolver(block, stress, dx, pw).stableTimeStep(),
                0.3 * 1.3 * dx / std::sqrt(kE / ((1.0 - kNu * kNu) * kRho)), 1e-15);
}

TEST(PlaneStress, GrayPlateBendsWithTheBeamModulus) {
    // Plate theory: ω² = E_b H² k⁴/(12ρ) with E_b = E/(1 − ν²) (strain) or E (stress), so the
    // plane-stress plate, softer, turns 1/√(1 − ν²) = 1.090 times later than the plane-strain
    // one. Both runs share the discretisation (4 layers, the plate of SolidSolverTest), so the
    // ratio of their turning times is checked to 2 % (measured 1.101); the two idealisations
    // are 9 % apart.
    const Real L = 0.2, H = 0.02, nu = 0.3975, kL = 1.875104;
    auto turningTime = [&](PlaneState plane) {
        const ElasticMaterial m(2.0e6, nu, 1000.0, plane);
        const Real dx = H / 4;
        Vec lo = Vec::Constant(-H / 2), hi = Vec::Constant(H / 2);
        lo[0] = -0.06;
        hi[0] = L;
        lo[1] = -H / 2;
        hi[1] = H / 2;
        SolidParticles p = PlateBuilder::rectangle(lo, hi, dx, m.referenceDensity());
        Box clamp{lo, hi};
        clamp.hi[0] = 0.0;
        PlateBuilder::clamp(p, clamp);
        Box end{lo, hi};
        end.lo[0] = L - dx;
        const Field<Index> tip = PlateBuilder::select(p, end);
        for (std::size_t i = 0; i < p.size(); ++i)
            p.velocity[i][1] =
                grayCantileverVelocity(p.position[i][0], L, kL, 1e-3, m.bulkSoundSpeed());
        SolidSolver s(p, m, dx);
        const Real dt = s.stableTimeStep();
        const Real omega = std::sqrt(m.bendingModulus() * H * H * std::pow(kL / L, 4) /
                                     (12.0 * m.referenceDensity()));
        while (s.time() < 2.0 * std::numbers::pi / omega) {
            s.step(dt);
            Real v = 0.0;
            for (Index i : tip)
                v += s.particles().velocity[i][1];
            if (v <= 0.0) return s.time();
        }
        return -1.0;
    };
    const Real strain = turningTime(PlaneState::Strain), stress = turningTime(PlaneState::Stress);
    ASSERT_GT(strain, 0.0);
    ASSERT_GT(stress, 0.0);
    const Real expected = 1.0 / std::sqrt(1.0 - nu * nu);
    EXPECT_NEAR(stress / strain, expected, 0.02 * expected);
}
