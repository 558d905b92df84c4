#pragma once
/// \file ElasticMaterial.hpp
/// Isotropic linear-elastic material (NUMERICS §3): Young's modulus E, Poisson ratio ν and
/// reference density ρ0, with the derived moduli and wave speeds, and in 2-D the idealisation
/// of the third direction (PlaneState).

#include "core/Error.hpp"
#include "core/Types.hpp"

#include <cmath>
#include <string>

namespace floe {

/// What a 2-D solid is of the third direction z (docs/NUMERICS.md, "Solid").
enum class PlaneState {
    /// ε_zz = 0 (a body long in z, or held between walls); σ_zz = λ tr ε follows and is tracked.
    Strain,
    /// σ_zz = 0 (a thin plate with free faces, e.g. a gate narrower than it is long): the
    /// in-plane law is Hooke's with ε_zz eliminated (Timoshenko & Goodier, Theory of
    /// Elasticity, §§ 7–8):
    ///   σ_xx = E/(1 − ν²) (ε_xx + ν ε_yy),  σ_yy = E/(1 − ν²) (ε_yy + ν ε_xx),
    ///   σ_xy = 2G ε_xy,
    /// i.e. 2G ε + λ* tr ε I with λ* = 2Gλ/(λ + 2G) = Eν/(1 − ν²) in place of Lamé's λ.
    Stress,
};

/// E, ν, ρ0 and what follows from them. Construction validates the inputs.
class ElasticMaterial {
  public:
    /// Throws InputError if E ≤ 0, ρ0 ≤ 0, ν ∉ (−1, 0.5), or any value is not finite, or for
    /// plane stress outside 2-D.
    ElasticMaterial(Real youngsModulus, Real poissonRatio, Real referenceDensity,
                    PlaneState plane = PlaneState::Strain)
        : E_(youngsModulus), nu_(poissonRatio), rho0_(referenceDensity), plane_(plane) {
        if (!std::isfinite(E_) || E_ <= 0.0)
            throw InputError("elastic material: Young's modulus E = " + std::to_string(E_) +
                             " Pa; it must be a positive number");
        if (!std::isfinite(nu_) || nu_ <= -1.0 || nu_ >= 0.5)
            throw InputError("elastic material: Poisson ratio nu = " + std::to_string(nu_) +
                             "; it must lie in (-1, 0.5) (0.5 is incompressible, which a "
                             "weakly compressible solid cannot represent)");
        if (!std::isfinite(rho0_) || rho0_ <= 0.0)
            throw InputError("elastic material: density rho0 = " + std::to_string(rho0_) +
                             " kg/m^3; it must be a positive number");
        if (plane_ == PlaneState::Stress && kDim != 2)
            throw InputError("elastic material: plane stress is a 2-D idealisation");
    }

    Real youngsModulus() const { return E_; }
    Real poissonRatio() const { return nu_; }
    Real referenceDensity() const { return rho0_; }
    PlaneState plane() const { return plane_; }
    /// Shear modulus G = E / (2(1 + ν)).
    Real shearModulus() const { return E_ / (2.0 * (1.0 + nu_)); }
    /// Bulk modulus K = E / (3(1 − 2ν)) of the 3-D material (the strain energy uses it in
    /// either plane state: with σ_zz = 0 the 3-D energy is the plane-stress one).
    Real bulkModulus() const { return E_ / (3.0 * (1.0 - 2.0 * nu_)); }
    /// The K of the in-plane law written as HookeJaumann writes it,
    ///   C:ε = 2G (ε − ⅓ tr ε I) + K_c tr ε I  (in-plane trace),
    /// i.e. K_c = λ_c + 2G/3: K itself in plane strain; in plane stress
    /// K_c = Eν/(1 − ν²) + 2G/3, from λ* of PlaneState::Stress.
    Real constitutiveBulkModulus() const {
        if (plane_ == PlaneState::Strain) return bulkModulus();
        return E_ * nu_ / (1.0 - nu_ * nu_) + 2.0 * shearModulus() / 3.0;
    }
    /// Bulk sound speed c_s = √(K_c/ρ0), the speed of Z19 (20): √(K/ρ0) in plane strain.
    Real bulkSoundSpeed() const { return std::sqrt(constitutiveBulkModulus() / rho0_); }
    /// P-wave speed √((K_c + 4G/3)/ρ0) = √((λ_c + 2G)/ρ0), the fastest in-plane signal
    /// (NUMERICS §3); in plane stress the plate's √(E/((1 − ν²)ρ0)).
    Real pWaveSpeed() const {
        return std::sqrt((constitutiveBulkModulus() + 4.0 * shearModulus() / 3.0) / rho0_);
    }
    /// The modulus of a plate's bending stiffness D = E_b H³/12: E/(1 − ν²) in plane strain,
    /// E in plane stress (a beam of free width).
    Real bendingModulus() const {
        return plane_ == PlaneState::Strain ? E_ / (1.0 - nu_ * nu_) : E_;
    }

  private:
    Real E_;
    Real nu_;
    Real rho0_;
    PlaneState plane_;
};

} // namespace floe
