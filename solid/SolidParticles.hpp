#pragma once
/// \file SolidParticles.hpp
/// Structure-of-arrays store of the elastic-solid particles (NUMERICS §3). Every per-particle
/// field is listed once in visitFields(), which resize(), permute() and the output writers use,
/// so adding a field is one line there.

#include "core/Error.hpp"
#include "core/Types.hpp"

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace floe {

/// Per-particle state of an updated-Lagrangian elastic solid.
///
/// Stress convention: `stress` is the in-plane (kDim × kDim) Cauchy stress σ, tension positive.
/// In 2-D (plane strain, NUMERICS §3) the out-of-plane normal stress σ_zz is carried separately in
/// `stressZZ` so that the pressure and von Mises stress are the 3-D ones; in 3-D `stressZZ` is
/// unused (σ_zz lives in `stress`) and stays zero.
struct SolidParticles {
    Field<Vec> position;        ///< r_i [m]
    Field<Vec> velocity;        ///< v_i [m/s]
    Field<Vec> acceleration;    ///< total dv/dt of the last step [m/s²] (internal + gravity + F/m)
    Field<Vec> initialPosition; ///< r_i at t = 0, for displacement output [m]
    Field<Real> density;        ///< ρ_i [kg/m³]
    Field<Real> mass;           ///< m_i [kg] (per unit depth in 2-D)
    Field<Mat> stress;          ///< in-plane Cauchy stress σ_i [Pa]
    Field<Real> stressZZ;       ///< σ_zz in 2-D plane strain [Pa]; unused in 3-D
    Field<Mat> strainRate;      ///< ε̇_i = ½(∇v + ∇vᵀ) of the last step [1/s] (output)
    Field<Mat> spin;            ///< Ω_i = ½(∇v − ∇vᵀ) of the last step [1/s] (output)
    Field<std::uint8_t> clamped; ///< 1: velocity prescribed zero (stress still evolves)

    /// Call f(name, field) for every per-particle field, once each.
    template <class F> void visitFields(F&& f) {
        f(std::string_view("position"), position);
        f(std::string_view("velocity"), velocity);
        f(std::string_view("acceleration"), acceleration);
        f(std::string_view("initialPosition"), initialPosition);
        f(std::string_view("density"), density);
        f(std::string_view("mass"), mass);
        f(std::string_view("stress"), stress);
        f(std::string_view("stressZZ"), stressZZ);
        f(std::string_view("strainRate"), strainRate);
        f(std::string_view("spin"), spin);
        f(std::string_view("clamped"), clamped);
    }
    /// Read-only visit (output).
    template <class F> void visitFields(F&& f) const {
        const_cast<SolidParticles*>(this)->visitFields(
            [&f](std::string_view name, const auto& field) { f(name, field); });
    }

    std::size_t size() const { return position.size(); }

    /// Resize every field; new particles are value-initialised (zero vectors, zero stress,
    /// not clamped).
    void resize(std::size_t n) {
        visitFields([n](std::string_view, auto& field) {
            using T = typename std::decay_t<decltype(field)>::value_type;
            field.resize(n, zeroOf<T>());
        });
    }

    /// Append every field of `other` (its particles become size()..size()+other.size()-1).
    void append(const SolidParticles& other) {
        visitFields([&other](std::string_view name, auto& field) {
            other.visitFields([&](std::string_view otherName, const auto& source) {
                using Mine = std::decay_t<decltype(field)>;
                using Theirs = std::decay_t<decltype(source)>;
                if constexpr (std::is_same_v<Mine, Theirs>)
                    if (name == otherName) field.insert(field.end(), source.begin(), source.end());
            });
        });
    }

    /// Reorder every field so that new index k holds old particle order[k]. `order` must be a
    /// permutation of 0..size()-1.
    void permute(std::span<const Index> order) {
        if (order.size() != size())
            throw InputError("SolidParticles::permute: order has " + std::to_string(order.size()) +
                             " entries for " + std::to_string(size()) + " particles");
        visitFields([&order](std::string_view, auto& field) {
            auto copy = field;
            for (std::size_t k = 0; k < order.size(); ++k)
                field[k] = copy[static_cast<std::size_t>(order[k])];
        });
    }

    /// Throw InputError unless every field has size() entries (a store filled by hand).
    void checkConsistent() const {
        const std::size_t n = size();
        visitFields([n](std::string_view name, const auto& field) {
            if (field.size() != n)
                throw InputError("SolidParticles: field '" + std::string(name) + "' has " +
                                 std::to_string(field.size()) + " entries, expected " +
                                 std::to_string(n));
        });
    }

    /// V_i = m_i/ρ_i.
    Real volume(std::size_t i) const { return mass[i] / density[i]; }
    /// r_i − r_i(0).
    Vec displacement(std::size_t i) const { return position[i] - initialPosition[i]; }

  private:
    template <class T> static T zeroOf() {
        if constexpr (std::is_arithmetic_v<T>) {
            return T(0);
        } else {
            return T::Zero();
        }
    }
};

/// Mean normal stress of the 3-D tensor, tr σ / 3 (plane strain adds σ_zz in 2-D).
inline Real meanStress(const Mat& sigma, Real sigmaZZ) {
    if constexpr (kDim == 2) {
        return (sigma.trace() + sigmaZZ) / 3.0;
    } else {
        return sigma.trace() / 3.0;
    }
}

/// Pressure p = −tr σ / 3 (Z19 (3), NUMERICS §3), with σ_zz in 2-D.
inline Real pressureOf(const Mat& sigma, Real sigmaZZ) {
    return -meanStress(sigma, sigmaZZ);
}

/// s:s of the 3-D deviatoric stress s = σ + p I (σ_zz included in 2-D).
inline Real deviatorSquared(const Mat& sigma, Real sigmaZZ) {
    const Real m = meanStress(sigma, sigmaZZ);
    const Mat s = sigma - m * Mat::Identity();
    Real ss = s.squaredNorm();
    if constexpr (kDim == 2) ss += (sigmaZZ - m) * (sigmaZZ - m);
    return ss;
}

/// Von Mises equivalent stress √(3/2 s:s).
inline Real vonMises(const Mat& sigma, Real sigmaZZ) {
    return std::sqrt(1.5 * deviatorSquared(sigma, sigmaZZ));
}

} // namespace floe
