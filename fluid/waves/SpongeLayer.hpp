#pragma once
/// \file SpongeLayer.hpp
/// Passive wave absorption at the far end of the tank, Z19 (28): at the end of each time step the
/// velocity of every fluid particle in x_s ≤ x ≤ x_s + l_s is multiplied by
///     μ(x) = 1 − c_a [exp(((x − x_s)/l_s)^{n_a}) − 1]/(e − 1),
/// μ = 1 before the layer and μ = 1 − c_a beyond it (Z19: c_a = 0.1, n_a = 6). The exponential
/// profile starts with zero slope (all derivatives up to order n_a − 1 vanish at x_s), so the
/// layer's entrance reflects little. Z19 gives no length; NUMERICS §5 suggests one to two
/// wavelengths.
///
/// **Δt dependence** (Z19 is silent): because μ is applied once per step, the damping per unit
/// time is −ln(μ)/Δt, so halving Δt doubles the absorption rate and changes the results. The
/// optional Δt-independent form applies μ^(Δt/Δt_ref) instead, which damps as μ would at the
/// reference step Δt_ref whatever the actual step; it is off by default (dtRef = 0) to reproduce
/// Z19 as written.
///
/// **A second layer at the left end** (not in Z19, whose tanks have the wavemaker there): a
/// tank with no wavemaker, such as a floe released on still water, radiates waves both ways;
/// `leftLength` > 0 adds the mirror image of the same profile over [x_L, x_L + l_L] (x_L the
/// tank's left end), growing towards x_L, so that both ends absorb.
///
/// Header-only: the factor is evaluated per particle in the solver's hot loop.

#include "core/Error.hpp"
#include "core/Types.hpp"

#include <cmath>
#include <numbers>
#include <span>
#include <sstream>
#include <stdexcept>

namespace floe {

/// Case keys (`sponge.*`) of the sponge layer.
struct SpongeParams {
    Real start = 0.0;  ///< sponge.start x_s [m]
    Real length = 0.0; ///< sponge.length l_s [m], > 0
    Real ca = 0.1;     ///< sponge.ca c_a ∈ (0, 1]: 1 − c_a is the factor at the far end
    Real na = 6.0;     ///< sponge.na n_a > 0: the profile exponent
    Real dtRef = 0.0;  ///< sponge.dt_ref Δt_ref [s]: > 0 enables μ^(Δt/Δt_ref); 0 = Z19's form
    int axis = 0;      ///< the coordinate along the tank (x)
    Real leftLength = 0.0; ///< sponge.left_length l_L [m]: > 0 adds the mirrored left layer
    Real leftEnd = 0.0;    ///< x_L: the tank's left end, where the left layer is strongest
};

class SpongeLayer {
  public:
    /// Throws InputError naming the key: `sponge.start` (non-finite), `sponge.length` (≤ 0),
    /// `sponge.ca` (outside (0, 1]), `sponge.na` (≤ 0), `sponge.dt_ref` (< 0).
    explicit SpongeLayer(const SpongeParams& p) : p_(p) {
        if (!std::isfinite(p.start)) fail("sponge.start", "must be a finite position [m]", p.start);
        if (!(p.length > 0.0) || !std::isfinite(p.length))
            fail("sponge.length", "must be a positive finite length [m]", p.length);
        if (!(p.ca > 0.0 && p.ca <= 1.0)) fail("sponge.ca", "must lie in (0, 1]", p.ca);
        if (!(p.na > 0.0) || !std::isfinite(p.na)) fail("sponge.na", "must be > 0", p.na);
        if (!(p.dtRef >= 0.0) || !std::isfinite(p.dtRef))
            fail("sponge.dt_ref", "must be >= 0 (0 disables the Δt-independent form) [s]", p.dtRef);
        if (p.axis < 0 || p.axis >= kDim) throw std::invalid_argument("SpongeLayer: bad axis");
        if (!(p.leftLength >= 0.0) || !std::isfinite(p.leftLength))
            fail("sponge.left_length", "must be >= 0 (0: no left layer) [m]", p.leftLength);
    }

    const SpongeParams& params() const { return p_; }

    /// Z19 (28) μ(x), times the mirrored left layer's when there is one.
    Real factor(Real x) const {
        Real mu = profile((x - p_.start) / p_.length);
        if (p_.leftLength > 0.0) mu *= profile((p_.leftEnd + p_.leftLength - x) / p_.leftLength);
        return mu;
    }
    /// Whether x lies in a layer (μ < 1 possible).
    bool inside(Real x) const {
        return x > p_.start || (p_.leftLength > 0.0 && x < p_.leftEnd + p_.leftLength);
    }

    /// The factor actually applied after a step of length dt: μ(x), or μ(x)^(dt/Δt_ref) when the
    /// Δt-independent form is on. With c_a = 1 the far end has μ = 0 and stays 0.
    Real stepFactor(Real x, Real dt) const {
        const Real mu = factor(x);
        if (p_.dtRef <= 0.0 || mu == 1.0) return mu;
        return std::pow(mu, dt / p_.dtRef);
    }

    /// Multiplies velocities[i] by stepFactor(positions[i][axis], dt). Pass the fluid particles
    /// only (Z19 damps the fluid; boundaries have prescribed velocities).
    void apply(std::span<const Vec> positions, std::span<Vec> velocities, Real dt) const {
        if (positions.size() != velocities.size())
            throw std::invalid_argument(
                "SpongeLayer::apply: positions and velocities differ in size");
        for (std::size_t i = 0; i < positions.size(); ++i) {
            const Real x = positions[i][p_.axis];
            if (inside(x)) velocities[i] *= stepFactor(x, dt);
        }
    }

  private:
    /// 1 − c_a [exp(s^{n_a}) − 1]/(e − 1) for s in [0, 1]; 1 before, 1 − c_a beyond.
    Real profile(Real s) const {
        if (s <= 0.0) return 1.0;
        if (s >= 1.0) return 1.0 - p_.ca;
        return 1.0 - p_.ca * std::expm1(std::pow(s, p_.na)) / (std::numbers::e - 1.0);
    }
    [[noreturn]] static void fail(const char* key, const char* what, Real value) {
        std::ostringstream msg;
        msg << key << " " << what << ", got " << value;
        throw InputError(msg.str());
    }

    SpongeParams p_;
};

} // namespace floe
