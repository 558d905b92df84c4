#pragma once
/// \file He2017.hpp
/// He et al. (2017), the comparison scheme of Z19 Table 1, fifth row (NUMERICS §4). The full
/// reference (authors, journal, DOI) is in Z19's reference list; it could not be found or
/// checked here, so only what Z19 Table 1 says of the scheme is used.
///
/// Fluid side: the solid particles are Adami dummies, as in Zhang2019. Solid side: the fluid
/// pressure integrated along the ordered interface,
///   F_k = −p_k Δr_k n̂_k   on surface particle k,   Δr_k = ½|x_k − x_{k−1}| + ½|x_{k+1} − x_k|,
/// and zero on interior particles.
/// Readings of what the table leaves open:
/// - The table prints F_s = p_s Δr_s n̂_s; with n̂ the outward normal a pressure pushes inward,
///   so the sign is −. The interface particles are the ordered surface loop of
///   InterfaceGeometry (2-D convex lattice bodies), Δr_k = InterfaceGeometry::length().
/// - p_k: the Adami pressure at the point x_k + c d n̂_k, d the solid spacing and c the constant
///   `he_offset`, evaluated from the fluid after the step with the Adami formula Z19 (22)–(23)
///   and the particle's averaged acceleration. With c = 0 (the default) this is the dummy
///   pressure of particle k itself, i.e. the literal table reading; the fluid solver's own
///   mid-step value is then used. A surface particle of a particle lattice lies ½ d inside the
///   body, so its Adami pressure is the pressure half a spacing below the interface: under a
///   still column the load is ρ g (H + d/2) per unit area, an O(d/H) excess. c = ½ evaluates
///   the pressure on the interface itself (where He's interface particles sit), removing it.
/// - Known failure of the contract still column (+23 % at solid spacing Δx_f, +27 % at ½Δx_f):
///   the plate runs on under the tank's side walls, and the surface particles under a wall
///   that see the fluid's corner within their support get the full Adami (Shepard-normalised)
///   pressure on their segment, though no fluid touches it. On the wetted part (0 ≤ x ≤ L)
///   the load is 1.025 and 1.012 ρgHL, the ½ d offset above. The scheme has no way of telling
///   a wall-covered surface from a wetted one (it sees only fluid and solid), so this is
///   reported, not patched (tests/coupling/SchemeMeasureTest.cpp).
/// - Two-sided dummies (coupling.two_sided_dummies): p_k is then the pressure the layer shows
///   the fluid in front of particle k, i.e. extrapolated from the water on k's own face only,
///   and the offset sampling reads only the fluid in front of the point. Off, on a plate
///   thinner than 2h_f the dry face's p_k includes the wet face's water.
/// - The pairwise pressure reaction is recorded (recordForce) only for the momentum report:
///   the load is not the reaction of what the fluid received, so momentum is not conserved
///   pair by pair.

#include "core/CellGrid.hpp"
#include "coupling/InterfaceScheme.hpp"
#include "coupling/schemes/FluidSampling.hpp"

namespace floe {

class He2017 final : public InterfaceScheme {
  public:
    /// `offset`: c, where p_k is sampled, in solid spacings outward of the surface particle.
    explicit He2017(Real offset = 0.0) : offset_(offset) {}
    SchemeInfo info() const override;
    void fillDummyLayer(const InterfaceState& state, BoundaryParticles& dummy) override;
    void computeSolidLoad(const InterfaceState& state, const BoundaryParticles& dummy,
                          std::span<Vec> force) override;

  private:
    Real offset_;
    CellGrid grid_;
    Field<Vec> points_;
    Field<FluidSample> samples_;
};

} // namespace floe
