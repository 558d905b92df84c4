#include "apps/Simulation.hpp"

#include "apps/CoupledCase.hpp"
#include "core/Error.hpp"
#include "coupling/InterfaceGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#ifndef FLOESPH_VERSION
#define FLOESPH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace floe::app {

namespace {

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

std::optional<Box> tankOf(const FluidSetup& f) {
    return f.tank.empty() ? std::nullopt : std::optional<Box>(f.tank);
}

/// The largest value of a series and its time.
void peak(const Series& s, Real& v, Real& at) {
    for (std::size_t k = 0; k < s.t.size(); ++k)
        if (k == 0 || s.value[k] > v) {
            v = s.value[k];
            at = s.t[k];
        }
}

} // namespace

std::unique_ptr<Simulation> Simulation::build(const CaseConfig& c, const fs::path& resumeFrom) {
    std::unique_ptr<Simulation> sim(new Simulation);
    Simulation& s = *sim;
    s.mode_ = c.text("case.mode", "fluid");
    if (s.mode_ != "fluid" && s.mode_ != "solid" && s.mode_ != "coupled")
        c.fail("case.mode", "unknown mode; allowed: fluid solid coupled");
    const bool hasFluid = s.mode_ != "solid", hasSolid = s.mode_ != "fluid";
    // A key the run would ignore is a mistake in the case: reported like an unknown key.
    if (s.mode_ != "coupled") rejectKeysOfOtherMode(c, hasSolid);
    s.settings_ = readSettings(c);

    FluidSetup fluid;
    SolidSetup solid;
    if (hasFluid) {
        fluid = buildFluidCase(c);
        s.warnings_ = fluid.warnings;
    }
    if (hasSolid) solid = buildSolidCase(c);
    if (hasFluid && hasSolid) s.buildCoupling(c, fluid, solid);
    if (hasFluid) {
        std::optional<StillWater> water;
        if (fluid.fluid.size() > 0)
            water = StillWater{fluid.water.lo[0], fluid.water.hi[0], fluid.water.hi[kUp]};
        s.fluidProbes_ = Probes::fromCase(c, fluid.params.dx, water, hasSolid);
    }
    if (hasSolid) {
        s.loads_ =
            readCaseLoads(c, solid.particles, solid.dx, hasFluid ? tankOf(fluid) : std::nullopt);
        s.solidProbes_ = SolidProbes::fromCase(c, solid.particles, solid.dx, hasFluid, solid.bodies,
                                               s.loads_.moorings.size());
    }
    if (hasFluid && hasSolid) s.readReferences(c);
    bool exact = false;
    if (!resumeFrom.empty()) {
        if (hasFluid)
            s.resume_ = loadResumeSnapshot(resumeFrom, fluid, s.settings_.tEnd, s.settings_.outDir);
        if (hasSolid)
            s.resume_ = checkSolidSnapshot(resumeFrom, solid.particles, s.settings_.tEnd,
                                           s.settings_.outDir);
        exact = io::SnapshotReader(resumeFrom).hasRestart();
    }
    s.assemble(fluid, solid);
    if (exact) s.restore(resumeFrom);
    return sim;
}

void Simulation::restore(const fs::path& snapshot) {
    const io::SnapshotReader snap(snapshot);
    const DriverState d = getDriver(snap);
    if (fluid_) {
        FluidSolverState st = fluid_->state();
        getFluid(snap, st);
        fluid_->restore(st);
    }
    if (solid_) {
        SolidSolverState st = solid_->state();
        getSolid(snap, st);
        solid_->restore(st);
    }
    if (coupling_) {
        CoupledStepper::Carried carried = coupling_->carried();
        CouplingSums sums;
        sums.references = references_.recorded(); // the columns this case records
        getCoupling(snap, carried, sums);
        coupling_->restore(carried, d.time);
        work_ = sums.work;
        workExternal_ = sums.workExternal;
        imbalance_ = sums.imbalance;
        impulse_ = sums.impulse;
        last_.loadOnSolid = sums.lastLoad;
        last_.subSteps = sums.lastSubSteps;
        tipDx_ = sums.tipDx;
        tipDy_ = sums.tipDy;
        references_.restoreRecorded(sums.references);
    }
    driver_ = d;
}

std::vector<io::RestartArray> Simulation::restartArrays(const DriverState& d) const {
    std::vector<io::RestartArray> out;
    putDriver(out, d);
    if (fluid_) putFluid(out, fluid_->state());
    if (solid_) putSolid(out, solid_->state());
    if (coupling_)
        putCoupling(out, coupling_->carried(),
                    CouplingSums{work_, workExternal_, imbalance_, impulse_, last_.loadOnSolid,
                                 last_.subSteps, tipDx_, tipDy_, references_.recorded()});
    return out;
}

