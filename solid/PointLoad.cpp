#include "solid/PointLoad.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace floe {

PointLoad::PointLoad(Field<Index> particles, const Vec& force, Real rampTime)
    : particles_(std::move(particles)), force_(force), rampTime_(rampTime) {
    if (particles_.empty()) throw InputError("point load: no particle to load");
    if (!(rampTime_ >= 0.0))
        throw InputError("point load: ramp time " + std::to_string(rampTime_) + " must be >= 0");
    if (!force_.allFinite()) throw InputError("point load: the force must be finite");
}

Real PointLoad::ramp(Real t) const {
    if (t >= rampTime_) return 1.0;
    if (t <= 0.0) return 0.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * t / rampTime_));
}

void PointLoad::addForce(Real t, const SolidParticles& s, std::span<Vec> force) {
    applied_ = ramp(t) * force_;
    addShared(particles_, s, applied_, force);
}

} // namespace floe
