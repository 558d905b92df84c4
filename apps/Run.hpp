#pragma once
/// \file Run.hpp
/// `floesph run`: read a case, build it, step it to the end, write the output folder.

#include "apps/CaseConfig.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Error.hpp"
#include "fluid/FluidSolver.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace floe::app {

struct RunOptions {
    int threads = 0;   ///< 0: OpenMP's default (all cores)
    bool plots = true; ///< make the plots the case asks for
    bool progress = true;
    /// A snapshot of an earlier run of the same case to continue from (any mode;
    /// apps/Resume.hpp). Empty: start at t = 0.
    std::filesystem::path resumeFrom;
    /// The command line's case overrides ("--section.key=value"), for the resume command an
    /// interrupted run prints.
    std::vector<std::string> overrides;
};

/// The run's settings that are not physics: read and checked before anything is written.
struct RunSettings {
    Real tEnd = 0.0;
    std::filesystem::path outDir;
    Real snapshotInterval = 0.0;
    Real probeInterval = 0.0;
    std::vector<std::string> plots;
};

/// case.t_end, output.dir, output.snapshot_interval, probes.interval, output.plots. Throws
/// InputError.
RunSettings readSettings(const CaseConfig& c);

/// The fluid and every boundary set of `solver` for a snapshot (`idScratch` holds the ids).
std::vector<io::ParticleSetView> fluidViews(const FluidSolver& solver, Field<Real>& idScratch);

/// The wave the piston makes, from linear and second-order Stokes theory (WaveTheory), for the
/// post-processing (post/plot_wave_tank.py, the floe scripts) to compare with: run.json "wave".
struct FluidSetup;
void writeWaveReport(io::JsonObject& w, const FluidSetup& setup);

/// Create the output folder and clear an earlier run's files from it; false (with the error
/// printed, naming output.dir's line) if it cannot be created.
bool prepareOutputFolder(const CaseConfig& c, const std::filesystem::path& dir);

/// The two lines printed when a run stops on a NumericalError.
void reportNumericalFailure(const NumericalError& e, std::size_t snapshots,
                            const std::filesystem::path& dir);

/// Remove what an earlier run of floesph left in `dir` (only our own file names), so that the
/// folder never mixes two runs.
void clearOldOutput(const std::filesystem::path& dir);

/// The command that continues an interrupted run from `snapshot` into `<outDir>_resumed`: the
/// same case file, overrides and thread count (README, "Stopping and resuming a run").
std::string resumeCommand(const std::filesystem::path& caseFile, const RunOptions& options,
                          int threads, const std::filesystem::path& outDir,
                          const std::filesystem::path& snapshot);

/// Exit codes: 0 success, 1 numerical failure or the output could not be written (output so
/// far kept), 2 bad input (nothing written), 3 the run succeeded but a plot could not be made,
/// 130 / 143 interrupted by SIGINT / SIGTERM (a snapshot to resume from written).
int runCase(const std::filesystem::path& caseFile, const std::vector<std::string>& overrides,
            const RunOptions& options);

struct RunSummary;
/// Run a case already loaded from `caseFile` (any mode: apps/Simulation.hpp); same exit codes
/// as runCase. When `summary` is given it is filled (also after a numerical failure).
int runLoadedCase(const std::filesystem::path& caseFile, const CaseConfig& config,
                  const RunOptions& options, RunSummary* summary = nullptr);

} // namespace floe::app