void Simulation::assemble(FluidSetup& fluid, SolidSetup& solid) {
    if (mode_ != "solid") {
        fluid_ = std::make_unique<FluidSolver>(fluid.params, std::move(fluid.fluid));
        for (auto& b : fluid.boundaries) {
            boundaryParticles_ += b.size();
            fluid_->addBoundary(std::move(b));
        }
        fluid.boundaries.clear();
    }
    if (mode_ != "fluid") {
        gray_ = solid.gray;
        if (gray_) grayOmega_ = plateOmega(solid);
        bulkSoundSpeed_ = solid.material.bulkSoundSpeed();
        clamped_ = solid.clamped;
        bodies_ = solid.bodies;
        solid_ = std::make_unique<SolidSolver>(std::move(solid.particles), solid.material, solid.dx,
                                               solid.params);
        solid_->setThreadPolicy(solid.threads);
    }
    // The coupling attaches the ice's dummy layer after the walls, so the boundary sets keep
    // their order in the snapshots.
    if (pendingScheme_) {
        coupling_ = std::make_unique<CoupledStepper>(*fluid_, *solid_, std::move(pendingScheme_),
                                                     relaxation_, twoSided_, bodies_);
        coupling_->setExternalLoads(&loads_.loads);
        coupling_->setInterfaceStiffness(interfaceStiffness_);
        coupling_->setSpringReaction(springReaction_);
        if (massPerArea_ > 0.0) {
            coupling_->setAddedMassLimit(couplingCfl_, massPerArea_);
            // The step the run will take, in the added-mass number (the stepper's formula).
            Real number = addedMassNumber();
            if (couplingCfl_ > 0.0) number = std::min(number, couplingCfl_);
            // Without the interface springs the coupling was seen to diverge from 0.26; with
            // them whole gate runs were good up to 0.50 (docs/PERFORMANCE.md).
            const bool springs = interfaceStiffness_ > 0.0;
            if (number > (springs ? 0.5 : 0.3)) {
                std::ostringstream w;
                w << "the coupled step's added-mass number is " << number
                  << " (fluid.cfl = " << fluid_->parameters().cfl << ", the lightest plate "
                  << massPerArea_ << " kg/m^2 per unit area): ";
                if (springs)
                    w << "beyond 0.5, the largest verified on whole runs with "
                         "coupling.interface_stiffness (the fine gate failed at 0.47 with C_f "
                         "0.8); lower fluid.cfl or set coupling.cfl (docs/PERFORMANCE.md)";
                else
                    w << "the staggered coupling was seen to diverge from 0.26-0.33; lower "
                         "fluid.cfl, set coupling.cfl = 0.2 or coupling.interface_stiffness = 20 "
                         "(docs/PERFORMANCE.md)";
                warnings_.push_back(w.str());
            }
        }
    }
    fluidSetup_ = std::move(fluid);
}

Real Simulation::addedMassNumber() const {
    // ω_c Δt at the fluid's own step factor (CoupledStepper::setAddedMassLimit).
    return coupling_->addedMassNumber(fluid_->parameters().cfl * fluid_->acousticTimeScale());
}

