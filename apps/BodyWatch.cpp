#include "apps/BodyWatch.hpp"

#include "core/Error.hpp"
#include "solid/BodyMotion.hpp"

#include <sstream>

namespace floe::app {

BodyWatch::BodyWatch(const SolidParticles& p, const SolidBodies& bodies, std::optional<Box> tank,
                     Real margin)
    : bodies_(bodies), tank_(tank), margin_(margin) {
    for (const SolidBody& b : bodies_) {
        Vec lo, hi;
        initialBounds(p, b, lo, hi);
        bool clamped = false;
        for (std::size_t i = b.begin; i < b.end; ++i)
            clamped = clamped || p.clamped[i];
        // A clamped body (the gate) bends far more than a floe and cannot drift apart.
        tearLimit_.push_back(clamped ? -1.0 : 0.2 * (hi - lo).maxCoeff());
    }
}

void BodyWatch::check(Real t, const SolidParticles& p) const {
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
        const SolidBody& b = bodies_[k];
        if (tank_)
            for (std::size_t i = b.begin; i < b.end; ++i)
                if (!tank_->contains(p.position[i], margin_)) {
                    std::ostringstream m;
                    m << b.name << " left the tank at t = " << t << " s (solid particle " << i
                      << " at (" << p.position[i][0] << ", " << p.position[i][kUp] << "))";
                    throw NumericalError(m.str());
                }
        if (b.size() < 2 || tearLimit_[k] < 0.0) continue;
        const RigidFit fit = rigidFit(p, b);
        const Real d = largestDeviation(p, b, fit);
        if (d > tearLimit_[k]) {
            std::ostringstream m;
            m << b.name << " tore apart at t = " << t << " s: a particle lies " << d
              << " m from where the body's best-fit rigid motion puts it (limit " << tearLimit_[k]
              << " m, a fifth of its largest initial extent)";
            throw NumericalError(m.str());
        }
    }
}

} // namespace floe::app
