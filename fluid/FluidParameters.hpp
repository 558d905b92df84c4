#pragma once
/// \file FluidParameters.hpp
/// Constants of the δ-SPH fluid (NUMERICS §2). The app fills them from case keys.

#include "core/Types.hpp"

namespace floe {

struct FluidParameters {
    Real dx = 0.0;         ///< particle spacing Δx [m]
    Real kappa = 1.3;      ///< h = κ Δx
    Real rho0 = 1000.0;    ///< reference density [kg/m³]
    Real soundSpeed = 0.0; ///< c_f [m/s], usually 10 u_max (Z19 (5))
    Real gamma = 7.0;      ///< Tait exponent
    Vec gravity = Vec::Zero();
    Real delta = 0.1;  ///< δ of the Antuono diffusion term, Z19 (12)
    Real alpha = 0.02; ///< Monaghan artificial viscosity α
    Real xsph = 0.0;   ///< XSPH ε̄, Z19 (18)
    Real cfl = 0.2;    ///< C_f of Z19 (21)
    /// Renormalisation matrix L_i = A_i^{-1} is used only where the smallest eigenvalue of the
    /// (symmetric) A_i is at least this; otherwise L_i = I. A_i ≈ I with a full support and its
    /// eigenvalue normal to a flat free surface is ≈ 0.5, so 0.2 keeps the correction at the
    /// surface and in corners (≈ 0.25) and drops it for splashes and nearly empty supports.
    Real renormMinEigenvalue = 0.2;
    Real densityMinRatio = 0.5; ///< watchdog: ρ/ρ0 must stay in [min, max]
    Real densityMaxRatio = 1.5;
    int reorderInterval = 25; ///< steps between re-sorting the store by cell (memory locality)
    /// Evaluate each fluid pair once and add it to both particles (ColouredPairs), instead of
    /// once from each side; the same equations, the sums in another order (`fluid.pair_loops`).
    bool halfPairs = false;
    /// Take the δ-term's density gradient ⟨∇ρ⟩^L from the mid-step force pass, at
    /// (x^{n+½}, ρ^{n+½}), instead of from a pass of its own at the end state where the
    /// continuity rate is evaluated (`fluid.delta_gradient = mid_step`, half pair loops only).
    /// One pair pass fewer per step; the δ-term lags by half a step, an O(Δt) change of a
    /// diffusion term that is itself O(h).
    bool midStepDensityGradient = false;
    /// Fluid particles must stay in this box (watchdog); default: unbounded.
    Vec domainMin = Vec::Constant(-1e30);
    Vec domainMax = Vec::Constant(1e30);
};

} // namespace floe
