#include "apps/SolidRun.hpp"

#include "apps/BodyWatch.hpp"
#include "apps/CaseLoads.hpp"
#include "apps/Plots.hpp"
#include "apps/SolidProbes.hpp"
#include "apps/io/ProbeWriter.hpp"
#include "apps/io/Progress.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "core/Clock.hpp"
#include "core/Error.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>

#ifndef FLOESPH_VERSION
#define FLOESPH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace floe::app {

namespace {

/// A number with no range check of its own: the caller checks it and names the rule.
Real anyReal(const CaseConfig& c, const std::string& key, Real fallback) {
    return c.real(key, fallback, -1e300, 1e300, "a number");
}

ElasticMaterial readMaterial(const CaseConfig& c) {
    // The same rules as ElasticMaterial's constructor, checked here so that the message names
    // the key and its line instead of the constructor's generic text.
    const Real rho0 = anyReal(c, "solid.rho0", 1000.0);
    if (!(rho0 > 0.0)) c.fail("solid.rho0", "the density must be positive [kg/m^3]");
    if (!c.has("solid.E")) c.fail("solid.E", "missing: Young's modulus [Pa] of the solid");
    const Real E = anyReal(c, "solid.E", 0.0);
    if (!(E > 0.0)) c.fail("solid.E", "Young's modulus must be positive [Pa]");
    if (!c.has("solid.nu")) c.fail("solid.nu", "missing: Poisson ratio of the solid");
    const Real nu = anyReal(c, "solid.nu", 0.0);
    if (!(nu > -1.0 && nu < 0.5))
        c.fail("solid.nu", "the Poisson ratio must lie in (-1, 0.5) (0.5 is incompressible, "
                           "which a weakly compressible solid cannot represent)");
    return ElasticMaterial(E, nu, rho0);
}

SolidParameters readParameters(const CaseConfig& c) {
    SolidParameters p;
    p.kappa = c.real("solid.kappa", p.kappa, 1.0, 3.0, "a ratio h/dx in [1, 3]");
    p.alpha = c.real("solid.alpha", p.alpha, 0.0, 1e3, "a non-negative viscosity coefficient");
    p.artificialStressEpsilon = c.real("solid.artificial_stress", p.artificialStressEpsilon, 0.0,
                                       1.0, "an artificial-stress epsilon in [0, 1]");
    p.artificialStressExponent =
        c.integer("solid.artificial_stress_exponent", p.artificialStressExponent, 1, 16);
    const std::string form = c.text("solid.momentum_form", "total_lagrangian");
    if (form == "total_lagrangian")
        p.momentumForm = MomentumForm::TotalLagrangian;
    else if (form == "z19")
        p.momentumForm = MomentumForm::Z19;
    else if (form == "sfdi_adjoint")
        p.momentumForm = MomentumForm::SfdiAdjoint;
    else
        c.fail("solid.momentum_form", "unknown form; allowed: total_lagrangian z19 sfdi_adjoint");
    const std::string gradient = c.text("solid.velocity_gradient", "sfdi");
    if (gradient == "sfdi")
        p.velocityGradient = VelocityGradient::Sfdi;
    else if (gradient == "kernel")
        p.velocityGradient = VelocityGradient::Kernel;
    else if (gradient == "kernel_corrected")
        p.velocityGradient = VelocityGradient::KernelCorrected;
    else
        c.fail("solid.velocity_gradient",
               "unknown gradient; allowed: sfdi kernel kernel_corrected");
    if (p.velocityGradient != VelocityGradient::Sfdi && p.momentumForm != MomentumForm::Z19)
        c.fail("solid.velocity_gradient",
               "needs solid.momentum_form = z19 (total_lagrangian and sfdi_adjoint are the adjoint "
               "of the SFDI gradient)");
    p.gravity = c.vec("solid.gravity", Vec::Zero());
    p.validate(); // every member is range-checked above; this guards the remaining defaults
    return p;
}

floe::Box readBox(const CaseConfig& c, const CaseValue& v, const std::string& key) {
    const auto xs = c.reals(v, key, 2 * kDim);
    floe::Box b{Vec::Zero(), Vec::Zero()};
    for (int d = 0; d < kDim; ++d) {
        b.lo[d] = xs[static_cast<std::size_t>(d)];
        b.hi[d] = xs[static_cast<std::size_t>(kDim + d)];
        if (!(b.hi[d] > b.lo[d]))
            CaseConfig::fail(v, key, "expected x0 y0 x1 y1 with x1 > x0 and y1 > y0");
    }
    return b;
}

bool overlaps(const floe::Box& a, const floe::Box& b) {
    return (a.lo.array() < b.hi.array()).all() && (b.lo.array() < a.hi.array()).all();
}

/// Distance between two boxes (0 when they touch or overlap).
Real boxGap(const floe::Box& a, const floe::Box& b) {
    const Vec gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(Vec::Zero());
    return gap.norm();
}

} // namespace

