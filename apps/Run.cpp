#include "apps/Run.hpp"

#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "apps/Interrupt.hpp"
#include "apps/Plots.hpp"
#include "apps/RunLoop.hpp"
#include "apps/Simulation.hpp"
#include "core/Error.hpp"
#include "fluid/FluidSolver.hpp"

#include <omp.h>

#include <cmath>
#include <iostream>
#include <regex>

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
    try {
        clearOldOutput(dir);
    } catch (const fs::filesystem_error& e) {
        std::cerr << "floesph: error: " << c.where("output.dir") << ": output.dir = '"
                  << dir.string() << "': cannot clear an earlier run's files ("
                  << e.code().message() << ")\n";
        return false;
    }
    return true;
}

namespace {

/// `s` as one shell word: unchanged when it holds only characters no shell treats specially,
/// else in single quotes.
std::string shellWord(const std::string& s) {
    const bool plain =
        !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "abcdefghijklmnopqrstuvwxyz"
                                          "0123456789_-+=.,:/@%") == std::string::npos;
    if (plain) return s;
    std::string q = "'";
    for (const char ch : s)
        q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

} // namespace

std::string resumeCommand(const fs::path& caseFile, const RunOptions& options, int threads,
                          const fs::path& outDir, const fs::path& snapshot) {
    std::string cmd = "floesph run " + shellWord(fs::absolute(caseFile).string());
    for (const auto& o : options.overrides)
        if (o.rfind("--output.dir=", 0) != 0) cmd += " " + shellWord(o);
    fs::path dir = outDir;
    if (!dir.has_filename()) dir = dir.parent_path(); // "out/" names the folder "out"
    cmd += " " + shellWord("--output.dir=" + dir.string() + "_resumed");
    // The run's own thread count, for its speed: any count resumes bit for bit (the solvers'
    // sums do not depend on it, tests/apps/ExactRestartTest.cpp).
    cmd += " --threads " + std::to_string(threads);
    if (!options.plots) cmd += " --no-plots";
    if (!options.progress) cmd += " --no-progress";
    cmd += " --resume " + shellWord(snapshot.string());
    return cmd;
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
    RunOptions o = options;
    o.overrides = overrides;
    return runLoadedCase(caseFile, config, o);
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
    if (!prepareOutputFolder(config, settings.outDir)) return 1;
    // From here on a signal stops the run cleanly between two steps (apps/Interrupt.hpp).
    const InterruptGuard interrupts;

    // 2. One loop for whatever the case holds (apps/Simulation.hpp, apps/RunLoop.hpp).
    RunSummary sum;
    const int rc = RunLoop(*sim, caseFile, config, options, threads).run(sum);
    if (summary) *summary = sum;
    if (rc != 0) return rc;
    std::cerr << errorLines(sum.references, std::min<Real>(0.4, sum.tReached));
    if (options.plots && !settings.plots.empty())
        if (!makePlots(settings.plots, settings.outDir)) return 3;
    return 0;
}

} // namespace floe::app
