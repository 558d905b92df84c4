#include "solid/ExternalLoad.hpp"

#include <algorithm>
#include <limits>

namespace floe {

void ExternalLoads::add(std::unique_ptr<ExternalLoad> load) {
    const std::span<const Index> mine = load->particles();
    particles_.insert(particles_.end(), mine.begin(), mine.end());
    std::sort(particles_.begin(), particles_.end());
    particles_.erase(std::unique(particles_.begin(), particles_.end()), particles_.end());
    loads_.push_back(std::move(load));
}

void ExternalLoads::evaluateLoaded(Real t, const SolidParticles& s, Field<Vec>& force) {
    if (force.size() != s.size()) return evaluate(t, s, force);
    for (Index i : particles_)
        force[static_cast<std::size_t>(i)] = Vec::Zero();
    for (auto& l : loads_)
        l->addForce(t, s, force);
}

void ExternalLoads::evaluate(Real t, const SolidParticles& s, Field<Vec>& force) {
    force.resize(s.size());
    std::fill(force.begin(), force.end(), Vec::Zero());
    for (auto& l : loads_)
        l->addForce(t, s, force);
}

Real ExternalLoads::power(const SolidParticles& s, std::span<const Vec> force) const {
    Real p = 0.0;
    for (std::size_t i = 0; i < force.size(); ++i)
        if (!s.clamped[i]) p += force[i].dot(s.velocity[i]);
    return p;
}

void addShared(std::span<const Index> particles, const SolidParticles& s, const Vec& total,
               std::span<Vec> force) {
    Real mass = 0.0;
    for (Index i : particles)
        mass += s.mass[static_cast<std::size_t>(i)];
    for (Index i : particles) {
        const auto k = static_cast<std::size_t>(i);
        force[k] += (s.mass[k] / mass) * total;
    }
}

Field<Index> nearestMaterialPoint(const SolidParticles& s, const Vec& X, Real dx, Real reach) {
    Real dmin = std::numeric_limits<Real>::max();
    for (const Vec& x0 : s.initialPosition)
        dmin = std::min(dmin, (x0 - X).norm());
    Field<Index> out;
    if (!(dmin <= reach)) return out;
    for (std::size_t i = 0; i < s.size(); ++i)
        if ((s.initialPosition[i] - X).norm() <= dmin + 1e-6 * dx)
            out.push_back(static_cast<Index>(i));
    return out;
}

} // namespace floe