io::ParticleSetView solidView(const SolidParticles& p, SolidViewBuffers& b) {
    const std::size_t n = p.size();
    b.displacement.resize(n);
    b.sxx.resize(n);
    b.syy.resize(n);
    b.sxy.resize(n);
    b.szz.resize(n);
    b.vonMises.resize(n);
    b.clamped.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        b.displacement[i] = p.displacement(i);
        b.sxx[i] = p.stress[i](0, 0);
        b.syy[i] = p.stress[i](kUp, kUp);
        b.sxy[i] = p.stress[i](0, kUp);
        // in 3-D σ_zz is a component of `stress`; in 2-D plane strain it is carried apart
        b.szz[i] = kDim == 2 ? p.stressZZ[i] : p.stress[i](kDim - 1, kDim - 1);
        b.vonMises[i] = floe::vonMises(p.stress[i], p.stressZZ[i]);
        b.clamped[i] = p.clamped[i];
    }
    io::ParticleSetView v;
    v.name = "solid";
    v.position = p.position;
    v.scalars = {{"sxx", b.sxx},
                 {"syy", b.syy},
                 {"sxy", b.sxy},
                 {"szz", b.szz},
                 {"von_mises", b.vonMises},
                 {"density", p.density},
                 {"clamped", b.clamped}};
    v.vectors = {{"displacement", b.displacement}, {"velocity", p.velocity}};
    return v;
}

namespace {

/// Plate theory for the Gray cantilever: ω² = E H² k⁴ / (12 ρ (1 − ν²)), k = kL/L, with H the
/// thickness of the solid as built (its initial extent in y).
Real plateOmega(const SolidSetup& s) {
    Real ylo = 1e300, yhi = -1e300;
    for (const Vec& x : s.particles.initialPosition) {
        ylo = std::min(ylo, x[kUp]);
        yhi = std::max(yhi, x[kUp]);
    }
    const Real H = yhi - ylo + s.dx;
    const Real k = GrayCantilever::kL / s.gray->length;
    const ElasticMaterial& m = s.material;
    return std::sqrt(m.youngsModulus() * H * H * std::pow(k, 4) /
                     (12.0 * m.referenceDensity() * (1.0 - std::pow(m.poissonRatio(), 2))));
}

} // namespace

void rejectKeysOfOtherMode(const CaseConfig& c, bool solid) {
    // A key the run would ignore is a mistake in the case (a fluid block in a solid case does
    // not make a coupled run), so it is reported like an unknown key.
    static const std::vector<std::string> fluidOnly = {"fluid.",   "geometry.",  "wavemaker.",
                                                       "sponge.",  "dam_break.", "reference.front",
                                                       "coupling."};
    static const std::vector<std::string> solidOnly = {"solid.",    "initial.", "reference.tip",
                                                       "coupling.", "mooring.", "load."};
    for (const auto& [key, value] : c.flattened())
        for (const std::string& prefix : solid ? fluidOnly : solidOnly)
            if (key.rfind(prefix, 0) == 0)
                c.fail(key, std::string("not used in ") + (solid ? "solid" : "fluid") +
                                " mode (case.mode = " + (solid ? "solid" : "fluid") + ")");
}

