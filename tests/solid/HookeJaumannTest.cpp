#include "solid/HookeJaumann.hpp"
#include "Rotation.hpp"
#include "core/CellGrid.hpp"
#include "core/NeighbourList.hpp"
#include "solid/ElasticMaterial.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SfdiGradient.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace floe;
using floe::test::rotation;

namespace {
const ElasticMaterial kRubber(1.4e6, 0.4, 1000.0);

Vec principal(const Mat& s) {
    Eigen::SelfAdjointEigenSolver<Mat> e;
    e.computeDirect(s); // closed form, as the library uses
    return e.eigenvalues();
}

Mat spinMatrix(Real omega) {
    Mat W = Mat::Zero();
    W(0, 1) = -omega;
    W(1, 0) = omega;
    return W;
}

Mat preStress() {
    Mat s = Mat::Zero();
    s(0, 0) = 3.0e4;
    s(1, 1) = -1.0e4;
    s(0, 1) = s(1, 0) = 2.0e4;
    if constexpr (kDim == 3) s(2, 2) = 5.0e3;
    return s;
}
} // namespace

TEST(HookeJaumann, PatchTestUniformStrainRateGivesHookesStressRate) {
    // A uniform strain rate on a lattice: the SFDI gradient is exact, so every particle,
    // surface ones included, gets exactly σ̇ = λ tr(ε̇) I + 2G ε̇ (plane strain: σ̇_zz = λ tr ε̇).
    const Real dx = 0.01;
    Vec hi = Vec::Constant(5 * dx);
    hi[0] = 10 * dx;
    hi[1] = 8 * dx;
    const auto x = PlateBuilder::rectangle(Vec::Zero(), hi, dx, 1000.0).position;
    const WendlandC2 k(1.3 * dx);
    CellGrid grid;
    grid.build(x, k.support());
    NeighbourList list;
    list.buildSelf(x, grid, k.support());

    Mat D = Mat::Zero();
    D(0, 0) = 0.2;
    D(1, 1) = -0.05;
    D(0, 1) = D(1, 0) = 0.07;
    Field<Vec> v(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        v[i] = D * x[i];

    const Real G = kRubber.shearModulus(), K = kRubber.bulkModulus();
    const Real lambda = K - 2.0 * G / 3.0;
    const Mat expected = lambda * D.trace() * Mat::Identity() + 2.0 * G * D;
    const HookeJaumann law(G, K);
    const SfdiGradient sfdi;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Mat L = sfdi.gradient(i, x, v, list.of(i), k);
        const StressRate r = law.rate(Mat::Zero(), L);
        EXPECT_LT((r.inPlane - expected).norm(), 1e-9 * expected.norm()) << "particle " << i;
        if constexpr (kDim == 2) {
            EXPECT_NEAR(r.zz, lambda * D.trace(), 1e-9 * std::abs(lambda * D.trace()));
        }
    }
}

TEST(HookeJaumann, JaumannRateIsTheDerivativeOfARotatedStress) {
    // d/dt (R(ωt) σ0 R(ωt)ᵀ) at t = 0 is Ωσ0 − σ0Ω = σ0Ωᵀ + Ωσ0 (Z19 (8)).
    const Real omega = 0.8;
    const HookeJaumann law(kRubber.shearModulus(), kRubber.bulkModulus());
    const StressRate r = law.rate(preStress(), spinMatrix(omega));
    const Real t = 1e-6;
    const Mat fd = (rotation(omega * t) * preStress() * rotation(omega * t).transpose() -
                    rotation(-omega * t) * preStress() * rotation(-omega * t).transpose()) /
                   (2 * t);
    EXPECT_LT((r.inPlane - fd).norm(), 1e-6 * fd.norm());
    EXPECT_EQ(r.zz, 0.0);
}

