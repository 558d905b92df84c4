#pragma once
/// \file PointLoad.hpp
/// A prescribed line load (N per metre of span in 2-D) on the material point nearest a given
/// point, switched on smoothly: F(t) = F0 · ½(1 − cos(π t/T)) for t < T, F0 after (T = 0: at
/// once). The smooth ramp starts the load with zero rate, so it excites the body's fast modes
/// far less than a step would. Shared among the tied nearest particles by mass.

#include "solid/ExternalLoad.hpp"

namespace floe {

class PointLoad final : public ExternalLoad {
  public:
    /// `particles` non-empty, `rampTime` ≥ 0; InputError otherwise.
    PointLoad(Field<Index> particles, const Vec& force, Real rampTime);

    void addForce(Real t, const SolidParticles& s, std::span<Vec> force) override;
    Vec applied() const override { return applied_; }
    std::span<const Index> particles() const override { return particles_; }
    /// The ramp factor in [0, 1] at time t.
    Real ramp(Real t) const;

  private:
    Field<Index> particles_;
    Vec force_;
    Real rampTime_;
    Vec applied_ = Vec::Zero();
};

} // namespace floe
