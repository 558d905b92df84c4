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

  private:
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
