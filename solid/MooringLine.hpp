#pragma once
/// \file MooringLine.hpp
/// A slack mooring line, Z19 (32) (NUMERICS §6): a spring between a material point of the solid
/// and a fixed anchor that pulls only when taut, F = k (l − l0) along the line for l > l0 and
/// zero otherwise. k is per metre of span in 2-D (N/m per m), so F is N per metre of span. The
/// attachment point is the mean position of the particles nearest the material point (as the
/// tip probes locate it); the force is shared among them in proportion to their mass.

#include "solid/ExternalLoad.hpp"

namespace floe {

class MooringLine final : public ExternalLoad {
  public:
    /// `attachment`: particle indices (non-empty); `restLength` l0 ≥ 0; `stiffness` k ≥ 0.
    /// Throws InputError otherwise.
    MooringLine(Field<Index> attachment, const Vec& anchor, Real stiffness, Real restLength);

    void addForce(Real t, const SolidParticles& s, std::span<Vec> force) override;
    Vec applied() const override { return applied_; }
    std::span<const Index> particles() const override { return attachment_; }

    /// Line tension of the last evaluation [N/m] (0 when slack).
    Real tension() const { return tension_; }
    /// The force law alone: tension for a line of length l.
    Real tensionAt(Real length) const;
    /// Mean position of the attachment particles in `s`.
    Vec attachmentPoint(const SolidParticles& s) const;
    const Vec& anchor() const { return anchor_; }
    Real restLength() const { return restLength_; }
    Real stiffness() const { return stiffness_; }

  private:
    Field<Index> attachment_;
    Vec anchor_;
    Real stiffness_, restLength_;
    Vec applied_ = Vec::Zero();
    Real tension_ = 0.0;
};

} // namespace floe
