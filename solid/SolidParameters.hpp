#pragma once
/// \file SolidParameters.hpp
/// Numerical constants of the solid solver, one member per case key, with range checks.

#include "core/Error.hpp"
#include "core/Types.hpp"

#include <cmath>
#include <string>

namespace floe {

/// Which sound speed sets the time step (Z19 (20)) and the artificial viscosity.
enum class SoundSpeed {
    Bulk,  ///< c_s = √(K/ρ0), as Z19 (20) prints it
    PWave, ///< √((K + 4G/3)/ρ0), the fastest signal; the safer choice (NUMERICS §3)
};

/// Discretisation of the stress divergence in the momentum equation.
enum class MomentumForm {
    /// Z19 (17): Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j²) ∇_i W_ij (symmetric SPH form, NUMERICS §3).
    Z19,
    /// The adjoint of the SFDI gradient: with L_i = Σ_j (v_j − v_i) ⊗ g_ij,
    /// g_ij = w_ij M_i⁻¹ r_ji (NUMERICS §3),
    ///   m_i dv_i/dt = V_i σ_i Σ_j g_ij − Σ_j V_j σ_j g_ji,
    /// which is −∂/∂v_i of the discrete stress power Σ_i V_i σ_i : L_i. Kinetic plus strain
    /// energy is then conserved by the semi-discrete scheme (not the case with Z19 (17) and an
    /// SFDI strain rate) and linear momentum still is, pair by pair. Not in Z19; an option.
    SfdiAdjoint,
    /// Total-Lagrangian SFDI (Bonet & Lok 1999; Ganzenmüller 2015, with the SFDI gradient in
    /// place of the corrected kernel gradient): neighbours, weights and M⁰_i are those of the
    /// initial (reference) configuration X, kept for the whole run. With
    /// g⁰_ij = w(|X_ji|) M⁰_i⁻¹ X_ji,
    ///   F_i = Σ_j (x_j − x_i) ⊗ g⁰_ij,   Ḟ_i = Σ_j (v_j − v_i) ⊗ g⁰_ij,   L_i = Ḟ_i F_i⁻¹,
    ///   m_i dv_i/dt = Σ_j (V⁰_i P_i g⁰_ij − V⁰_j P_j g⁰_ji),   P_i = J_i σ_i F_i⁻ᵀ,
    /// the adjoint of Ḟ (so KE + strain energy is conserved as with SfdiAdjoint) but with an
    /// operator that does not change as the particles move: the updated-Lagrangian forms have
    /// a geometric stiffness from the moving weights that, under stress, destabilises the
    /// particle-scale modes the SFDI fit cannot see (tensile instability, Belytschko et al.
    /// 2000); the reference-configuration operator has none. Viscosity and artificial stress
    /// keep their Z19 (17) pair form on the current neighbours. Valid while the reference
    /// neighbourhoods stay neighbourhoods (no fracture or large shear flow). Not in Z19.
    TotalLagrangian,
};

/// Which pairs MomentumForm::TotalLagrangian's viscosity (and XSPH) sum over, and where its
/// density comes from.
enum class SolidPairs {
    /// Lists of the current configuration, rebuilt as the particles move (every step, or with
    /// SolidParameters::neighbourSkin when a particle has moved half the skin); the density
    /// integrates the continuity equation Z19 (1) over them. The default.
    Current,
    /// The reference pairs the TL sums already hold, evaluated with the current positions and
    /// velocities (a pair that has moved beyond 2h adds an exact zero); the density is
    /// ρ_i = m_i / (V⁰_i J_i), J_i = det F_i, the TL reading of mass conservation. No
    /// current-configuration list is ever built, so a sub-step has no neighbour search and no
    /// continuity sum. It differs from Current only by pairs that come within 2h of each other
    /// from beyond it (their viscosity is left out) and by the density's discretisation
    /// (docs/PERFORMANCE.md, "Reference pairs for the solid"). Same validity as TL itself: the
    /// reference neighbourhoods must stay neighbourhoods. Not in Z19.
    Reference,
};

/// Constitutive law of the solid.
enum class ConstitutiveLaw {
    /// Hypo-elastic Hooke's law with the Jaumann rate, Z19 (6)–(10) (HookeJaumann.hpp): the
    /// stress is integrated from the strain rate.
    HookeJaumann,
    /// Hyper-elastic Saint Venant–Kirchhoff, S = λ tr(E) I + 2G E from F
    /// (SaintVenantKirchhoff.hpp), SPHinXsys's law for the elastic gate. Needs
    /// MomentumForm::TotalLagrangian (the only form that carries F). Not in Z19.
    SaintVenantKirchhoff,
};

/// Velocity gradient L_i = ∇v_i from which the strain rate and spin are computed.
enum class VelocityGradient {
    /// SFDI weighted least squares, Z19 (19) (SfdiGradient): exact for linear fields.
    Sfdi,
    /// Plain SPH gradient L_i = Σ_j V_j (v_j − v_i) ⊗ ∇_i W_ij (Gray, Monaghan & Swift 2001,
    /// eq. 2.6 form); not exact near free surfaces (kernel deficiency).
    Kernel,
    /// Renormalised (Randles & Libersky 1996) SPH gradient L_i = B_i A_i⁻¹ with
    /// B_i = Σ_j V_j (v_j − v_i) ⊗ ∇_i W_ij, A_i = Σ_j V_j (r_j − r_i) ⊗ ∇_i W_ij:
    /// exact for linear fields.
    KernelCorrected,
};

/// Parameters of SolidSolver. Defaults are the values used in the validation notes; every
/// member is meant to be set from a case key of the same name.
struct SolidParameters {
    /// h_s = kappa Δx_s (NUMERICS §1; Z19 gives no value).
    Real kappa = 1.3;
    /// Monaghan artificial viscosity α (linear term) for solid pairs.
    Real alpha = 1.0;
    /// Monaghan artificial viscosity β (quadratic term).
    Real beta = 0.0;
    /// XSPH ε̄ (Z19 (18)). 0 by default: in a solid, XSPH moves particles with a velocity other
    /// than the one the strain rate is computed from, so stress and deformation drift apart.
    Real xsph = 0.0;
    /// Artificial stress ε (Z19 (17): 0.3). Default 0: it cures the tensile instability of the
    /// updated-Lagrangian forms, which MomentumForm::TotalLagrangian does not have, and with TL
    /// it only adds energy (+25 % over 5 periods on the 4-layer plate without viscosity) and
    /// lengthens the bending period (+4 %); docs/SOLID_VALIDATION_NOTES.md. Set 0.3 with Z19.
    Real artificialStressEpsilon = 0.0;
    /// Artificial stress exponent n (Z19 (17): 4).
    int artificialStressExponent = 4;
    /// Courant factor C_s of Δt_s = C_s h_s / c (Z19 (20): 0.3).
    Real dtFactor = 0.3;
    /// Sound speed in the time step and the viscosity.
    SoundSpeed soundSpeed = SoundSpeed::Bulk;
    /// Stress divergence in the momentum equation (viscosity and artificial stress keep the
    /// Z19 (17) pair form either way). Default TotalLagrangian, not Z19 (17): with Z19 (17) and
    /// the updated-Lagrangian SFDI gradient the plate's bending period is 14–28 % long in the
    /// linear operator alone (first-order free-surface error) and worse at finite amplitude
    /// (particle-scale instability); see docs/SOLID_VALIDATION_NOTES.md. Z19 stays available
    /// for comparison with the paper.
    MomentumForm momentumForm = MomentumForm::TotalLagrangian;
    /// Constitutive law (Z19's Hooke–Jaumann by default).
    ConstitutiveLaw law = ConstitutiveLaw::HookeJaumann;
    /// Hourglass control γ of Ganzenmüller (2015), MomentumForm::TotalLagrangian only: a pair
    /// stiffness on the part of x_j − x_i that F_i (X_j − X_i) does not explain, which the SFDI
    /// strain cannot see. 0 (off) by default; an experiment (docs/SOLID_VALIDATION_NOTES.md).
    Real hourglassStiffness = 0.0;
    /// Velocity gradient for the strain rate and spin (Z19: SFDI). MomentumForm::SfdiAdjoint
    /// and TotalLagrangian are adjoints of the SFDI gradient only, so they require Sfdi.
    VelocityGradient velocityGradient = VelocityGradient::Sfdi;
    /// Skin of the current-configuration neighbour lists (viscosity, continuity, the updated-
    /// Lagrangian gradients), a fraction of the kernel support 2h. 0, the default: the lists are
    /// rebuilt at every step at radius 2h, in the cell order of that step's grid (and the
    /// drift reads the list of the step's start). > 0: Verlet lists at radius 2h (1 + skin),
    /// each in index order, rebuilt only when a particle has moved half the skin from where
    /// they were built (checked at the mid-step and end-of-step positions); pairs beyond 2h
    /// add exact zeros, so the results do not depend on the skin or on when the lists were
    /// rebuilt, only on the index order (round-off against skin 0).
    Real neighbourSkin = 0.0;
    /// MomentumForm::TotalLagrangian only: the pairs of the viscosity and the density's source
    /// (SolidPairs). With Reference the skin above has nothing to act on.
    SolidPairs pairs = SolidPairs::Current;
    /// Body acceleration [m/s²].
    Vec gravity = Vec::Zero();
    /// Watchdog: density must stay within [densityMin, densityMax] × ρ0.
    Real densityMin = 0.5;
    Real densityMax = 1.5;

