/// Saint Venant–Kirchhoff (solid.law = saint_venant_kirchhoff): the law against closed forms
/// (uniaxial stretch, small-strain limit = Hooke, objectivity under a finite rotation) and in
/// the solver (a free bar turned through 90° stays unstressed; a pulled bar carries the load).

#include "solid/SaintVenantKirchhoff.hpp"
#include "Rotation.hpp"
#include "solid/ElasticMaterial.hpp"
#include "solid/HookeJaumann.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace floe;
using floe::test::rotation;

namespace {
constexpr Real kE = 1.0e6, kNu = 0.4, kRho = 1000.0;
} // namespace

TEST(SaintVenantKirchhoff, UniaxialStretchGivesTheGreenStrainStress) {
    // F = diag(1 + e, 1): E_xx = e + e²/2 exactly, S = λ E_xx I + 2G E_xx e_x e_x,
    // σ_xx = (1 + e) S_xx (J = 1 + e), σ_yy = λ E_xx / (1 + e), σ_zz = λ E_xx / (1 + e).
    const ElasticMaterial m(kE, kNu, kRho);
    const SaintVenantKirchhoff law(m);
    const Real G = m.shearModulus(), lambda = m.bulkModulus() - 2.0 * G / 3.0;
    EXPECT_NEAR(law.lambda(), lambda, 1e-9 * kE);
    const Real e = 0.2, Exx = e + 0.5 * e * e;
    Mat F = Mat::Identity();
    F(0, 0) = 1.0 + e;
    const KirchhoffStress s = law.cauchy(F);
    EXPECT_NEAR(s.cauchy(0, 0), (1.0 + e) * (lambda + 2.0 * G) * Exx, 1e-9 * kE);
    EXPECT_NEAR(s.cauchy(1, 1), lambda * Exx / (1.0 + e), 1e-9 * kE);
    EXPECT_NEAR(s.cauchy(0, 1), 0.0, 1e-9 * kE);
    EXPECT_NEAR(s.zz, lambda * Exx / (1.0 + e), 1e-9 * kE);
    // Plane stress: λ* = Eν/(1 − ν²) and no σ_zz.
    const ElasticMaterial ps(kE, kNu, kRho, PlaneState::Stress);
    const SaintVenantKirchhoff lawPs(ps);
    EXPECT_NEAR(lawPs.lambda(), kE * kNu / (1.0 - kNu * kNu), 1e-9 * kE);
    EXPECT_EQ(lawPs.cauchy(F).zz, 0.0);
}

TEST(SaintVenantKirchhoff, SmallStrainIsHookesLaw) {
    // F = I + ε with ε ~ 1e-5: σ = C:ε + O(|ε|²), so σ / |ε| matches Hooke's rate to 1e-4.
    for (PlaneState plane : {PlaneState::Strain, PlaneState::Stress}) {
        const ElasticMaterial m(kE, kNu, kRho, plane);
        Mat eps;
        eps << 1.0e-5, 0.4e-5, 0.4e-5, -0.7e-5;
        const KirchhoffStress s = SaintVenantKirchhoff(m).cauchy(Mat::Identity() + eps);
        const StressRate hooke = HookeJaumann(m).rate(Mat::Zero(), eps);
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
                EXPECT_NEAR(s.cauchy(a, b), hooke.inPlane(a, b), 1e-4 * kE * 1e-5);
        EXPECT_NEAR(s.zz, hooke.zz, 1e-4 * kE * 1e-5);
    }
}

TEST(SaintVenantKirchhoff, FiniteRotationIsObjective) {
    // A rigid rotation leaves no stress, and a rotated stretch rotates the stress:
    // σ(R U) = R σ(U) Rᵀ. The small-strain measure ½(F + Fᵀ) − I would give −(1 − cos 60°)
    // = −0.5 on the diagonal, a stress of order E.
    const SaintVenantKirchhoff law(ElasticMaterial(kE, kNu, kRho));
    const Mat R = rotation(std::numbers::pi / 3.0);
    const KirchhoffStress r = law.cauchy(R);
    EXPECT_LT(r.cauchy.norm(), 1e-9 * kE);
    EXPECT_LT(std::abs(r.zz), 1e-9 * kE);
    Mat U;
    U << 1.05, 0.02, 0.02, 0.97;
    const Mat expected = R * law.cauchy(U).cauchy * R.transpose();
    EXPECT_LT((law.cauchy(R * U).cauchy - expected).norm(), 1e-9 * kE);
}

namespace {
SolidParameters kirchhoff() {
    SolidParameters p;
    p.law = ConstitutiveLaw::SaintVenantKirchhoff;
    return p;
}
} // namespace

TEST(SaintVenantKirchhoff, NeedsTheTotalLagrangianForm) {
    SolidParameters p = kirchhoff();
    p.momentumForm = MomentumForm::Z19;
    EXPECT_THROW(p.validate(), InputError);
    EXPECT_NO_THROW(kirchhoff().validate());
}

TEST(SaintVenantKirchhoff, FreeBarTurnedThroughNinetyDegreesStaysUnstressed) {
    // A free bar 0.1 m × 0.02 m spun about its centre at ω = 10π rad/s turns 90° in 0.05 s.
    // The spin's own stress is the centrifugal ρω²L²/8 ≈ 1.2e-3 E (about twice that at the
    // peaks of the axial ringing a sudden spin-up starts); a non-objective strain would give
    // |σ| ~ E at 90°. The bound 1e-2 E separates the two by two orders of magnitude.
    const Real L = 0.1, H = 0.02, dx = 0.005, omega = 10.0 * std::numbers::pi;
    const ElasticMaterial m(kE, kNu, kRho);
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = -L / 2;
    hi[0] = L / 2;
    lo[1] = -H / 2;
    hi[1] = H / 2;
    SolidParticles p = PlateBuilder::rectangle(lo, hi, dx, kRho);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.velocity[i][0] = -omega * p.position[i][1];
        p.velocity[i][1] = omega * p.position[i][0];
    }
    SolidSolver s(std::move(p), m, dx, kirchhoff());
    const Real dt = s.stableTimeStep();
    Real worst = 0.0, angle = 0.0;
    while (s.time() < 0.05) {
        s.step(dt, {});
        for (std::size_t i = 0; i < s.particles().size(); ++i)
            worst = std::max(worst, s.particles().stress[i].norm());
    }
    // The bar's axis turned by about 90° (it is free: ω stays, up to the stretch's inertia).
    const SolidParticles& q = s.particles();
    Vec axis = Vec::Zero();
    for (std::size_t i = 0; i < q.size(); ++i)
        axis += (q.initialPosition[i][0] > 0.0 ? 1.0 : -1.0) * q.position[i];
    angle = std::atan2(axis[1], axis[0]);
    EXPECT_NEAR(angle, std::numbers::pi / 2.0, 0.1);
    EXPECT_LT(worst, 1e-2 * kE);
    EXPECT_GT(worst, 1e-5 * kE); // the centrifugal stress is there: the test sees stresses
}
