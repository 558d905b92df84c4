#include "apps/Run.hpp"

#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "apps/Plots.hpp"
#include "apps/Probes.hpp"
#include "apps/Resume.hpp"
#include "apps/Simulation.hpp"
#include "apps/io/ProbeWriter.hpp"
#include "apps/io/Progress.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Clock.hpp"
#include "core/Error.hpp"
#include "fluid/FluidSolver.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <regex>

#ifndef FLOESPH_VERSION
#define FLOESPH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace floe::app {

RunSettings readSettings(const CaseConfig& c) {
    RunSettings s;
    s.tEnd = c.requiredReal("case.t_end", 1e-12, 1e9, "a positive time in seconds");
    s.outDir = c.requiredText("output.dir");
    s.snapshotInterval =
        c.real("output.snapshot_interval", s.tEnd / 20.0, 1e-12, 1e9, "a positive time in seconds");
    s.probeInterval =
        c.real("probes.interval", s.tEnd / 2000.0, 0.0, 1e9, "a non-negative time in seconds");
    s.plots = checkedPlots(c);
    return s;
}

std::vector<io::ParticleSetView> fluidViews(const FluidSolver& solver, Field<Real>& idScratch) {
    std::vector<io::ParticleSetView> sets;
    const FluidParticles& p = solver.particles();
    idScratch.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        idScratch[i] = solver.ids()[i];
    io::ParticleSetView fluid;
    fluid.name = "fluid";
    fluid.position = p.position;
    fluid.scalars = {{"pressure", p.pressure}, {"density", p.density}, {"id", idScratch}};
    fluid.vectors = {{"velocity", p.velocity}};
    sets.push_back(fluid);
    for (std::size_t b = 0; b < solver.boundaryCount(); ++b) {
        const BoundaryParticles& s = solver.boundary(b);
        io::ParticleSetView v;
        v.name = s.name;
        v.position = s.position;
        v.scalars = {{"pressure", s.pressure}};
        v.vectors = {{"velocity", s.velocity}};
        sets.push_back(v);
    }
    return sets;
}

void writeWaveReport(io::JsonObject& w, const FluidSetup& setup) {
    const PistonWavemaker& piston = *setup.wavemaker;
    const PistonWavemakerParams& p = piston.params();
    const StokesWave2 stokes(p.height, p.period, p.depth, 0.0, p.startTime, p.gravity);
    const LinearWave& lin = piston.wave();
    w.set("period", p.period);
    w.set("height", p.height);
    w.set("depth", p.depth);
    w.set("gravity", p.gravity);
    w.set("ramp_periods", p.rampPeriods);
    w.set("madsen", p.madsen);
    w.set("start_time", p.startTime);
    w.set("x0", setup.wavemakerX0);
    w.set("still_level", setup.water.hi[kUp]);
    w.set("wavenumber", lin.wavenumber());
    w.set("omega", lin.omega());
    w.set("wavelength", lin.wavelength());
    w.set("celerity", lin.celerity());
    w.set("group_velocity", lin.groupVelocity());
    w.set("stroke", piston.stroke());
    w.set("madsen_amplitude", piston.secondOrderAmplitude());
    w.set("stokes_a1", stokes.firstHarmonicAmplitude());
    w.set("stokes_a2", stokes.secondHarmonicAmplitude());
    w.set("stokes_crest", stokes.crest());
    w.set("stokes_trough", stokes.trough());
    if (setup.sponge) {
        w.set("sponge_start", setup.sponge->params().start);
        w.set("sponge_length", setup.sponge->params().length);
    }
}

bool prepareOutputFolder(const CaseConfig& c, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        std::cerr << "floesph: error: " << c.where("output.dir") << ": output.dir = '"
                  << dir.string() << "': cannot create the folder (" << ec.message() << ")\n";
        return false;
    }
    clearOldOutput(dir);
    return true;
}

void reportNumericalFailure(const NumericalError& e, std::size_t snapshots, const fs::path& dir) {
    std::cerr << "floesph: the run failed: " << e.what() << "\n"
              << "floesph: the " << snapshots
              << " snapshot(s) and the probes written so far are kept in " << dir.string() << "\n";
}

