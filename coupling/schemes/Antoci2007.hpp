#pragma once
/// \file Antoci2007.hpp
/// Antoci, Gallati & Sibilla (2007), "Numerical simulation of fluid–structure interaction by
/// SPH", Computers & Structures 85, 879–890, doi:10.1016/j.compstruc.2007.01.002; as
/// summarised in Z19 Table 1, second row (NUMERICS §4).
///
/// The interface pressure is an SPH sum of the fluid at an interface point off each surface
/// particle, and the solid receives it as a surface traction:
///   p_int,k = 2 Σ_b V_b p_b W(|r_int,k − r_b|),   r_int,k = x_k + ½ d n̂_k,
///   F_k     = −p_int,k Δr_k n̂_k   on surface particle k,   0 on interior particles.
/// Readings of what the table leaves open:
/// - x_k is surface particle k of the ordered loop (InterfaceGeometry), n̂_k its outward normal
///   from the neighbouring surface particles, d the *solid* spacing; r_int,k = x_k + ½ d n̂_k
///   is the table's r_s + (a + ½) d n̂_s read from the surface particle above s, so every solid
///   particle of one column shares one interface point.
/// - The factor 2 is the table's: the interface point sees fluid on one side only, so the sum
///   over a full half-support is ½ of a Shepard sum. V_b = m_b/ρ_b, p_b from the EOS.
/// - Δr_k is InterfaceGeometry::length() (½|x_k − x_{k−1}| + ½|x_{k+1} − x_k| at the current
///   positions): on a straight lattice side it is d, and it follows the stretching of the
///   surface. Units: p [Pa] × Δr [m] = N/m, the 2-D load.
/// - Fluid side: the whole layer is PressureSource::External; each solid particle carries the
///   p_int of its surface particle (geometry.surfaceOf()), evaluated at the start of the step.
///   The load is evaluated again from the fluid after the step.
/// - Two-sided dummies (coupling.two_sided_dummies, for solids thinner than 2h_f): a layer
///   particle shows the fluid in front of it the p_int of its own surface particle and the
///   fluid behind it the p_int of the surface particle on the far side
///   (InterfaceGeometry::oppositeOf) when that one lies within the fluid kernel's reach 2h_f
///   (across a thin plate; else its own p_int), and the interface sums read only the fluid in front
///   of the interface point — the one-sided sum the factor 2 assumes. Off, the sums take every
///   fluid particle within the support, which on a thin plate includes the far face's water.
/// - p_int is not clamped at zero: a fluid under tension near the solid pulls on it, as it does
///   through the Adami dummies of the other schemes (Z19's included).
/// - The fluid's pressure reaction on the layer is recorded (recordForce) only so that the
///   coupled step can report the momentum imbalance; the load does not use it. The traction
///   is not the reaction of what the fluid received, so momentum is not conserved pair by pair.
/// Known bias: the half-support sum is a kernel average of the fluid pressure, centred
/// ≈ 0.42 h inside the fluid (Wendland C2, 2-D), so under a hydrostatic column it reads the
/// pressure 0.42 h above the interface: a load short by 0.42 h/H. On the contract still column
/// (H = 0.2 m, h = 0.015 m) that is −3.2 %, measured −4.0 % (−4.2 % at half the solid spacing)
/// with the truncated supports at the tank's corners; the contract's 2 % is not met at this
/// fluid resolution. The bias halves with h; it is the scheme's, not tuned away.
/// No constants.

#include "core/CellGrid.hpp"
#include "coupling/InterfaceScheme.hpp"
#include "coupling/schemes/FluidSampling.hpp"

namespace floe {

class Antoci2007 final : public InterfaceScheme {
  public:
    SchemeInfo info() const override;
    void fillDummyLayer(const InterfaceState& state, BoundaryParticles& dummy) override;
    void computeSolidLoad(const InterfaceState& state, const BoundaryParticles& dummy,
                          std::span<Vec> force) override;

    /// p_int,k for every loop position k of state.geometry, from the fluid as it is now.
    /// `oneSided`: sum only the fluid in front of each interface point (two-sided dummies).
    const Field<Real>& interfacePressure(const InterfaceState& state, bool oneSided = false);

  private:
    CellGrid grid_;
    Field<Vec> points_;
    Field<FluidSample> samples_;
    Field<Real> pInt_;
};

} // namespace floe
