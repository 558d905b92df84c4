#include "coupling/schemes/Antoci2007.hpp"

#include <algorithm>

namespace floe {

SchemeInfo Antoci2007::info() const {
    return {"antoci2007",
            "Antoci, Gallati & Sibilla (2007), Comput. Struct. 85, 879-890 (Z19 Table 1)", false,
            true};
}

const Field<Real>& Antoci2007::interfacePressure(const InterfaceState& state, bool oneSided) {
    const InterfaceGeometry& g = state.geometry;
    const std::size_t m = g.loop().size();
    points_.resize(m);
    for (std::size_t k = 0; k < m; ++k)
        points_[k] = state.solid.position[static_cast<std::size_t>(g.loop()[k])] +
                     (0.5 * state.solidSpacing) * g.normal()[k];
    samples_.resize(m);
    sampleFluid(points_, state.fluid, state.eos, state.kernel, grid_, samples_,
                oneSided ? std::span<const Vec>(g.normal()) : std::span<const Vec>());
    pInt_.resize(m);
    for (std::size_t k = 0; k < m; ++k)
        pInt_[k] = 2.0 * samples_[k].sumVpW;
    return pInt_;
}

void Antoci2007::fillDummyLayer(const InterfaceState& state, BoundaryParticles& dummy) {
    dummy.pressureSource = BoundaryParticles::PressureSource::External;
    dummy.recordForce = true;
    const bool sided = dummy.twoSided();
    const Field<Real>& p = interfacePressure(state, sided);
    const Field<Index>& surfaceOf = state.geometry.surfaceOf();
    for (std::size_t i = 0; i < dummy.size(); ++i)
        dummy.pressure[i] = p[static_cast<std::size_t>(surfaceOf[i])];
    if (!sided) return;
    // The far face's p_int where that face is within the fluid kernel's reach (across a thin
    // plate); elsewhere (e.g. the rows along a plate's narrow end, whose "far face" is the
    // other end) the fluid behind a particle is beside it, and its own p_int stands.
    const Field<Index>& opposite = state.geometry.oppositeOf();
    const Field<Index>& loop = state.geometry.loop();
    const Real reach2 = state.kernel.support() * state.kernel.support();
    for (std::size_t i = 0; i < dummy.size(); ++i) {
        const auto q = static_cast<std::size_t>(opposite[i]);
        const bool across =
            (state.solid.position[static_cast<std::size_t>(loop[q])] - state.solid.position[i])
                .squaredNorm() <= reach2;
        dummy.backPressure[i] = p[across ? q : static_cast<std::size_t>(surfaceOf[i])];
    }
}

void Antoci2007::computeSolidLoad(const InterfaceState& state, const BoundaryParticles& dummy,
                                  std::span<Vec> force) {
    std::fill(force.begin(), force.end(), Vec::Zero());
    const InterfaceGeometry& g = state.geometry;
    const Field<Real>& p = interfacePressure(state, dummy.twoSided());
    for (std::size_t k = 0; k < g.loop().size(); ++k)
        force[static_cast<std::size_t>(g.loop()[k])] = -(p[k] * g.length()[k]) * g.normal()[k];
}

} // namespace floe
