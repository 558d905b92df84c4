#include "apps/RunLoop.hpp"

#include "apps/Interrupt.hpp"
#include "apps/RestartState.hpp"
#include "apps/Simulation.hpp"
#include "apps/SourceId.hpp"
#include "apps/io/OutputError.hpp"
#include "core/Error.hpp"

#include <iostream>

#ifndef FLOESPH_VERSION
#define FLOESPH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace floe::app {

namespace {
/// A run resumed exactly continues the clock of the run it continues: same origin of the
/// output times, same compensation (apps/RestartState.hpp).
Clock startClock(const Simulation& sim) {
    const RunSettings& s = sim.settings();
    const std::optional<DriverState>& resumed = sim.driverState();
    Clock clock(s.tEnd, s.snapshotInterval, resumed ? resumed->clockOrigin : sim.startTime());
    if (resumed) clock.restore(resumed->time, resumed->compensation, resumed->outputIndex);
    return clock;
}
} // namespace

RunLoop::RunLoop(Simulation& sim, const fs::path& caseFile, const CaseConfig& config,
                 const RunOptions& options, int threads)
    : sim_(sim), caseFile_(caseFile), options_(options), threads_(threads),
      outDir_(sim.settings().outDir), probeInterval_(sim.settings().probeInterval),
      clock_(startClock(sim)), progress_(sim.settings().tEnd, options.progress ? stderr : nullptr) {
    report_.set("version", std::string(FLOESPH_VERSION));
    report_.set("source", std::string(sourceId()));
    report_.set("case_file", fs::absolute(caseFile).string());
    report_.set("case", config.flattened());
    sim_.describe(report_, threads_);
}

double RunLoop::wallSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

void RunLoop::sampleProbes() {
    sim_.sampleProbes(clock_.time(), probeValues_);
    probeFile_->write(clock_.time(), probeValues_);
    nextProbe_ = clock_.time() + probeInterval_;
    lastProbe_ = clock_.time();
}

void RunLoop::writeSnapshot() {
    lastSnapshotFile_ = outDir_ / io::SnapshotWriter::fileName(snapshots_->count());
    const DriverState d{clock_.origin(), clock_.time(), clock_.compensation(), clock_.outputIndex(),
                        nextProbe_};
    snapshots_->write(clock_.time(), sim_.startStep() + clock_.steps(), sim_.snapshotSets(),
                      sim_.restartArrays(d));
    lastSnapshot_ = clock_.time();
}

void RunLoop::finish(const std::string& status, RunSummary& summary) {
    summary.status = status;
    report_.set("status", status);
    sim_.summarise(report_, summary, clock_.time(), clock_.steps(), wallSeconds());
    report_.set("snapshots", static_cast<long long>(snapshotCount()));
    report_.write(outDir_ / "run.json");
}

int RunLoop::stopInterrupted(int sig, RunSummary& summary) {
    // The extra probe line keeps the schedule: a resumed run samples when this one would have.
    const Real due = nextProbe_;
    if (lastProbe_ != clock_.time()) sampleProbes();
    nextProbe_ = due;
    if (lastSnapshot_ != clock_.time()) writeSnapshot();
    probeFile_->close();
    report_.set("signal", std::string(signalName(sig)));
    report_.set("resume_from", fs::absolute(lastSnapshotFile_).string());
    const std::string cmd =
        resumeCommand(caseFile_, options_, threads_, outDir_, fs::absolute(lastSnapshotFile_));
    report_.set("resume_command", cmd);
    finish("interrupted", summary);
    std::cerr << "floesph: interrupted by " << signalName(sig) << " at t = " << clock_.time()
              << " s (step " << sim_.startStep() + clock_.steps() << "); snapshot "
              << lastSnapshotFile_.string() << " written, with the probes and run.json\n"
              << "floesph: to continue: " << cmd << "\n";
    return 128 + sig;
}

int RunLoop::run(RunSummary& summary) {
    wall0_ = std::chrono::steady_clock::now();
    try {
        snapshots_.emplace(outDir_);
        probeFile_.emplace(outDir_ / "probes.csv", sim_.probeNames());
        sim_.initialise();
        sampleProbes();
        if (const auto& resumed = sim_.driverState())
            nextProbe_ = resumed->nextProbe; // the schedule of the run continued
        writeSnapshot();
        while (!clock_.finished() && InterruptGuard::caught() == 0) {
            const Real dt = clock_.proposeStep(sim_.stableTimeStep());
            sim_.step(clock_.time(), dt);
            const bool output = clock_.advance(dt);
            sim_.afterStep(clock_.time());
            if (clock_.time() + 1e-12 >= nextProbe_ || output) sampleProbes();
            if (output) writeSnapshot();
            progress_.update(clock_.time(), clock_.steps(), dt, sim_.lastSubSteps());
        }
        progress_.finish();
        // The step in progress is done when a signal stops the loop.
        if (const int sig = InterruptGuard::caught(); sig != 0 && !clock_.finished())
            return stopInterrupted(sig, summary);
        probeFile_->close();
    } catch (const NumericalError& e) {
        progress_.finish();
        try {
            if (probeFile_) probeFile_->flush();
            finish(std::string("failed: ") + e.what(), summary);
        } catch (const io::OutputError& w) {
            std::cerr << "floesph: error: " << w.what() << "\n";
        }
        reportNumericalFailure(e, snapshotCount(), outDir_);
        return 1;
    } catch (const io::OutputError& e) {
        progress_.finish();
        std::cerr << "floesph: error: the output could not be written: " << e.what() << "\n";
        try {
            // run.json, when the disk still takes it: written whole or not at all.
            finish(std::string("failed: output: ") + e.what(), summary);
        } catch (const io::OutputError&) {
        }
        std::cerr << "floesph: the " << snapshotCount()
                  << " snapshot(s) and the probes written before it are kept in "
                  << outDir_.string() << "\n";
        return 1;
    }
    try {
        finish("completed", summary);
    } catch (const io::OutputError& e) {
        std::cerr << "floesph: error: the output could not be written: " << e.what() << "\n";
        return 1;
    }
    std::cerr << sim_.doneLine(clock_.steps(), wallSeconds(), threads_) << "\n";
    return 0;
}

} // namespace floe::app
