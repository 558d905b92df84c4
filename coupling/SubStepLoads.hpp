#pragma once
/// \file SubStepLoads.hpp
/// The solid's force in each sub-step of a coupled fluid step (CoupledStepper::advanceSolid):
/// the interface load held from the fluid step's end, plus the external loads (moorings, point
/// loads) evaluated at each sub-step's start, plus the interface springs
/// (CoupledStepper::setInterfaceStiffness). SolidSolver::steps runs the sub-steps in one
/// parallel region and calls the hooks here between them; sub-step k + 1's force is written
/// into the other of two buffers while the solver finishes k with its own.
///
/// The sums reported (the external loads' force and work, the springs' per-particle impulse
/// and work) are taken in the order the sub-steps ran one by one before the region existed, so
/// they are the same bit for bit: the external loads' in particle order per sub-step on one
/// thread, the springs' per particle.

#include "core/Types.hpp"
#include "solid/ExternalLoad.hpp"
#include "solid/SolidParticles.hpp"
#include "solid/SolidStepLoads.hpp"

#include <span>

namespace floe {

class SubStepLoads final : public SolidStepLoads {
  public:
    /// The interface springs of a fluid step: k_i, and the path the dummy layer was given,
    /// x0 + t v_layer, from whose departure they act.
    struct Springs {
        std::span<const Real> stiffness;
        std::span<const Vec> start;
        std::span<const Vec> layerVelocity;
    };
    /// Set up `count` sub-steps of `dts` from t0 under `load` (held), `external` (null or
    /// empty: none) and `springs` (empty stiffness: none), and prepare sub-step 0's force. The
    /// spans and `s` must outlive the sub-steps.
    void begin(const SolidParticles& s, int count, Real t0, Real dts, std::span<const Vec> load,
               ExternalLoads* external, const Springs& springs);

    /// Sub-step k's force (the interface load itself when nothing else acts).
    std::span<const Vec> force(int k) const override {
        return hasExternal_ || hasSprings_ ? std::span<const Vec>(total_[k & 1]) : load_;
    }
    /// External loads: sub-step k's work, then sub-step k + 1's loads (on one thread, in
    /// particle order, as the reported sums need).
    void stepped(int k) override;
    /// Springs without external loads: the same per particle, on every thread.
    void steppedChunk(int k, std::size_t begin, std::size_t end) override;

    /// The external loads' force summed over the solid and the sub-steps [N/m], and their work
    /// [J/m].
    const Vec& externalSum() const { return externalSum_; }
    Real externalWork() const { return externalWork_; }
    /// Per solid particle: the springs' force summed over the sub-steps, and their work.
    const Field<Vec>& springSum() const { return springSum_; }
    const Field<Real>& springWork() const { return springWork_; }

  private:
    /// Sub-step k's force for the particles [begin, end) with the springs (and the external
    /// loads, evaluated by the caller), and where they start.
    void springForces(int k, std::size_t begin, std::size_t end);
    /// The springs' (and the external loads') work over sub-step k for [begin, end).
    void springWorks(std::size_t begin, std::size_t end);
    /// Sub-step k's external loads on the loaded particles only (no springs).
    void loadedForces(int k);

    const SolidParticles* s_ = nullptr;
    int count_ = 0;
    Real t0_ = 0.0, dts_ = 0.0;
    std::span<const Vec> load_;
    ExternalLoads* external_ = nullptr;
    Springs springs_;
    bool hasExternal_ = false, hasSprings_ = false;
    Field<Vec> total_[2];      ///< interface + external + spring force, by sub-step parity
    Field<Vec> externalForce_; ///< the external loads of the latest sub-step
    Field<Vec> subStart_;      ///< positions at the start of the latest sub-step (work)
    Field<Vec> springForce_;   ///< the springs' force in the latest sub-step
    Field<Vec> springSum_;
    Field<Real> springWork_;
    Vec externalSum_ = Vec::Zero();
    Real externalWork_ = 0.0;
};

} // namespace floe
