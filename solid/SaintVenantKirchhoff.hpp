#pragma once
/// \file SaintVenantKirchhoff.hpp
/// Hyper-elastic Saint Venant–Kirchhoff law (e.g. Bonet & Wood, Nonlinear Continuum Mechanics
/// for Finite Element Analysis, 2nd ed., §6.4.1): the stress is a function of the deformation
/// gradient F alone,
///   E = ½(FᵀF − I),  S = λ_c tr(E) I + 2G E  (second Piola–Kirchhoff),
///   P = F S  (first Piola–Kirchhoff),  σ = J⁻¹ F S Fᵀ  (Cauchy),  J = det F.
/// The law SPHinXsys runs its elastic gate with (test_2d_elastic_gate, SaintVenantKirchhoffSolid,
/// 2-D with the 3-D λ: plane strain), offered beside Z19's Hooke–Jaumann rate so that the gate
/// can say what the law changes (project issue 14).
/// Both reduce to Hooke's law at small strain; they part at finite strain, not at finite
/// rotation (both are objective). Needs F, so only MomentumForm::TotalLagrangian uses it.
///
/// 2-D: plane strain has E_zz = 0, so λ_c = λ and S_zz = λ tr E (σ_zz = S_zz/J with F_zz = 1);
/// plane stress uses λ_c = λ* = Eν/(1 − ν²) (PlaneState::Stress) and S_zz = 0, the same
/// in-plane moduli as HookeJaumann with K_c (ElasticMaterial::constitutiveBulkModulus).

#include "core/Types.hpp"
#include "solid/ElasticMaterial.hpp"

namespace floe {

/// Cauchy stress of a Saint Venant–Kirchhoff material: in-plane part and σ_zz (2-D).
struct KirchhoffStress {
    Mat cauchy = Mat::Zero();
    Real zz = 0.0;
};

class SaintVenantKirchhoff {
  public:
    /// λ_c = K_c − 2G/3 is Lamé's λ in plane strain and λ* in plane stress.
    explicit SaintVenantKirchhoff(const ElasticMaterial& m)
        : G_(m.shearModulus()), lambda_(m.constitutiveBulkModulus() - 2.0 * m.shearModulus() / 3.0),
          plane_(m.plane()) {}

    Real lambda() const { return lambda_; }

    /// S for the deformation gradient F (in-plane components).
    Mat secondPiola(const Mat& F) const { return secondPiolaOf(green(F)); }

    /// σ = J⁻¹ F S Fᵀ and, in 2-D plane strain, σ_zz = λ tr E / J.
    KirchhoffStress cauchy(const Mat& F) const {
        const Mat E = green(F);
        const Real J = F.determinant();
        KirchhoffStress s;
        s.cauchy = (F * secondPiolaOf(E) * F.transpose()) / J;
        if constexpr (kDim == 2) {
            if (plane_ == PlaneState::Strain) s.zz = lambda_ * E.trace() / J;
        }
        return s;
    }

  private:
    // Green–Lagrange strain E = ½(FᵀF − I).
    static Mat green(const Mat& F) { return 0.5 * (F.transpose() * F - Mat::Identity()); }
    Mat secondPiolaOf(const Mat& E) const {
        return lambda_ * E.trace() * Mat::Identity() + 2.0 * G_ * E;
    }

    Real G_;
    Real lambda_;
    PlaneState plane_;
};

} // namespace floe
