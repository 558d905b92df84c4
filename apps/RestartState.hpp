#pragma once
/// \file RestartState.hpp
/// The restart state in a snapshot (datasets /restart_<name>, io/SnapshotWriter.hpp): everything
/// the next step needs that the case, built again, does not give, so that `floesph run CASE
/// --resume SNAP` continues the run bit for bit (README, "Stopping and resuming a run").
///
/// Arrays (each /restart_<name>, 1-D float64; integers and flags as exact doubles):
///   format                 [kRestartFormat]
///   clock                  [origin, time, Kahan compensation, output index] of the driver's
///                          Clock: the resumed run lands on the same output times
///   probe_next             [time the next probe line is due]
///   fluid_<field>          every FluidParticles field in store order (position, velocity,
///                          density, mass, pressure, acceleration, density_rate,
///                          xsph_velocity), fluid_id, fluid_built_position (where the current
///                          neighbour lists were built)
///   fluid_clock            [time, steps (for the re-sort cadence), max speed, max accel]
///   boundary<k>_position, _velocity, _acceleration, _built_position, _pressure   per
///                          boundary set k
///   solid_<field>          every SolidParticles field (Vec: kDim values a particle, Mat:
///                          kDim² in Eigen's column order), solid_internal_acceleration
///   solid_clock            [time, steps, rates valid]
///   coupling_mean_velocity, coupling_mean_acceleration   the solid's averaged velocity and
///                          relaxed averaged acceleration (CoupledStepper::Carried)
///   coupling_sums          [interface work, external work, momentum imbalance, impulse]
///                          since t = 0 (probes W_interface, W_external; run.json)
///   coupling_last          [last load on the solid (kDim), its sub-steps] (the probe line)
///   tip_dx_t, tip_dx, tip_dy_t, tip_dy   the tip series so far (peaks in run.json)
///   reference_columns      [solid probe columns compared with references], and per column C
///                          reference<C>_t, reference<C>: its samples so far (Er_d)
/// A snapshot without them (written before they existed) resumes fluid runs the old,
/// approximate way (apps/Resume.hpp).

#include "apps/TipError.hpp"
#include "apps/io/SnapshotReader.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "coupling/CoupledStepper.hpp"
#include "fluid/FluidSolver.hpp"
#include "solid/SolidSolver.hpp"

#include <map>
#include <vector>

namespace floe::app {

inline constexpr double kRestartFormat = 1.0;

/// The driver loop's own state (apps/Run.cpp).
struct DriverState {
    Real clockOrigin = 0.0, time = 0.0, compensation = 0.0;
    long long outputIndex = 0;
    Real nextProbe = 0.0;
};

/// The coupled run's sums since t = 0 and its last step (apps/Simulation.hpp keeps them).
/// The sub-step counts in run.json count this run's steps, like "steps", and are not kept.
struct CouplingSums {
    Real work = 0.0, workExternal = 0.0, imbalance = 0.0, impulse = 0.0;
    Vec lastLoad = Vec::Zero();
    int lastSubSteps = 0;
    Series tipDx, tipDy;
    /// TipReferences::recorded(): the samples compared with the references, per probe column.
    std::map<std::size_t, Series> references;
};

void putDriver(std::vector<io::RestartArray>& out, const DriverState& d);
void putCoupling(std::vector<io::RestartArray>& out, const CoupledStepper::Carried& c,
                 const CouplingSums& s);
/// `c` must hold the stepper's arrays as built (their sizes are the expected ones).
void getCoupling(const io::SnapshotReader& r, CoupledStepper::Carried& c, CouplingSums& s);
void putFluid(std::vector<io::RestartArray>& out, const FluidSolverState& s);
void putSolid(std::vector<io::RestartArray>& out, const SolidSolverState& s);

/// Read back; InputError naming the file and the array when one is missing or of the wrong
/// length (the snapshot is then not of this case or of this version).
DriverState getDriver(const io::SnapshotReader& r);
/// `s` must hold the solver's state as built (its sizes are the expected ones).
void getFluid(const io::SnapshotReader& r, FluidSolverState& s);
void getSolid(const io::SnapshotReader& r, SolidSolverState& s);

} // namespace floe::app