    /// Throw InputError naming the first parameter out of range.
    void validate() const {
        auto check = [](bool ok, const char* name, Real value, const char* allowed) {
            if (!ok || !std::isfinite(value))
                throw InputError(std::string("solid parameter '") + name + "' = " +
                                 std::to_string(value) + " is out of range; allowed: " + allowed);
        };
        check(kappa >= 1.0 && kappa <= 3.0, "kappa", kappa, "1 <= kappa <= 3 (h = kappa dx)");
        check(alpha >= 0.0, "alpha", alpha, ">= 0");
        check(beta >= 0.0, "beta", beta, ">= 0");
        check(xsph >= 0.0 && xsph <= 1.0, "xsph", xsph, "0 <= xsph <= 1");
        check(artificialStressEpsilon >= 0.0 && artificialStressEpsilon <= 1.0,
              "artificialStressEpsilon", artificialStressEpsilon, "0 <= epsilon <= 1");
        check(artificialStressExponent >= 1 && artificialStressExponent <= 16,
              "artificialStressExponent", artificialStressExponent, "an integer in [1, 16]");
        check(hourglassStiffness >= 0.0, "hourglassStiffness", hourglassStiffness, ">= 0");
        check(dtFactor > 0.0 && dtFactor <= 1.0, "dtFactor", dtFactor, "0 < dtFactor <= 1");
        check(neighbourSkin >= 0.0 && neighbourSkin <= 1.0, "neighbourSkin", neighbourSkin,
              "0 <= neighbourSkin <= 1 (fraction of the kernel support)");
        for (int d = 0; d < kDim; ++d)
            check(std::isfinite(gravity[d]), "gravity", gravity[d], "finite components");
        check(densityMin > 0.0 && densityMin < 1.0, "densityMin", densityMin,
              "0 < densityMin < 1 (fraction of rho0)");
        if (momentumForm != MomentumForm::Z19 && velocityGradient != VelocityGradient::Sfdi)
            throw InputError("solid parameters 'momentumForm' = SfdiAdjoint or TotalLagrangian "
                             "need 'velocityGradient' = Sfdi (they are the adjoint of that "
                             "operator)");
        check(densityMax > 1.0, "densityMax", densityMax, "> 1 (fraction of rho0)");
        if (pairs == SolidPairs::Reference && momentumForm != MomentumForm::TotalLagrangian)
            throw InputError("solid parameter 'pairs' = Reference needs 'momentumForm' = "
                             "TotalLagrangian (the only form that has reference pairs)");
        if (law == ConstitutiveLaw::SaintVenantKirchhoff &&
            momentumForm != MomentumForm::TotalLagrangian)
            throw InputError("solid parameter 'law' = SaintVenantKirchhoff needs 'momentumForm' = "
                             "TotalLagrangian (the only form that carries the deformation "
                             "gradient F)");
    }
};

} // namespace floe
