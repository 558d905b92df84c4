#pragma once
/// \file BodyMotion.hpp
/// Kinematics of one solid body measured from its particles (NUMERICS §6; Z19 §5.2–5.3):
/// the mass centroid and the best-fit rigid motion that carries the initial configuration
/// closest (mass-weighted least squares) onto the current one. In 2-D the best rotation of the
/// centred point sets X_i → x_i is θ = atan2(Σ m_i X_i × x_i, Σ m_i X_i · x_i) (the 2-D
/// Procrustes/Kabsch solution), so pitch is well defined at any angle in (−π, π] and does not
/// depend on the body's bending, which has no net rotation to first order.

#include "core/Types.hpp"
#include "solid/SolidBody.hpp"
#include "solid/SolidParticles.hpp"

namespace floe {

/// The rigid motion x ≈ c + R(θ)(X − c0) of a body.
struct RigidFit {
    Vec centroid0 = Vec::Zero(); ///< mass centroid of the initial configuration
    Vec centroid = Vec::Zero();  ///< mass centroid now
    Real angle = 0.0;            ///< θ [rad], counter-clockwise positive
    Real mass = 0.0;             ///< Σ m_i
    /// Where the rigid motion puts the material point of initial position X.
    Vec apply(const Vec& X) const;
};

/// Best-fit rigid motion of `body` (2-D; in 3-D the angle is left zero).
RigidFit rigidFit(const SolidParticles& p, const SolidBody& body);

/// Mass-weighted mean velocity of `body`.
Vec bodyVelocity(const SolidParticles& p, const SolidBody& body);

/// Largest distance of a particle of `body` from where the rigid fit puts it [m]: the body's
/// deformation in one number (a torn body has pieces far from any rigid motion).
Real largestDeviation(const SolidParticles& p, const SolidBody& body, const RigidFit& fit);

/// The bounding box of the body's initial positions.
void initialBounds(const SolidParticles& p, const SolidBody& body, Vec& lo, Vec& hi);

} // namespace floe