void Simulation::buildCoupling(const CaseConfig& c, FluidSetup& fluid, SolidSetup& solid) {
    // The solid falls under the fluid's gravity unless the case says otherwise.
    if (!c.has("solid.gravity")) solid.params.gravity = fluid.params.gravity;
    if (solid.gray)
        c.fail("initial.profile", "gray_cantilever is a solid-mode start; not used in "
                                  "case.mode = coupled");
    rejectOverlaps(c, fluid, solid);
    carved_ = carveFluid(fluid, solid);
    std::unique_ptr<InterfaceScheme> scheme = readScheme(c, schemeName_);
    relaxation_ = c.real("coupling.acceleration_relaxation", relaxation_, 1e-3, 1.0,
                         "a relaxation factor in (0, 1] (1: Z19 as written)");
    twoSided_ = c.boolean("coupling.two_sided_dummies", twoSided_);
    couplingCfl_ = c.real("coupling.cfl", couplingCfl_, 0.0, 1.0,
                          "a factor in [0, 1] (0: no added-mass limit on the step)");
    interfaceStiffness_ = c.real("coupling.interface_stiffness", interfaceStiffness_, 0.0, 100.0,
                                 "a factor in [0, 100] (0: off; 20 recommended)");
    springReaction_ = c.boolean("coupling.spring_reaction", springReaction_);
    if (springReaction_ && !(interfaceStiffness_ > 0.0))
        c.fail("coupling.spring_reaction",
               "true needs the interface springs it hands back to the water: set "
               "coupling.interface_stiffness > 0 (15 measured good with the reaction)");
    // The interface's mass per unit area, for the added-mass limit: a plate's density times
    // its thickness (its shorter side); the lightest plate sets it.
    massPerArea_ = 0.0;
    for (const floe::Box& p : solid.plates) {
        const Real side = (p.hi - p.lo).minCoeff();
        const Real m = solid.material.referenceDensity() * side;
        if (massPerArea_ == 0.0 || m < massPerArea_) massPerArea_ = m;
    }
    // The interface geometry (side normals, Antoci's and He's surface) is checked here so that
    // a body it cannot describe is a bad input, not a failure after output began.
    if (twoSided_ || scheme->info().needsSurface) {
        try {
            (void)InterfaceGeometry(solid.particles.initialPosition, solid.dx, solid.bodies);
        } catch (const InputError& e) {
            c.fail(twoSided_ ? "coupling.two_sided_dummies" : "coupling.scheme",
                   std::string(e.what()) +
                       (twoSided_ ? " (set coupling.two_sided_dummies = false)" : ""));
        }
    }
    scheme_ = scheme->info();
    pendingScheme_ = std::move(scheme);
}

void Simulation::readReferences(const CaseConfig& c) {
    references_ = TipReferences::fromCase(c, solidProbes_.specs());
    for (std::size_t k = 0; k < solidProbes_.specs().size(); ++k) {
        const auto kind = solidProbes_.specs()[k].kind;
        if (kind == SolidProbeSpec::Kind::TipDx && tipDxColumn_ < 0)
            tipDxColumn_ = static_cast<int>(k);
        if (kind == SolidProbeSpec::Kind::TipDy && tipDyColumn_ < 0)
            tipDyColumn_ = static_cast<int>(k);
    }
}

void Simulation::initialise() {
    if (driver_) {
        // Restored: the rates and the coupling's averages came from the snapshot.
    } else if (coupling_) {
        coupling_->initialise(0.0);
    } else if (fluid_) {
        fluid_->initialise(startTime());
    }
    if (solid_)
        watch_ = BodyWatch(solid_->particles(), bodies_, tankOf(fluidSetup_),
                           fluid_ ? fluid_->parameters().dx : 0.0);
}

Real Simulation::stableTimeStep() const {
    if (coupling_) return coupling_->stableTimeStep();
    if (fluid_) return fluid_->stableTimeStep();
    return solid_->stableTimeStep();
}

void Simulation::step(Real t, Real dt) {
    if (coupling_) {
        last_ = coupling_->step(dt);
        work_ += last_.workOnSolid;
        workExternal_ += last_.workExternal;
        imbalance_ += last_.momentumImbalance;
        impulse_ += last_.loadOnSolid.norm() * dt;
        springImpulse_ += last_.springOnSolid * dt;
        subStepsTotal_ += last_.subSteps;
        subStepsMax_ = std::max(subStepsMax_, last_.subSteps);
    } else if (fluid_) {
        fluid_->step(dt);
    } else if (loads_.loads.empty()) {
        solid_->step(dt);
    } else {
        loads_.loads.evaluate(t, solid_->particles(), externalForce_);
        solid_->step(dt, externalForce_);
    }
    if (fluid_ && fluidSetup_.sponge) {
        const SpongeLayer& sponge = *fluidSetup_.sponge;
        fluid_->scaleVelocities([&](const Vec& x) { return sponge.stepFactor(x[0], dt); });
    }
}

void Simulation::afterStep(Real t) {
    if (fluid_) fluid_->synchroniseTime(t);
    if (solid_) watch_.check(t, solid_->particles());
}

std::vector<std::string> Simulation::probeNames() const {
    std::vector<std::string> names;
    if (fluid_) names = fluidProbes_.names();
    if (solid_)
        for (const auto& n : solidProbes_.names())
            names.push_back(n);
    if (coupling_)
        for (const char* n :
             {"load_x", "load_y", "substeps", "E_fluid_kin", "E_fluid_pot", "E_fluid_int",
              "E_solid_kin", "E_solid_el", "E_solid_pot", "W_interface", "W_external"})
            names.emplace_back(n);
    for (std::size_t k = 0; k < loads_.moorings.size(); ++k)
        for (const char* axis : {"_fx", "_fy"})
            names.push_back("anchor_" + std::to_string(k + 1) + axis);
    return names;
}