SolidSetup buildSolidCase(const CaseConfig& c) {
    SolidSetup s;
    s.material = readMaterial(c);
    s.params = readParameters(c);
    s.dx = c.has("solid.dx") ? c.requiredReal("solid.dx", 1e-9, 1e3, "a positive spacing in metres")
                             : c.requiredReal("case.dx", 1e-9, 1e3, "a positive spacing in metres");

    const auto& plates = c.all("solid.plate");
    if (plates.empty()) c.fail("solid.plate", "a solid case needs at least one plate x0 y0 x1 y1");
    std::vector<floe::Box>& boxes = s.plates;
    for (const CaseValue& v : plates) {
        const floe::Box b = readBox(c, v, "solid.plate");
        for (const floe::Box& other : boxes)
            if (overlaps(b, other)) CaseConfig::fail(v, "solid.plate", "overlaps an earlier plate");
        boxes.push_back(b);
    }
    // Touching plates are one body (union by the first plate of each group).
    const Real reach = 2.0 * s.params.kappa * s.dx;
    std::vector<std::size_t> group(boxes.size());
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        group[k] = k;
        for (std::size_t j = 0; j < k; ++j) {
            const Real gap = boxGap(boxes[j], boxes[k]);
            if (gap < 0.5 * s.dx) {
                const std::size_t from = group[k], to = group[j];
                for (std::size_t& g : group)
                    if (g == from) g = to;
            } else if (gap < reach) {
                CaseConfig::fail(plates[k], "solid.plate",
                                 "lies " + std::to_string(gap) + " m from the plate " +
                                     std::to_string(j + 1) +
                                     ", closer than the solid kernel's reach 2h_s = " +
                                     std::to_string(reach) +
                                     " m: the two would be bonded as one solid; let them touch "
                                     "(one body) or leave at least 2h_s between them");
            }
        }
    }
    SolidParticles& all = s.particles;
    for (std::size_t root = 0; root < boxes.size(); ++root) {
        if (group[root] != root) continue;
        SolidBody body;
        body.name = "body_" + std::to_string(s.bodies.size() + 1);
        body.begin = all.size();
        for (std::size_t k = root; k < boxes.size(); ++k) {
            if (group[k] != root) continue;
            SolidParticles one;
            try {
                one = PlateBuilder::rectangle(boxes[k].lo, boxes[k].hi, s.dx,
                                              s.material.referenceDensity());
            } catch (const InputError& e) {
                CaseConfig::fail(plates[k], "solid.plate", e.what());
            }
            // Only the fields the builder sets are copied; the rest start at zero.
            const std::size_t n0 = all.size();
            all.resize(n0 + one.size());
            for (std::size_t i = 0; i < one.size(); ++i) {
                all.position[n0 + i] = one.position[i];
                all.initialPosition[n0 + i] = one.initialPosition[i];
                all.mass[n0 + i] = one.mass[i];
                all.density[n0 + i] = one.density[i];
            }
        }
        body.end = all.size();
        s.bodies.push_back(body);
    }
    for (const CaseValue& v : c.all("solid.clamp")) {
        const floe::Box b = readBox(c, v, "solid.clamp");
        try {
            s.clamped += PlateBuilder::clamp(all, b);
        } catch (const InputError&) {
            CaseConfig::fail(v, "solid.clamp", "the region holds no solid particle");
        }
    }

    const std::string profile = c.text("initial.profile", "none");
    if (profile == "gray_cantilever") {
        GrayCantilever g;
        g.vf = c.real("initial.vf", g.vf, -1.0, 1.0, "a tip speed / sound speed in [-1, 1]");
        if (!c.has("initial.clamp_x"))
            c.fail("initial.clamp_x", "missing: x of the clamp edge [m] (gray_cantilever)");
        g.clampX = anyReal(c, "initial.clamp_x", 0.0);
        if (!c.has("initial.length"))
            c.fail("initial.length", "missing: the free length L [m] (gray_cantilever)");
        g.length = c.requiredReal("initial.length", 1e-9, 1e6, "a positive length in metres");
        const Real cs = s.material.bulkSoundSpeed();
        for (std::size_t i = 0; i < all.size(); ++i)
            all.velocity[i][kUp] = grayCantileverVelocity(all.position[i][0] - g.clampX, g.length,
                                                          GrayCantilever::kL, g.vf, cs);
        s.gray = g;
    } else if (profile == "none") {
        for (const char* key : {"initial.vf", "initial.clamp_x", "initial.length"})
            if (c.has(key)) c.fail(key, "only used with initial.profile = gray_cantilever");
    } else {
        c.fail("initial.profile", "unknown profile; allowed: none gray_cantilever");
    }
    return s;
}

