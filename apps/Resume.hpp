#pragma once
/// \file Resume.hpp
/// `floesph run CASE --resume SNAPSHOT`: continue a run from one of its snapshots.
///
/// The case is built as usual (same file, same overrides as the run that wrote the snapshot)
/// and checked against the snapshot here. A snapshot with the restart state
/// (apps/RestartState.hpp; every mode) then gives the solvers and the driver loop
/// their whole state and the run continues bit for bit (tests/apps/ExactRestartTest).
/// An older snapshot without it resumes a fluid run approximately: the fluid particles take
/// the snapshot's position, velocity and density, matched by id, and the rates the integrator
/// carries (acceleration, Dρ/Dt, XSPH velocity) are evaluated afresh at that state, so the run
/// follows the uninterrupted one closely but not to the last bit (tests/apps/ResumeTest).

#include "apps/CaseBuilder.hpp"
#include "solid/SolidParticles.hpp"

#include <filesystem>

namespace floe::app {

struct ResumePoint {
    std::filesystem::path file;
    Real time = 0.0;
    long long step = 0;
};

/// Check that `snapshot` was written by this case (dimension, particle counts, ids, the
/// static walls' positions), that its time is before `tEnd` and that `outDir` is not the folder
/// it lies in (the run clears its output folder first); then load it into `setup.fluid`.
/// Throws InputError naming the file and what does not match.
ResumePoint loadResumeSnapshot(const std::filesystem::path& snapshot, FluidSetup& setup, Real tEnd,
                               const std::filesystem::path& outDir);

/// The same checks for a solid-mode run (dimension, time, folder, the solid's particle count
/// and clamps). Throws InputError.
ResumePoint checkSolidSnapshot(const std::filesystem::path& snapshot, const SolidParticles& solid,
                               Real tEnd, const std::filesystem::path& outDir);

} // namespace floe::app