void Simulation::sampleProbes(Real t, std::vector<Real>& out) {
    out.clear();
    if (fluid_) fluidProbes_.sample(*fluid_, out);
    if (solid_) {
        solidProbes_.sample(*solid_, solidValues_, loads_.moorings);
        out.insert(out.end(), solidValues_.begin(), solidValues_.end());
    }
    if (coupling_) {
        const EnergyAccount e = fluidEnergy(*fluid_);
        for (Real v :
             {last_.loadOnSolid[0], last_.loadOnSolid[kUp], Real(last_.subSteps), e.fluidKin,
              e.fluidPot, e.fluidInt, solid_->kineticEnergy(), solid_->elasticEnergy(),
              solid_->gravityPotentialEnergy(), work_, workExternal_})
            out.push_back(v);
        // A resumed run samples again at the time of the snapshot it continues from: that
        // point of the tip series is already there.
        const bool againDx = !tipDx_.t.empty() && tipDx_.t.back() == t;
        const bool againDy = !tipDy_.t.empty() && tipDy_.t.back() == t;
        if (!references_.recordedUpTo(t)) references_.record(t, solidValues_);
        if (tipDxColumn_ >= 0 && !againDx) {
            tipDx_.t.push_back(t);
            tipDx_.value.push_back(solidValues_[static_cast<std::size_t>(tipDxColumn_)]);
        }
        if (tipDyColumn_ >= 0 && !againDy) {
            tipDy_.t.push_back(t);
            tipDy_.value.push_back(solidValues_[static_cast<std::size_t>(tipDyColumn_)]);
        }
    }
    for (const MooringLine* m : loads_.moorings)
        for (int d = 0; d < kDim; ++d)
            out.push_back(m->reaction()[d]);
}

std::vector<io::ParticleSetView> Simulation::snapshotSets() {
    std::vector<io::ParticleSetView> sets;
    if (fluid_) sets = fluidViews(*fluid_, idScratch_);
    if (solid_) sets.push_back(solidView(solid_->particles(), solidBuffers_));
    return sets;
}

void Simulation::describe(io::RunReport& r, int threads) const {
    r.set("mode", mode_);
    if (coupling_) {
        r.set("scheme", scheme_.name);
        r.set("scheme_citation", scheme_.citation);
        r.set("scheme_conserves_momentum", scheme_.conservesMomentum);
        r.set("acceleration_relaxation", relaxation_);
        r.set("two_sided_dummies", twoSided_);
        r.set("coupling_cfl", couplingCfl_);
        r.set("coupling_interface_stiffness", interfaceStiffness_);
        r.set("coupling_spring_reaction", springReaction_);
        r.set("interface_mass_per_area", massPerArea_);
        r.set("added_mass_number", addedMassNumber());
    }
    r.set("fluid_particles", static_cast<long long>(fluid_ ? fluid_->particles().size() : 0));
    r.set("solid_particles", static_cast<long long>(solid_ ? solid_->particles().size() : 0));
    if (solid_) r.set("clamped_particles", static_cast<long long>(clamped_));
    r.set("boundary_particles", static_cast<long long>(boundaryParticles_));
    r.set("threads", static_cast<long long>(threads));
    if (fluid_) {
        r.set("sound_speed", fluid_->parameters().soundSpeed);
        r.set("smoothing_length", fluid_->parameters().kappa * fluid_->parameters().dx);
    } else {
        r.set("sound_speed", solid_->soundSpeed());
        r.set("smoothing_length", solid_->smoothingLength());
        r.set("time_step", solid_->stableTimeStep());
    }
    if (coupling_) {
        r.set("solid_sound_speed", solid_->soundSpeed());
        r.set("solid_smoothing_length", solid_->smoothingLength());
        r.set("solid_time_step", solid_->stableTimeStep());
        r.set("fluid_particles_left_out_under_solids", static_cast<long long>(carved_));
    }
    if (solid_) {
        r.set("bodies", static_cast<long long>(bodies_.size()));
        r.set("external_loads", static_cast<long long>(loads_.loads.size()));
    }
    if (fluidSetup_.wavemaker) writeWaveReport(r.object("wave"), fluidSetup_);
    if (gray_) {
        // Linear plate theory for the plot (post/plot_solid_tip.py): ω, T and the tip amplitude
        // V_f c_s / ω of the mode normalised to v_y(L) = V_f c_s.
        io::JsonObject& g = r.object("plate_theory");
        g.set("vf", gray_->vf);
        g.set("clamp_x", gray_->clampX);
        g.set("length", gray_->length);
        g.set("kL", GrayCantilever::kL);
        g.set("bulk_sound_speed", bulkSoundSpeed_);
        g.set("omega", grayOmega_);
        g.set("period", 2.0 * std::numbers::pi / grayOmega_);
        g.set("tip_amplitude", gray_->vf * bulkSoundSpeed_ / grayOmega_);
    }
    if (resume_) {
        io::JsonObject& o = r.object("resumed_from");
        o.set("snapshot", fs::absolute(resume_->file).string());
        o.set("time", resume_->time);
        o.set("step", resume_->step);
    }
}