int runSolidCase(const fs::path& caseFile, const CaseConfig& config, const RunOptions& options) {
    // 1. Everything that can be wrong with the input is found before anything is written.
    Real tEnd = 0.0, snapshotInterval = 0.0, probeInterval = 0.0;
    fs::path outDir;
    std::vector<std::string> plots;
    SolidSetup setup;
    SolidProbes probes;
    CaseLoads loads;
    try {
        tEnd = config.requiredReal("case.t_end", 1e-12, 1e9, "a positive time in seconds");
        outDir = config.requiredText("output.dir");
        snapshotInterval = config.real("output.snapshot_interval", tEnd / 20.0, 1e-12, 1e9,
                                       "a positive time in seconds");
        probeInterval = config.real("probes.interval", tEnd / 2000.0, 0.0, 1e9,
                                    "a non-negative time in seconds");
        rejectKeysOfOtherMode(config, true);
        setup = buildSolidCase(config);
        loads = readCaseLoads(config, setup.particles, setup.dx, std::nullopt);
        probes = SolidProbes::fromCase(config, setup.particles, setup.dx, false, setup.bodies,
                                       loads.moorings.size());
        plots = checkedPlots(config);
    } catch (const InputError& e) {
        std::cerr << "floesph: error: " << e.what() << "\n";
        return 2;
    }
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const int threads = omp_get_max_threads();

    if (!prepareOutputFolder(config, outDir)) return 2;

    const std::optional<GrayCantilever> gray = setup.gray;
    const Real omega = gray ? plateOmega(setup) : 0.0;
    SolidSolver solver(std::move(setup.particles), setup.material, setup.dx, setup.params);
    const std::size_t nSolid = solver.particles().size();
    const BodyWatch watch(solver.particles(), setup.bodies, std::nullopt, 0.0);
    Field<Vec> externalForce;

    io::SnapshotWriter snapshots(outDir);
    io::ProbeWriter probeFile(outDir / "probes.csv", probes.names());
    io::RunReport report;
    report.set("version", std::string(FLOESPH_VERSION));
    report.set("case_file", fs::absolute(caseFile).string());
    report.set("case", config.flattened());
    report.set("mode", "solid");
    report.set("fluid_particles", 0LL);
    report.set("solid_particles", static_cast<long long>(nSolid));
    report.set("clamped_particles", static_cast<long long>(setup.clamped));
    report.set("boundary_particles", 0LL);
    report.set("threads", static_cast<long long>(threads));
    report.set("sound_speed", solver.soundSpeed());
    report.set("smoothing_length", solver.smoothingLength());
    report.set("time_step", solver.stableTimeStep());
    if (gray) {
        // Linear plate theory for the plot (post/plot_solid_tip.py): ω, T and the tip amplitude
        // V_f c_s / ω of the mode normalised to v_y(L) = V_f c_s.
        io::JsonObject& g = report.object("plate_theory");
        g.set("vf", gray->vf);
        g.set("clamp_x", gray->clampX);
        g.set("length", gray->length);
        g.set("kL", GrayCantilever::kL);
        g.set("bulk_sound_speed", setup.material.bulkSoundSpeed());
        g.set("omega", omega);
        g.set("period", 2.0 * std::numbers::pi / omega);
        g.set("tip_amplitude", gray->vf * setup.material.bulkSoundSpeed() / omega);
    }

    Clock clock(tEnd, snapshotInterval);
    SolidViewBuffers buffers;
    std::vector<Real> probeValues;
    io::Progress progress(tEnd, options.progress ? stderr : nullptr);
    Real nextProbe = 0.0;
    auto sampleProbes = [&] {
        probes.sample(solver, probeValues, loads.moorings);
        probeFile.write(clock.time(), probeValues);
        nextProbe = clock.time() + probeInterval;
    };
    auto writeSnapshot = [&] {
        const io::ParticleSetView v = solidView(solver.particles(), buffers);
        snapshots.write(clock.time(), clock.steps(), std::span(&v, 1));
    };

    const auto wall0 = std::chrono::steady_clock::now();
    auto wallSeconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };
    auto finishReport = [&](const std::string& status) {
        const double wall = wallSeconds();
        report.set("status", status);
        report.set("t_reached", clock.time());
        report.set("steps", clock.steps());
        report.set("snapshots", static_cast<long long>(snapshots.count()));
        report.set("wall_seconds", wall);
        report.set("particle_steps_per_second",
                   wall > 0
                       ? static_cast<double>(nSolid) * static_cast<double>(clock.steps()) / wall
                       : 0.0);
        report.set("kinetic_energy", solver.kineticEnergy());
        report.set("elastic_energy", solver.elasticEnergy());
        report.write(outDir / "run.json");
    };

    try {
        sampleProbes();
        writeSnapshot();
        while (!clock.finished()) {
            // The solver keeps its own time (a plain sum of steps); the clock's compensated
            // time is the one written, so output lands exactly on the requested times.
            const Real dt = clock.proposeStep(solver.stableTimeStep());
            if (loads.loads.empty()) {
                solver.step(dt);
            } else {
                loads.loads.evaluate(clock.time(), solver.particles(), externalForce);
                solver.step(dt, externalForce);
            }
            const bool output = clock.advance(dt);
            watch.check(clock.time(), solver.particles());
            if (clock.time() + 1e-12 >= nextProbe || output) sampleProbes();
            if (output) writeSnapshot();
            progress.update(clock.time(), clock.steps(), dt);
        }
        progress.finish();
    } catch (const NumericalError& e) {
        progress.finish();
        probeFile.flush();
        finishReport(std::string("failed: ") + e.what());
        reportNumericalFailure(e, snapshots.count(), outDir);
        return 1;
    }
    probeFile.flush();
    finishReport("completed");
    std::cerr << "floesph: " << clock.steps() << " steps, " << nSolid << " solid particles, "
              << wallSeconds() << " s on " << threads << " thread(s); output in " << outDir.string()
              << "\n";
    if (options.plots && !plots.empty())
        if (!makePlots(plots, outDir)) return 3;
    return 0;
}

} // namespace floe::app
