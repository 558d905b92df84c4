#include "apps/Run.hpp"

#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "apps/CoupledRun.hpp"
#include "apps/Plots.hpp"
#include "apps/Probes.hpp"
#include "apps/Resume.hpp"
#include "apps/SolidRun.hpp"
#include "apps/io/ProbeWriter.hpp"
#include "apps/io/Progress.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Clock.hpp"
#include "core/Error.hpp"
#include "fluid/FluidSolver.hpp"

#include <omp.h>

#include <chrono>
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
    // 1. Everything that can be wrong with the input is found before anything is written.
    CaseConfig config;
    RunSettings settings;
    FluidSetup setup;
    Probes probes;
    std::optional<ResumePoint> resume;
    bool solid = false, coupled = false;
    try {
        config = CaseConfig::load(caseFile, overrides);
        const std::string mode = config.text("case.mode", "fluid");
        if (mode != "fluid" && mode != "solid" && mode != "coupled")
            config.fail("case.mode", "unknown mode; allowed: fluid solid coupled");
        if (mode == "coupled") coupled = true;
        solid = mode == "solid";
        if ((solid || coupled) && !options.resumeFrom.empty())
            config.fail("case.mode", "--resume continues fluid runs only (case.mode = fluid)");
        if (!solid && !coupled) {
            rejectKeysOfOtherMode(config, false);
            settings = readSettings(config);
            setup = buildFluidCase(config);
            std::optional<StillWater> water;
            if (setup.fluid.size() > 0)
                water = StillWater{setup.water.lo[0], setup.water.hi[0], setup.water.hi[kUp]};
            probes = Probes::fromCase(config, setup.params.dx, water);
            if (!options.resumeFrom.empty())
                resume =
                    loadResumeSnapshot(options.resumeFrom, setup, settings.tEnd, settings.outDir);
        }
    } catch (const InputError& e) {
        std::cerr << "floesph: error: " << e.what() << "\n";
        return 2;
    }
    // The solid-only mode has its own setup and loop (apps/SolidRun.cpp).
    if (solid) return runSolidCase(caseFile, config, options);
    if (coupled) return runCoupledCase(caseFile, config, options);
    for (const auto& w : setup.warnings)
        std::cerr << "floesph: warning: " << w << "\n";
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const int threads = omp_get_max_threads();

    if (!prepareOutputFolder(config, settings.outDir)) return 2;

    FluidSolver solver(setup.params, std::move(setup.fluid));
    std::size_t boundaryParticles = 0;
    for (auto& b : setup.boundaries) {
        boundaryParticles += b.size();
        solver.addBoundary(std::move(b));
    }
    const std::size_t nFluid = solver.particles().size();

    io::SnapshotWriter snapshots(settings.outDir);
    io::ProbeWriter probeFile(settings.outDir / "probes.csv", probes.names());
    io::RunReport report;
    report.set("version", std::string(FLOESPH_VERSION));
    report.set("case_file", fs::absolute(caseFile).string());
    report.set("case", config.flattened());
    report.set("fluid_particles", static_cast<long long>(nFluid));
    report.set("solid_particles", 0LL);
    report.set("boundary_particles", static_cast<long long>(boundaryParticles));
    report.set("threads", static_cast<long long>(threads));
    report.set("sound_speed", setup.params.soundSpeed);
    report.set("smoothing_length", setup.params.kappa * setup.params.dx);
    if (setup.wavemaker) writeWaveReport(report.object("wave"), setup);
    const Real tStart = resume ? resume->time : 0.0;
    const long long stepStart = resume ? resume->step : 0;
    if (resume) {
        io::JsonObject& r = report.object("resumed_from");
        r.set("snapshot", fs::absolute(resume->file).string());
        r.set("time", resume->time);
        r.set("step", resume->step);
    }

    Clock clock(settings.tEnd, settings.snapshotInterval, tStart);
    Field<Real> idScratch;
    std::vector<Real> probeValues;
    io::Progress progress(settings.tEnd, options.progress ? stderr : nullptr);
    Real nextProbe = 0.0;
    auto sampleProbes = [&] {
        probes.sample(solver, probeValues);
        probeFile.write(solver.time(), probeValues);
        nextProbe = solver.time() + settings.probeInterval;
    };

    const auto wall0 = std::chrono::steady_clock::now();
    auto wallSeconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };
    auto finishReport = [&](const std::string& status) {
        const double wall = wallSeconds();
        const auto& t = solver.timers();
        report.set("status", status);
        report.set("t_reached", solver.time());
        report.set("steps", clock.steps());
        report.set("snapshots", static_cast<long long>(snapshots.count()));
        report.set("wall_seconds", wall);
        report.set("particle_steps_per_second",
                   wall > 0
                       ? static_cast<double>(nFluid) * static_cast<double>(clock.steps()) / wall
                       : 0.0);
        report.set("seconds_neighbour_search", t.neighbours);
        report.set("seconds_boundary_pressure", t.boundary);
        report.set("seconds_force_loops", t.forces);
        report.set("seconds_integration", t.integrate);
        report.write(settings.outDir / "run.json");
    };

    try {
        solver.initialise(tStart);
        sampleProbes();
        snapshots.write(solver.time(), stepStart, fluidViews(solver, idScratch));
        while (!clock.finished()) {
            const Real dt = clock.proposeStep(solver.stableTimeStep());
            solver.step(dt);
            if (setup.sponge) {
                const SpongeLayer& sponge = *setup.sponge;
                solver.scaleVelocities([&](const Vec& x) { return sponge.stepFactor(x[0], dt); });
            }
            const bool output = clock.advance(dt);
            solver.synchroniseTime(clock.time());
            if (solver.time() + 1e-12 >= nextProbe || output) sampleProbes();
            if (output)
                snapshots.write(solver.time(), stepStart + clock.steps(),
                                fluidViews(solver, idScratch));
            progress.update(solver.time(), clock.steps(), dt);
        }
        progress.finish();
    } catch (const NumericalError& e) {
        progress.finish();
        probeFile.flush();
        finishReport(std::string("failed: ") + e.what());
        reportNumericalFailure(e, snapshots.count(), settings.outDir);
        return 1;
    }
    probeFile.flush();
    finishReport("completed");
    std::cerr << "floesph: " << clock.steps() << " steps, " << nFluid << " fluid particles, "
              << wallSeconds() << " s on " << threads << " thread(s); output in "
              << settings.outDir.string() << "\n";
    if (options.plots && !settings.plots.empty())
        if (!makePlots(settings.plots, settings.outDir)) return 3;
    return 0;
}

} // namespace floe::app