void Simulation::summarise(io::RunReport& r, RunSummary& s, Real tReached, long long steps,
                           double wall) const {
    const std::size_t nFluid = fluid_ ? fluid_->particles().size() : 0;
    const std::size_t nSolid = solid_ ? solid_->particles().size() : 0;
    s.scheme = scheme_.name;
    s.twoSidedDummies = twoSided_;
    s.accelerationRelaxation = relaxation_;
    s.tReached = tReached;
    s.wallSeconds = wall;
    s.steps = steps;
    s.fluidParticles = static_cast<long long>(nFluid);
    s.solidParticles = static_cast<long long>(nSolid);
    r.set("t_reached", tReached);
    r.set("steps", steps);
    r.set("wall_seconds", wall);
    // particle-steps of the part that sets the step: the fluid when there is one
    const double n = static_cast<double>(fluid_ ? nFluid : nSolid);
    r.set("particle_steps_per_second", wall > 0 ? n * static_cast<double>(steps) / wall : 0.0);
    if (fluid_) {
        const auto& t = fluid_->timers();
        r.set("seconds_neighbour_search", t.neighbours);
        r.set("seconds_boundary_pressure", t.boundary);
        r.set("seconds_force_loops", t.forces);
        r.set("seconds_integration", t.integrate);
        r.set("fluid_list_rebuilds", fluid_->neighbourRebuilds());
    }
    if (solid_) {
        r.set("solid_list_builds", solid_->listBuilds());
        r.set("solid_team_steps", solid_->teamSteps());
    }
    if (solid_ && !coupling_) {
        r.set("kinetic_energy", solid_->kineticEnergy());
        r.set("elastic_energy", solid_->elasticEnergy());
    }
    if (!coupling_) return;
    s.solidShare = wall > 0 ? coupling_->solidSeconds() / wall : 0.0;
    s.subStepsMean =
        steps > 0 ? static_cast<double>(subStepsTotal_) / static_cast<double>(steps) : 0.0;
    s.subStepsMax = subStepsMax_;
    s.momentumImbalance = impulse_ > 0 ? imbalance_ / impulse_ : 0.0;
    const Real tMax = std::min<Real>(0.4, tReached);
    s.references = references_.errors(tMax);
    peak(tipDx_, s.peakDx, s.tPeakDx);
    peak(tipDy_, s.peakDy, s.tPeakDy);
    r.set("solid_substeps", subStepsTotal_);
    r.set("substeps_mean", s.subStepsMean);
    r.set("substeps_max", static_cast<long long>(subStepsMax_));
    r.set("seconds_solid_substeps", coupling_->solidSeconds());
    r.set("seconds_interface", coupling_->interfaceSeconds());
    r.set("momentum_imbalance_relative", s.momentumImbalance);
    // The interface springs' net impulse over the run against the load's (0 without them).
    r.set("interface_spring_impulse_relative",
          impulse_ > 0 ? springImpulse_.norm() / impulse_ : 0.0);
    r.set("interface_work", work_);
    r.set("external_work", workExternal_);
    references_.report(r, tMax);
    r.set("peak_tip_dx", s.peakDx);
    r.set("peak_tip_dx_time", s.tPeakDx);
    r.set("peak_tip_dy", s.peakDy);
    r.set("peak_tip_dy_time", s.tPeakDy);
}

std::string Simulation::doneLine(long long steps, double wall, int threads) const {
    std::ostringstream m;
    m << "floesph: " << steps << " steps";
    if (coupling_)
        m << " (" << subStepsTotal_ << " solid sub-steps), " << fluid_->particles().size()
          << " fluid and " << solid_->particles().size() << " solid particles, scheme "
          << scheme_.name;
    else if (fluid_)
        m << ", " << fluid_->particles().size() << " fluid particles";
    else
        m << ", " << solid_->particles().size() << " solid particles";
    m << ", " << wall << " s on " << threads << " thread(s); output in "
      << settings_.outDir.string();
    return m.str();
}

} // namespace floe::app
