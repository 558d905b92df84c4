#pragma once
/// \file RunLoop.hpp
/// The time loop of `floesph run` and the output it writes as it goes: the probes, the
/// snapshots and run.json, and how a run ends — completed, interrupted by a signal (a
/// snapshot to resume from), a numerical failure or an output fault (what was written so far
/// kept). One loop for every mode: what it steps is the Simulation (apps/Simulation.hpp).

#include "apps/Run.hpp"
#include "apps/io/ProbeWriter.hpp"
#include "apps/io/Progress.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Clock.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace floe::app {

class Simulation;
struct RunSummary;

class RunLoop {
  public:
    /// `sim` is built and its output folder prepared; the loop writes into settings().outDir.
    RunLoop(Simulation& sim, const std::filesystem::path& caseFile, const CaseConfig& config,
            const RunOptions& options, int threads);

    /// Step to case.t_end or to a signal; the exit code of runLoadedCase, before plots: 0
    /// completed, 1 numerical failure or output fault, 128 + signal when interrupted.
    int run(RunSummary& summary);

  private:
    void sampleProbes();
    void writeSnapshot();
    /// Write run.json with `status` and fill the summary.
    void finish(const std::string& status, RunSummary& summary);
    /// After a signal: the state now is a whole one, written as the snapshot to resume from.
    int stopInterrupted(int sig, RunSummary& summary);
    double wallSeconds() const;
    std::size_t snapshotCount() const { return snapshots_ ? snapshots_->count() : 0; }

    Simulation& sim_;
    const std::filesystem::path caseFile_;
    const RunOptions& options_;
    const int threads_;
    const std::filesystem::path outDir_;
    Real probeInterval_;
    Clock clock_;
    io::Progress progress_;
    io::RunReport report_;
    std::optional<io::SnapshotWriter> snapshots_;
    std::optional<io::ProbeWriter> probeFile_;
    std::vector<Real> probeValues_;
    Real nextProbe_ = 0.0, lastProbe_ = -1.0, lastSnapshot_ = -1.0;
    std::filesystem::path lastSnapshotFile_;
    std::chrono::steady_clock::time_point wall0_;
};

} // namespace floe::app