TEST(HookeJaumann, RigidRotationKeepsPrincipalStressesOverManySteps) {
    // A pre-stressed lattice in rigid rotation: positions follow R(ωt) exactly, velocities
    // v = Ω x; each step the SFDI gradient of the particle velocities drives the stress update.
    // Principal stresses must stay put and the principal axes must turn with the body.
    const Real dx = 0.01;
    Vec hi = Vec::Constant(4 * dx);
    hi[0] = 8 * dx;
    hi[1] = 6 * dx;
    auto x0 = PlateBuilder::rectangle(Vec::Zero(), hi, dx, 1000.0).position;
    Vec centre = Vec::Zero();
    for (const Vec& p : x0)
        centre += p / static_cast<Real>(x0.size());
    for (Vec& p : x0)
        p -= centre;
    const WendlandC2 k(1.3 * dx);
    const Real omega = 2.0, dt = 5.0e-3; // ω dt = 0.01; 2000 steps turn the body by 20 rad
    const int steps = 2000;
    const HookeJaumann law(kRubber.shearModulus(), kRubber.bulkModulus());
    const SfdiGradient sfdi;

    const std::size_t probe = x0.size() / 2;
    Mat sigma = preStress(), euler = preStress();
    Real szz = 1.0e3;
    Field<Vec> x(x0.size()), v(x0.size());
    // A rigid motion keeps every distance: the neighbour list of x0 holds throughout.
    CellGrid grid;
    NeighbourList list;
    grid.build(x0, k.support());
    list.buildSelf(x0, grid, k.support());
    for (int n = 0; n < steps; ++n) {
        // mid-step configuration, as the solver uses
        const Mat R = rotation(omega * (n + 0.5) * dt);
        for (std::size_t i = 0; i < x0.size(); ++i) {
            x[i] = R * x0[i];
            v[i] = spinMatrix(omega) * x[i];
        }
        const Mat L = sfdi.gradient(probe, x, v, list.of(probe), k);
        law.advance(sigma, szz, L, dt);
        euler += dt * law.rate(euler, L).inPlane;
    }
    const Vec p0 = principal(preStress()), p1 = principal(sigma);
    EXPECT_LT((p1 - p0).norm(), 1e-9 * p0.norm());
    EXPECT_NEAR(szz, 1.0e3, 1e-9);
    const Mat turned =
        rotation(omega * steps * dt) * preStress() * rotation(omega * steps * dt).transpose();
    // The Cayley rotation lags the exact one by O((ω dt)³) per step: 20 rad · 1e-4/12 ≈ 2e-4 rad.
    EXPECT_LT((sigma - turned).norm(), 1e-3 * p0.norm());
    // Forward Euler on the same rate inflates the principal stresses by (1 + (ω dt)²)^N ≈ 22 %:
    // the reason for the objective update.
    EXPECT_GT((principal(euler) - p0).norm(), 0.1 * p0.norm());
}

// advance2d, the lattice path's scalar form of advance(): the same update to round-off, in
// plane strain and in plane stress, for a rate with stretch, shear and a large spin (ω dt
// 0.5). Seen failing with the sign of the Cayley transform's b flipped.
TEST(HookeJaumann, Advance2dIsAdvanceInScalars) {
    if constexpr (kDim == 2) {
        for (PlaneState plane : {PlaneState::Strain, PlaneState::Stress}) {
            const HookeJaumann law(kRubber.shearModulus(), kRubber.bulkModulus(), plane);
            Mat L;
            L << 0.3, -40.0, 60.0, -0.2;
            const Real dt = 0.01;
            Mat sigma = preStress();
            Real zz = 2.0e3;
            law.advance(sigma, zz, L, dt);
            Mat s = preStress();
            Real szz = 2.0e3;
            law.advance2d(s(0, 0), s(0, 1), s(1, 0), s(1, 1), szz, L(0, 0), L(0, 1), L(1, 0),
                          L(1, 1), dt);
            EXPECT_LT((s - sigma).norm(), 1e-13 * sigma.norm()) << s << "\nvs\n" << sigma;
            EXPECT_NEAR(szz, zz, 1e-13 * std::abs(zz) + 1e-9);
            EXPECT_GT((sigma - preStress()).norm(), 0.1 * preStress().norm()); // it turned
        }
    }
}
