#include "apps/CoupledRun.hpp"

#include "apps/BodyWatch.hpp"
#include "apps/CaseBuilder.hpp"
#include "apps/CaseLoads.hpp"
#include "apps/Plots.hpp"
#include "apps/Probes.hpp"
#include "apps/SolidProbes.hpp"
#include "apps/SolidRun.hpp"
#include "apps/TipError.hpp"
#include "apps/io/ProbeWriter.hpp"
#include "apps/io/Progress.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Clock.hpp"
#include "core/Error.hpp"
#include "coupling/CoupledStepper.hpp"
#include "coupling/SchemeTable.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

#ifndef FLOESPH_VERSION
#define FLOESPH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace floe::app {

namespace {

/// The scheme of coupling.scheme with its constants from coupling.<key>, checked against the
/// table's ranges so that the message names the key's line.
std::unique_ptr<InterfaceScheme> readScheme(const CaseConfig& c, std::string& name) {
    name = c.text("coupling.scheme", "zhang2019");
    const SchemeEntry* entry = nullptr;
    for (const auto& e : schemeTable())
        if (e.name == name) entry = &e;
    if (!entry)
        c.fail("coupling.scheme",
               "'" + name + "' is not a known interface scheme; allowed: " + schemeNames());
    SchemeConstants values;
    for (const auto& k : entry->constants) {
        const std::string key = "coupling." + k.key;
        if (!c.has(key)) continue;
        std::ostringstream allowed;
        allowed << k.meaning << ", in [" << k.min << ", " << k.max << "]";
        values[k.key] = c.real(key, k.value, k.min, k.max, allowed.str());
    }
    return makeScheme(name, values);
}

/// A solid particle closer than half the two spacings to a wall particle overlaps it: the
/// case's rectangles intersect. A plate must lie inside the tank.
void rejectOverlaps(const CaseConfig& c, const FluidSetup& f, const SolidSetup& s) {
    const Real gap = 0.5 * (f.params.dx + s.dx) * (1.0 - 1e-6);
    const Real gap2 = gap * gap;
    Vec lo = Vec::Constant(1e300), hi = Vec::Constant(-1e300);
    for (const Vec& x : s.particles.position) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    auto near = [&](const Vec& y) {
        if (((y.array() < lo.array() - gap).any()) || ((y.array() > hi.array() + gap).any()))
            return false;
        for (const Vec& x : s.particles.position)
            if ((x - y).squaredNorm() < gap2) return true;
        return false;
    };
    for (const BoundaryParticles& b : f.boundaries)
        for (const Vec& y : b.position)
            if (near(y))
                c.fail("solid.plate", "the solid overlaps the wall set '" + b.name +
                                          "' (a wall particle at (" + std::to_string(y[0]) + ", " +
                                          std::to_string(y[kUp]) +
                                          ") lies inside it); leave the solid's rectangles clear "
                                          "of geometry.tank walls and geometry.wall_block");
    if (!f.tank.empty())
        for (std::size_t k = 0; k < s.plates.size(); ++k) {
            const floe::Box& b = s.plates[k];
            if (!f.tank.contains(b.lo, 1e-9) || !f.tank.contains(b.hi, 1e-9)) {
                const auto& lines = c.all("solid.plate");
                CaseConfig::fail(lines[k], "solid.plate",
                                 "the plate is not inside the tank interior (geometry.tank)");
            }
        }
}

/// Leave out the water the solid's plates cover: every fluid particle closer to a plate's
/// rectangle than half a fluid spacing (so the nearest water lies half a fluid spacing off the
/// rectangle, as next to a wall). A floe need not be cut out of the fluid blocks by hand.
std::size_t carveFluid(FluidSetup& f, const SolidSetup& s) {
    const Real reach = 0.5 * f.params.dx * (1.0 - 1e-6);
    FluidParticles& p = f.fluid;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        bool covered = false;
        for (const floe::Box& b : s.plates) {
            const Vec d = (b.lo - p.position[i]).cwiseMax(p.position[i] - b.hi);
            if (d.maxCoeff() < reach) covered = true;
        }
        if (covered) continue;
        if (kept != i)
            p.visitFields([&](const char*, auto& field) { field[kept] = field[i]; });
        ++kept;
    }
    const std::size_t removed = p.size() - kept;
    p.resize(kept);
    return removed;
}

