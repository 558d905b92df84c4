#pragma once
/// \file Resume.hpp
/// `floesph run CASE --resume SNAPSHOT`: continue a fluid run from one of its snapshots.
///
/// The case is built as usual (same file, same overrides as the run that wrote the snapshot),
/// then the fluid particles take the snapshot's position, velocity and density, matched by id;
/// masses, walls and the wavemaker come from the build (the piston from the snapshot's time).
/// The rates the integrator carries between steps (acceleration, Dρ/Dt, XSPH velocity) are not
/// in a snapshot: they are evaluated afresh at the snapshot's state, as at t = 0, so a resumed
/// run follows the uninterrupted one closely but not to the last bit (tests/apps/ResumeTest).

#include "apps/CaseBuilder.hpp"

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

} // namespace floe::app