void clearOldOutput(const fs::path& dir) {
    static const std::regex ours(
        R"((snap_\d+\.h5|particles\.xmf|probes\.csv|run\.json|.*\.png|.*_errors(_\w+)?\.(csv|md)|tip_period\.csv)(\.tmp)?)");
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), ours))
            fs::remove(entry.path());
}

int runCase(const fs::path& caseFile, const std::vector<std::string>& overrides,
            const RunOptions& options) {
    CaseConfig config;
    try {
        config = CaseConfig::load(caseFile, overrides);
    } catch (const InputError& e) {
        std::cerr << "floesph: error: " << e.what() << "\n";
        return 2;
    }
    return runLoadedCase(caseFile, config, options);
}

int runLoadedCase(const fs::path& caseFile, const CaseConfig& config, const RunOptions& options,
                  RunSummary* summary) {
    // 1. Everything that can be wrong with the input is found before anything is written.
    std::unique_ptr<Simulation> sim;
    try {
        sim = Simulation::build(config, options.resumeFrom);
    } catch (const InputError& e) {
        std::cerr << "floesph: error: " << e.what() << "\n";
        return 2;
    }
    const RunSettings& settings = sim->settings();
    for (const auto& w : sim->warnings())
        std::cerr << "floesph: warning: " << w << "\n";
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const int threads = omp_get_max_threads();
    if (!prepareOutputFolder(config, settings.outDir)) return 2;

    // 2. One loop for whatever the case holds (apps/Simulation.hpp).
    io::SnapshotWriter snapshots(settings.outDir);
    io::ProbeWriter probeFile(settings.outDir / "probes.csv", sim->probeNames());
    io::RunReport report;
    report.set("version", std::string(FLOESPH_VERSION));
    report.set("case_file", fs::absolute(caseFile).string());
    report.set("case", config.flattened());
    sim->describe(report, threads);

    Clock clock(settings.tEnd, settings.snapshotInterval, sim->startTime());
    std::vector<Real> probeValues;
    io::Progress progress(settings.tEnd, options.progress ? stderr : nullptr);
    Real nextProbe = 0.0;
    auto sampleProbes = [&] {
        sim->sampleProbes(clock.time(), probeValues);
        probeFile.write(clock.time(), probeValues);
        nextProbe = clock.time() + settings.probeInterval;
    };
    auto writeSnapshot = [&] {
        snapshots.write(clock.time(), sim->startStep() + clock.steps(), sim->snapshotSets());
    };
    const auto wall0 = std::chrono::steady_clock::now();
    auto wallSeconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };
    RunSummary sum;
    auto finish = [&](const std::string& status) {
        sum.status = status;
        report.set("status", status);
        sim->summarise(report, sum, clock.time(), clock.steps(), wallSeconds());
        report.set("snapshots", static_cast<long long>(snapshots.count()));
        report.write(settings.outDir / "run.json");
        if (summary) *summary = sum;
    };

    try {
        sim->initialise();
        sampleProbes();
        writeSnapshot();
        while (!clock.finished()) {
            const Real dt = clock.proposeStep(sim->stableTimeStep());
            sim->step(clock.time(), dt);
            const bool output = clock.advance(dt);
            sim->afterStep(clock.time());
            if (clock.time() + 1e-12 >= nextProbe || output) sampleProbes();
            if (output) writeSnapshot();
            progress.update(clock.time(), clock.steps(), dt);
        }
        progress.finish();
    } catch (const NumericalError& e) {
        progress.finish();
        probeFile.flush();
        finish(std::string("failed: ") + e.what());
        reportNumericalFailure(e, snapshots.count(), settings.outDir);
        return 1;
    }
    probeFile.flush();
    finish("completed");
    std::cerr << sim->doneLine(clock.steps(), wallSeconds(), threads) << "\n";
    std::cerr << errorLines(sum.references, std::min<Real>(0.4, clock.time()));
    if (options.plots && !settings.plots.empty())
        if (!makePlots(settings.plots, settings.outDir)) return 3;
    return 0;
}

} // namespace floe::app