struct EnergyAccount {
    Real fluidKin = 0, fluidPot = 0, fluidInt = 0;
};

EnergyAccount fluidEnergy(const FluidSolver& f) {
    EnergyAccount e;
    const FluidParticles& p = f.particles();
    const Vec g = f.parameters().gravity;
    for (std::size_t i = 0; i < p.size(); ++i) {
        e.fluidKin += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
        e.fluidPot -= p.mass[i] * g.dot(p.position[i]);
        e.fluidInt += p.mass[i] * f.eos().specificInternalEnergy(p.density[i]);
    }
    return e;
}

} // namespace

int runCoupledCase(const fs::path& caseFile, const CaseConfig& config, const RunOptions& options,
                   CoupledSummary* summary) {
    // 1. Everything that can be wrong with the input is found before anything is written.
    RunSettings settings;
    FluidSetup fluidSetup;
    SolidSetup solidSetup;
    Probes probes;
    SolidProbes solidProbes;
    std::unique_ptr<InterfaceScheme> scheme;
    std::string schemeName;
    std::optional<Series> refDx, refDy;
    Real relaxation = 0.2;
    bool twoSided = true;
    CaseLoads loads;
    std::size_t carved = 0;
    try {
        settings = readSettings(config);
        fluidSetup = buildFluidCase(config);
        solidSetup = buildSolidCase(config);
        // The solid falls under the fluid's gravity unless the case says otherwise.
        if (!config.has("solid.gravity")) solidSetup.params.gravity = fluidSetup.params.gravity;
        if (solidSetup.gray)
            config.fail("initial.profile", "gray_cantilever is a solid-mode start; not used in "
                                           "case.mode = coupled");
        rejectOverlaps(config, fluidSetup, solidSetup);
        carved = carveFluid(fluidSetup, solidSetup);
        scheme = readScheme(config, schemeName);
        relaxation = config.real("coupling.acceleration_relaxation", relaxation, 1e-3, 1.0,
                                 "a relaxation factor in (0, 1] (1: Z19 as written)");
        twoSided = config.boolean("coupling.two_sided_dummies", twoSided);
        // The interface geometry (side normals, Antoci's and He's surface) is checked here so
        // that a body it cannot describe is a bad input, not a failure after output began.
        if (twoSided || scheme->info().needsSurface) {
            try {
                (void)InterfaceGeometry(solidSetup.particles.initialPosition, solidSetup.dx,
                                        solidSetup.bodies);
            } catch (const InputError& e) {
                config.fail(twoSided ? "coupling.two_sided_dummies" : "coupling.scheme",
                            std::string(e.what()) +
                                (twoSided ? " (set coupling.two_sided_dummies = false)" : ""));
            }
        }
        std::optional<StillWater> water;
        if (fluidSetup.fluid.size() > 0)
            water = StillWater{fluidSetup.water.lo[0], fluidSetup.water.hi[0],
                               fluidSetup.water.hi[kUp]};
        probes = Probes::fromCase(config, fluidSetup.params.dx, water, true);
        loads = readCaseLoads(config, solidSetup.particles, solidSetup.dx,
                              fluidSetup.tank.empty() ? std::nullopt
                                                      : std::optional<Box>(fluidSetup.tank));
        solidProbes = SolidProbes::fromCase(config, solidSetup.particles, solidSetup.dx, true,
                                            solidSetup.bodies, loads.moorings.size());
        for (const char* key : {"reference.tip_dx", "reference.tip_dy"}) {
            if (!config.has(key)) continue;
            const fs::path file = config.directory() / config.requiredText(key);
            if (!fs::is_regular_file(file))
                config.fail(key, "file " + file.string() + " does not exist");
            try {
                (std::string(key) == "reference.tip_dx" ? refDx : refDy) = readSeries(file);
            } catch (const InputError& e) {
                config.fail(key, e.what());
            }
        }
    } catch (const InputError& e) {
        std::cerr << "floesph: error: " << e.what() << "\n";
        return 2;
    }
    for (const auto& w : fluidSetup.warnings)
        std::cerr << "floesph: warning: " << w << "\n";
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const int threads = omp_get_max_threads();

    if (!prepareOutputFolder(config, settings.outDir)) return 2;

    FluidSolver fluid(fluidSetup.params, std::move(fluidSetup.fluid));
    std::size_t boundaryParticles = 0;
    for (auto& b : fluidSetup.boundaries) {
        boundaryParticles += b.size();
        fluid.addBoundary(std::move(b));
    }
    const std::size_t clamped = solidSetup.clamped;
    SolidSolver solid(std::move(solidSetup.particles), solidSetup.material, solidSetup.dx,
                      solidSetup.params);
    const SchemeInfo info = scheme->info();
    CoupledStepper stepper(fluid, solid, std::move(scheme), relaxation, twoSided,
                           solidSetup.bodies);
    stepper.setExternalLoads(&loads.loads);
    const std::size_t nFluid = fluid.particles().size(), nSolid = solid.particles().size();
    // A body may float anywhere in the tank and its wall layers, but not past them.
    const BodyWatch watch(solid.particles(), solidSetup.bodies,
                          fluidSetup.tank.empty() ? std::nullopt
                                                  : std::optional<Box>(fluidSetup.tank),
                          fluidSetup.params.dx);

    // The tip series (first tip_dx / tip_dy probe) are kept for the error measure.
    int tipDxColumn = -1, tipDyColumn = -1;
    for (std::size_t k = 0; k < solidProbes.specs().size(); ++k) {
        const auto kind = solidProbes.specs()[k].kind;
        if (kind == SolidProbeSpec::Kind::TipDx && tipDxColumn < 0)
            tipDxColumn = static_cast<int>(k);
        if (kind == SolidProbeSpec::Kind::TipDy && tipDyColumn < 0)
            tipDyColumn = static_cast<int>(k);
    }
    Series tipDx, tipDy;

    std::vector<std::string> names = probes.names();
    for (const auto& n : solidProbes.names())
        names.push_back(n);
    for (const char* n : {"load_x", "load_y", "substeps", "E_fluid_kin", "E_fluid_pot",
                          "E_fluid_int", "E_solid_kin", "E_solid_el", "E_solid_pot", "W_interface",
                          "W_external"})
        names.emplace_back(n);
    for (std::size_t k = 0; k < loads.moorings.size(); ++k)
        for (const char* axis : {"_fx", "_fy"})
            names.push_back("anchor_" + std::to_string(k + 1) + axis);

    io::SnapshotWriter snapshots(settings.outDir);
    io::ProbeWriter probeFile(settings.outDir / "probes.csv", names);
    io::RunReport report;
    report.set("version", std::string(FLOESPH_VERSION));
    report.set("case_file", fs::absolute(caseFile).string());
    report.set("case", config.flattened());
    report.set("mode", "coupled");
    report.set("scheme", info.name);
    report.set("scheme_citation", info.citation);
    report.set("scheme_conserves_momentum", info.conservesMomentum);
    report.set("acceleration_relaxation", relaxation);
    report.set("two_sided_dummies", twoSided);
    report.set("fluid_particles", static_cast<long long>(nFluid));
    report.set("solid_particles", static_cast<long long>(nSolid));
    report.set("clamped_particles", static_cast<long long>(clamped));
    report.set("boundary_particles", static_cast<long long>(boundaryParticles));
    report.set("threads", static_cast<long long>(threads));
    report.set("sound_speed", fluidSetup.params.soundSpeed);
    report.set("smoothing_length", fluidSetup.params.kappa * fluidSetup.params.dx);
    report.set("solid_sound_speed", solid.soundSpeed());
    report.set("solid_smoothing_length", solid.smoothingLength());
    report.set("solid_time_step", solid.stableTimeStep());
    report.set("bodies", static_cast<long long>(solidSetup.bodies.size()));
    report.set("fluid_particles_left_out_under_solids", static_cast<long long>(carved));
    report.set("external_loads", static_cast<long long>(loads.loads.size()));
    if (fluidSetup.wavemaker) writeWaveReport(report.object("wave"), fluidSetup);

    Clock clock(settings.tEnd, settings.snapshotInterval);
    Field<Real> idScratch;
    SolidViewBuffers buffers;
    std::vector<Real> probeValues, solidValues;
    io::Progress progress(settings.tEnd, options.progress ? stderr : nullptr);
    Real nextProbe = 0.0;
    CoupledStepReport last;
    Real work = 0.0, workExternal = 0.0, imbalance = 0.0, impulse = 0.0;
    long long subStepsTotal = 0;
    int subStepsMax = 0;
    auto sampleProbes = [&] {
        probes.sample(fluid, probeValues);
        solidProbes.sample(solid, solidValues, loads.moorings);
        probeValues.insert(probeValues.end(), solidValues.begin(), solidValues.end());
        const EnergyAccount e = fluidEnergy(fluid);
        for (Real v : {last.loadOnSolid[0], last.loadOnSolid[kUp], Real(last.subSteps), e.fluidKin,
                       e.fluidPot, e.fluidInt, solid.kineticEnergy(), solid.elasticEnergy(),
                       solid.gravityPotentialEnergy(), work, workExternal})
            probeValues.push_back(v);
        for (const MooringLine* m : loads.moorings)
            for (int d = 0; d < kDim; ++d)
                probeValues.push_back(m->reaction()[d]);
        probeFile.write(clock.time(), probeValues);
        if (tipDxColumn >= 0) {
            tipDx.t.push_back(clock.time());
            tipDx.value.push_back(solidValues[static_cast<std::size_t>(tipDxColumn)]);
        }
        if (tipDyColumn >= 0) {
            tipDy.t.push_back(clock.time());
            tipDy.value.push_back(solidValues[static_cast<std::size_t>(tipDyColumn)]);
        }
        nextProbe = clock.time() + settings.probeInterval;
    };
    auto writeSnapshot = [&] {
        std::vector<io::ParticleSetView> sets = fluidViews(fluid, idScratch);
        sets.push_back(solidView(solid.particles(), buffers));
        snapshots.write(clock.time(), clock.steps(), sets);
    };

    const auto wall0 = std::chrono::steady_clock::now();
    auto wallSeconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };
    CoupledSummary sum;
    auto finish = [&](const std::string& status) {
        const double wall = wallSeconds();
        const auto& t = fluid.timers();
        sum.scheme = info.name;
        sum.twoSidedDummies = twoSided;
        sum.accelerationRelaxation = relaxation;
        sum.status = status;
        sum.tReached = clock.time();
        sum.wallSeconds = wall;
        sum.solidShare = wall > 0 ? stepper.solidSeconds() / wall : 0.0;
        sum.steps = clock.steps();
        sum.subStepsMean = clock.steps() > 0 ? static_cast<double>(subStepsTotal) /
                                                   static_cast<double>(clock.steps())
                                             : 0.0;
        sum.subStepsMax = subStepsMax;
        sum.momentumImbalance = impulse > 0 ? imbalance / impulse : 0.0;
        sum.fluidParticles = static_cast<long long>(nFluid);
        sum.solidParticles = static_cast<long long>(nSolid);
        const Real tMax = std::min<Real>(0.4, clock.time());
        if (refDx && !tipDx.t.empty()) sum.erDx = relativeError(tipDx, *refDx, tMax);
        if (refDy && !tipDy.t.empty()) sum.erDy = relativeError(tipDy, *refDy, tMax);
        auto peak = [](const Series& s, Real& v, Real& at) {
            for (std::size_t k = 0; k < s.t.size(); ++k)
                if (k == 0 || s.value[k] > v) {
                    v = s.value[k];
                    at = s.t[k];
                }
        };
        peak(tipDx, sum.peakDx, sum.tPeakDx);
        peak(tipDy, sum.peakDy, sum.tPeakDy);
        report.set("status", status);
        report.set("t_reached", clock.time());
        report.set("steps", clock.steps());
        report.set("solid_substeps", subStepsTotal);
        report.set("substeps_mean", sum.subStepsMean);
        report.set("substeps_max", static_cast<long long>(subStepsMax));
        report.set("snapshots", static_cast<long long>(snapshots.count()));
        report.set("wall_seconds", wall);
        report.set("seconds_solid_substeps", stepper.solidSeconds());
        report.set("seconds_interface", stepper.interfaceSeconds());
        report.set("seconds_neighbour_search", t.neighbours);
        report.set("seconds_boundary_pressure", t.boundary);
        report.set("seconds_force_loops", t.forces);
        report.set("seconds_integration", t.integrate);
        report.set("particle_steps_per_second",
                   wall > 0
                       ? static_cast<double>(nFluid) * static_cast<double>(clock.steps()) / wall
                       : 0.0);
        report.set("momentum_imbalance_relative", sum.momentumImbalance);
        report.set("interface_work", work);
        if (std::isfinite(sum.erDx)) report.set("er_d_horizontal", sum.erDx);
        if (std::isfinite(sum.erDy)) report.set("er_d_vertical", sum.erDy);
        report.set("peak_tip_dx", sum.peakDx);
        report.set("peak_tip_dx_time", sum.tPeakDx);
        report.set("peak_tip_dy", sum.peakDy);
        report.set("peak_tip_dy_time", sum.tPeakDy);
        report.write(settings.outDir / "run.json");
        if (summary) *summary = sum;
    };

    try {
        stepper.initialise(0.0);
        sampleProbes();
        writeSnapshot();
        while (!clock.finished()) {
            const Real dt = clock.proposeStep(stepper.stableTimeStep());
            last = stepper.step(dt);
            if (fluidSetup.sponge) {
                const SpongeLayer& sponge = *fluidSetup.sponge;
                fluid.scaleVelocities([&](const Vec& x) { return sponge.stepFactor(x[0], dt); });
            }
            work += last.workOnSolid;
            workExternal += last.workExternal;
            imbalance += last.momentumImbalance;
            impulse += last.loadOnSolid.norm() * dt;
            subStepsTotal += last.subSteps;
            subStepsMax = std::max(subStepsMax, last.subSteps);
            const bool output = clock.advance(dt);
            fluid.synchroniseTime(clock.time());
            watch.check(clock.time(), solid.particles());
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
    std::cerr << "floesph: " << clock.steps() << " steps (" << subStepsTotal
              << " solid sub-steps), " << nFluid << " fluid and " << nSolid
              << " solid particles, scheme " << info.name << ", " << wallSeconds() << " s on "
              << threads << " thread(s); output in " << settings.outDir.string() << "\n";
    if (std::isfinite(sum.erDx) || std::isfinite(sum.erDy))
        std::cerr << "floesph: Er_d against the reference over 0-0.4 s: horizontal "
                  << 100.0 * sum.erDx << " %, vertical " << 100.0 * sum.erDy << " %\n";
    if (options.plots && !settings.plots.empty())
        if (!makePlots(settings.plots, settings.outDir)) return 3;
    return 0;
}

} // namespace floe::app
