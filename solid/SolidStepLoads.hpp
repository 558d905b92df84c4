#pragma once
/// \file SolidStepLoads.hpp
/// The external force of each step of SolidSolver::steps, which runs its steps in one parallel
/// region: the force of step k + 1 (a mooring's pull at the new positions, the interface
/// springs) is prepared by hooks the region calls once the positions of step k are final,
/// while the solver finishes step k with the force of step k. An implementation therefore keeps
/// two buffers and alternates between them.

#include "core/Types.hpp"

#include <cstddef>
#include <span>

namespace floe {

class SolidStepLoads {
  public:
    virtual ~SolidStepLoads() = default;
    /// The external force of step k: empty, or one force per particle [N; N/m in 2-D], read by
    /// every thread from step k's start to its end. Every step's has the size of step 0's.
    virtual std::span<const Vec> force(int k) const = 0;
    /// On one thread, once the positions at the end of step k are final (the velocities are
    /// not: the step's closing kick comes after), while the other threads go on with step k:
    /// prepare force(k + 1), leaving force(k) as it is. Step k + 1 reads it after a barrier.
    /// Not called after a step the watchdog stopped.
    virtual void stepped(int k) { (void)k; }
    /// On every thread of the region at the same point, for the particles [begin, end) whose
    /// positions and kicks that thread computes (the chunks of all threads cover every particle
    /// once): what stepped(k) does, for those particles only, so that it needs no barrier.
    /// Must not touch what stepped(k), which may run at the same time, reads or writes.
    virtual void steppedChunk(int k, std::size_t begin, std::size_t end) {
        (void)k;
        (void)begin;
        (void)end;
    }
};

/// One force held over every step (or none).
class HeldForce final : public SolidStepLoads {
  public:
    explicit HeldForce(std::span<const Vec> force = {}) : force_(force) {}
    std::span<const Vec> force(int) const override { return force_; }

  private:
    std::span<const Vec> force_;
};

} // namespace floe
