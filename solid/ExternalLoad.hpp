#pragma once
/// \file ExternalLoad.hpp
/// Forces applied to the solid from outside the water (ARCHITECTURE, "External loads"): a
/// mooring line (MooringLine, Z19 (32)) and a prescribed point load (PointLoad). Each adds its
/// force to a per-particle force field and remembers what it applied, so the run can report the
/// reaction (the force on the anchor or on whatever holds the load) and the energy account can
/// include its work.

#include "core/Types.hpp"
#include "solid/SolidParticles.hpp"

#include <memory>
#include <span>
#include <vector>

namespace floe {

class ExternalLoad {
  public:
    virtual ~ExternalLoad() = default;
    /// Add this load's force at time t and the solid state `s` to `force` (one entry per solid
    /// particle, N per metre of span in 2-D).
    virtual void addForce(Real t, const SolidParticles& s, std::span<Vec> force) = 0;
    /// The total force the last addForce applied to the solid.
    virtual Vec applied() const = 0;
    /// The particles addForce writes to (the only entries of `force` it touches).
    virtual std::span<const Index> particles() const = 0;
    /// The force on the outside holder (anchor, loading device): −applied().
    Vec reaction() const { return -applied(); }
};

/// Several loads, evaluated together into one force field.
class ExternalLoads {
  public:
    void add(std::unique_ptr<ExternalLoad> load);
    bool empty() const { return loads_.empty(); }
    std::size_t size() const { return loads_.size(); }
    const ExternalLoad& operator[](std::size_t k) const { return *loads_[k]; }
    /// `force` ← Σ loads at (t, s); resized to the particle count (no allocation once sized).
    void evaluate(Real t, const SolidParticles& s, Field<Vec>& force);
    /// The same, for a `force` that holds +0 outside particles() (as evaluate leaves it, and as
    /// a sub-step loop that writes nothing else into it keeps it): only the loaded entries are
    /// reset, so a sub-step costs the loaded particles, not all n (a field of another size is
    /// evaluated in full).
    void evaluateLoaded(Real t, const SolidParticles& s, Field<Vec>& force);
    /// Every particle some load writes to, ascending, each once.
    std::span<const Index> particles() const { return particles_; }
    /// The power Σ_i F_i · v_i of `force` at the velocities of `s` (clamped particles excluded).
    Real power(const SolidParticles& s, std::span<const Vec> force) const;

  private:
    std::vector<std::unique_ptr<ExternalLoad>> loads_;
    Field<Index> particles_;
};

/// Add `total` to `force`, shared among `particles` in proportion to their mass (a load on a
/// material point that several tied particles represent).
void addShared(std::span<const Index> particles, const SolidParticles& s, const Vec& total,
               std::span<Vec> force);

/// The particles nearest the material point X (initial positions), ties within 1e-6 dx
/// included, or empty when none lies within `reach` of X. A point on a plate's mid-plane with
/// an even number of layers gets the two rows that straddle it.
Field<Index> nearestMaterialPoint(const SolidParticles& s, const Vec& X, Real dx, Real reach);

} // namespace floe
