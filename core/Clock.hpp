#pragma once
/// \file Clock.hpp
/// Simulated time. Steps land exactly on output times and on the end time, never leave a
/// sliver step behind (a remainder shorter than half a step is shared between two equal steps),
/// and time is summed with Kahan compensation so that millions of steps do not drift.

#include "core/Types.hpp"

namespace floe {

class Clock {
  public:
    /// `outputInterval` ≤ 0 means: no intermediate output times.
    Clock(Real tEnd, Real outputInterval, Real tStart = 0.0);

    Real time() const { return t_; }
    long long steps() const { return steps_; }
    bool finished() const { return t_ >= tEnd_; }
    Real endTime() const { return tEnd_; }

    /// The step to take next given the largest stable one: clipped to the next target (output
    /// time or end), and split evenly when a sliver would be left.
    Real proposeStep(Real dtStable) const;
    /// Advance by a step previously returned by proposeStep. Returns true when the new time is
    /// an output time (or the end).
    bool advance(Real dt);

    // Exact restart (apps/RestartState.hpp): the state advance() carries, read and restored
    // so that a resumed run proposes the same steps and lands on the same output times.
    Real origin() const { return tStart_; }
    Real compensation() const { return compensation_; }
    long long outputIndex() const { return outputIndex_; }
    /// Continue a clock made with the same end, interval and origin from time t (the step
    /// count starts again at 0: it counts this run's steps).
    void restore(Real t, Real compensation, long long outputIndex) {
        t_ = t;
        compensation_ = compensation;
        outputIndex_ = outputIndex;
    }

  private:
    Real nextTarget() const;

    Real tEnd_;
    Real interval_;
    Real t_;
    Real compensation_ = 0.0;
    long long steps_ = 0;
    long long outputIndex_ = 0; ///< the last output time reached is outputIndex_ * interval_
    Real tStart_;
};

} // namespace floe
