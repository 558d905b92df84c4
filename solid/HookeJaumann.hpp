#pragma once
/// \file HookeJaumann.hpp
/// Hypo-elastic constitutive rate with the Jaumann stress rate (Z19 (6)–(10), NUMERICS §3):
///   σ̇ = 2G ε̇' + K tr(ε̇) I + σ Ωᵀ + Ω σ,
///   ε̇ = ½(L + Lᵀ),  ε̇' = ε̇ − ⅓ tr(ε̇) I,  Ω = ½(L − Lᵀ),  L^{αβ} = ∂v^α/∂x^β.
/// In 2-D the trace is the in-plane one and the third direction is one of (ElasticMaterial.hpp):
///  - plane strain (ε̇_zz = 0, the default): σ_zz obeys σ̇_zz = −⅔ G tr(ε̇) + K tr(ε̇), with no
///    Jaumann term (Ω has no out-of-plane components);
///  - plane stress (σ_zz = 0): the same in-plane form with K replaced by
///    K_c = Eν/(1 − ν²) + 2G/3 (ElasticMaterial::constitutiveBulkModulus), which makes the
///    in-plane rate 2G ε̇ + Eν/(1 − ν²) tr(ε̇) I, and σ̇_zz = 0. The thickness change
///    ε_zz = −ν/(1 − ν) tr ε it implies is not fed back into the mass per area or the forces
///    (small strain: on the gate |ε| < 2 %).

#include "core/Types.hpp"
#include "solid/ElasticMaterial.hpp"

namespace floe {

/// A stress rate: in-plane part and (2-D) the out-of-plane normal component.
struct StressRate {
    Mat inPlane = Mat::Zero();
    Real zz = 0.0; ///< dσ_zz/dt in 2-D; zero in 3-D
};

/// Hooke's law in rate form with Jaumann rotation terms, for shear modulus G and bulk modulus K
/// (K_c of the material for plane stress).
class HookeJaumann {
  public:
    HookeJaumann(Real shearModulus, Real bulkModulus, PlaneState plane = PlaneState::Strain)
        : G_(shearModulus), K_(bulkModulus), plane_(plane) {}
    /// The law of `m` in its plane state.
    explicit HookeJaumann(const ElasticMaterial& m)
        : HookeJaumann(m.shearModulus(), m.constitutiveBulkModulus(), m.plane()) {}

    Real shearModulus() const { return G_; }
    Real bulkModulus() const { return K_; }
    PlaneState plane() const { return plane_; }

    static Mat strainRate(const Mat& L) { return 0.5 * (L + L.transpose()); }
    static Mat spin(const Mat& L) { return 0.5 * (L - L.transpose()); }

    /// The rate of Z19 (8) at stress σ for velocity gradient L.
    StressRate rate(const Mat& sigma, const Mat& L) const {
        const Mat D = strainRate(L);
        const Mat W = spin(L);
        StressRate r;
        r.inPlane = elasticRate(D) + sigma * W.transpose() + W * sigma;
        r.zz = outOfPlaneRate(D);
        return r;
    }

    /// Integrate the rate over dt with the stress and velocity gradient held fixed, objectively:
    ///   σ ← Q σ Qᵀ + dt C:ε̇,  Q = (I − ½dt Ω)⁻¹(I + ½dt Ω)
    /// (Hughes & Winget 1980). Q is the Cayley transform of Ω, an exact rotation, so a pure spin
    /// leaves the principal stresses unchanged to round-off; it agrees with σ + dt σ̇ of Z19 (8)
    /// to O(dt²) per step, whereas the forward-Euler update σ + dt σ̇ inflates the principal
    /// stresses by a factor (1 + dt² |Ω|²) each step.
    void advance(Mat& sigma, Real& sigmaZZ, const Mat& L, Real dt) const {
        const Mat D = strainRate(L);
        const Mat halfW = 0.5 * dt * spin(L);
        const Mat I = Mat::Identity();
        const Mat Q = (I - halfW).inverse() * (I + halfW);
        sigma = Q * sigma * Q.transpose() + dt * elasticRate(D);
        sigmaZZ += dt * outOfPlaneRate(D);
    }

    /// advance() in 2-D written out in scalars, for loops vectorised across particles
    /// (SolidSolver's lattice path); s = σ row-major, L row-major. The spin Ω = [[0, w], [−w, 0]]
    /// with w = ½(L₀₁ − L₁₀) makes the Cayley transform a rotation in closed form,
    ///   Q = [[a, b], [−b, a]],  a = (1 − c²)/(1 + c²),  b = 2c/(1 + c²),  c = ½ dt w,
    /// so σ ← Q σ Qᵀ + dt C:ε̇ needs one division and no matrix inverse. The same update as
    /// advance() to round-off (other operations in another order): the pair-list path keeps
    /// advance() so that its validated results stay bit for bit.
    void advance2d(Real& s00, Real& s01, Real& s10, Real& s11, Real& szz, Real l00, Real l01,
                   Real l10, Real l11, Real dt) const {
        const Real c = 0.25 * dt * (l01 - l10);
        const Real c2 = c * c, scale = 1.0 / (1.0 + c2);
        const Real a = (1.0 - c2) * scale, b = 2.0 * c * scale;
        // M = Q σ, then Q σ Qᵀ = M Qᵀ.
        const Real m00 = a * s00 + b * s10, m01 = a * s01 + b * s11;
        const Real m10 = a * s10 - b * s00, m11 = a * s11 - b * s01;
        const Real d01 = 0.5 * (l01 + l10), tr = l00 + l11;
        const Real twoG = 2.0 * G_, volumetric = K_ * tr - twoG * (tr / 3.0);
        s00 = (m00 * a + m01 * b) + dt * (twoG * l00 + volumetric);
        s01 = (m01 * a - m00 * b) + dt * (twoG * d01);
        s10 = (m10 * a + m11 * b) + dt * (twoG * d01);
        s11 = (m11 * a - m10 * b) + dt * (twoG * l11 + volumetric);
        szz += dt * (outOfPlaneFactor() * tr);
    }

  private:
    // σ̇_zz = factor × tr ε̇ (plane strain: K − ⅔G; plane stress and 3-D: 0).
    Real outOfPlaneFactor() const {
        return (kDim == 2 && plane_ == PlaneState::Strain) ? K_ - 2.0 * G_ / 3.0 : 0.0;
    }
    // C:ε̇ = 2G ε̇' + K tr(ε̇) I (in-plane components).
    Mat elasticRate(const Mat& D) const {
        const Real tr = D.trace();
        return 2.0 * G_ * (D - (tr / 3.0) * Mat::Identity()) + K_ * tr * Mat::Identity();
    }
    // Plane strain: ε̇_zz = 0, so ε̇'_zz = −⅓ tr ε̇. Plane stress: σ_zz stays 0.
    Real outOfPlaneRate(const Mat& D) const {
        if constexpr (kDim == 2) {
            if (plane_ == PlaneState::Stress) return 0.0;
            const Real tr = D.trace();
            return (K_ - 2.0 * G_ / 3.0) * tr;
        } else {
            return 0.0;
        }
    }

    Real G_;
    Real K_;
    PlaneState plane_;
};

} // namespace floe
