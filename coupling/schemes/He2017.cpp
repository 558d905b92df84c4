#include "coupling/schemes/He2017.hpp"

#include <algorithm>

namespace floe {

SchemeInfo He2017::info() const {
    return {"he2017", "He et al. (2017), as in Z19 Table 1", false, true};
}

void He2017::fillDummyLayer(const InterfaceState&, BoundaryParticles& dummy) {
    dummy.pressureSource = BoundaryParticles::PressureSource::Adami;
    dummy.recordForce = true;
}

void He2017::computeSolidLoad(const InterfaceState& state, const BoundaryParticles& dummy,
                              std::span<Vec> force) {
    std::fill(force.begin(), force.end(), Vec::Zero());
    const InterfaceGeometry& g = state.geometry;
    const std::size_t m = g.loop().size();
    if (offset_ == 0.0) {
        for (std::size_t k = 0; k < m; ++k) {
            const auto i = static_cast<std::size_t>(g.loop()[k]);
            force[i] = -(dummy.pressure[i] * g.length()[k]) * g.normal()[k];
        }
        return;
    }
    points_.resize(m);
    for (std::size_t k = 0; k < m; ++k)
        points_[k] = state.solid.position[static_cast<std::size_t>(g.loop()[k])] +
                     (offset_ * state.solidSpacing) * g.normal()[k];
    samples_.resize(m);
    // Two-sided dummies: the sampling point reads only the fluid in front of it.
    sampleFluid(points_, state.fluid, state.eos, state.kernel, grid_, samples_,
                dummy.twoSided() ? std::span<const Vec>(g.normal()) : std::span<const Vec>());
    for (std::size_t k = 0; k < m; ++k) {
        const FluidSample& s = samples_[k];
        if (!(s.sumW > 0.0)) continue; // no fluid near: no load
        const auto i = static_cast<std::size_t>(g.loop()[k]);
        // Z19 (23) at the sampling point, with the particle's averaged acceleration.
        const Real p =
            (s.sumPW + (state.gravity - state.solidAcceleration[i]).dot(s.sumRhoRW)) / s.sumW;
        force[i] = -(p * g.length()[k]) * g.normal()[k];
    }
}

} // namespace floe
