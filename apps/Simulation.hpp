#pragma once
/// \file Simulation.hpp
/// One run, assembled from what the case holds (ARCHITECTURE, "Wave–ice extension"): a fluid
/// with its walls, wavemaker and sponge when the case has water; the solid's bodies with their
/// clamps and external loads (moorings, point loads) when it has a solid; the coupling when it
/// has both; the probes of each. case.mode names what the case holds (fluid | solid | coupled)
/// and checks that the keys agree with it; the one driver loop (Run.cpp, runLoadedCase)
/// advances any of them the same way:
///   initialise; sample; snapshot; repeat { dt = clock.proposeStep(stableTimeStep());
///   step(dt); clock.advance(dt); afterStep(t); sample and snapshot when due }.
///
/// Besides the case's probes, probes.csv of a coupled run always carries the interface and the
/// energy account (Z19 Fig. 6), per unit depth in 2-D:
///   load_x, load_y        net interface force on the solid [N/m];
///   substeps              solid sub-steps in the last fluid step;
///   E_fluid_kin, E_fluid_pot, E_fluid_int   Σ ½mv², Σ −m g·x, Σ m e(ρ) of the water [J/m];
///   E_solid_kin, E_solid_el, E_solid_pot    the solid's kinetic, strain and gravity energy;
///   W_interface           work done on the solid by the interface load since t = 0 [J/m];
///   W_external            work done by the external loads (moorings, point loads) [J/m];
/// and any run with mooring lines the force on each anchor, anchor_I_fx, anchor_I_fy [N/m].

#include "apps/BodyWatch.hpp"
#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "apps/CaseLoads.hpp"
#include "apps/Probes.hpp"
#include "apps/RestartState.hpp"
#include "apps/Resume.hpp"
#include "apps/Run.hpp"
#include "apps/SolidCase.hpp"
#include "apps/SolidProbes.hpp"
#include "apps/TipError.hpp"
#include "apps/TipReferences.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "coupling/CoupledStepper.hpp"
#include "fluid/FluidSolver.hpp"
#include "solid/SolidSolver.hpp"

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace floe::app {

/// What `floesph compare` tabulates of one run (filled for every mode; the interface fields
/// stay zero without a coupling).
struct RunSummary {
    std::string scheme;
    std::string status; ///< "completed" or "failed: …"
    Real tReached = 0.0;
    /// Er_d against every reference of the case ([reference] series), the primary first.
    std::vector<ReferenceError> references;
    Real peakDx = 0.0, tPeakDx = 0.0, peakDy = 0.0, tPeakDy = 0.0;
    double wallSeconds = 0.0;
    double solidShare = 0.0; ///< fraction of the wall time in the solid sub-steps
    double subStepsMean = 0.0;
    int subStepsMax = 0;
    /// Σ_steps |momentum created by the interface| / Σ_steps |Σ F_s| Δt.
    Real momentumImbalance = 0.0;
    long long fluidParticles = 0, solidParticles = 0, steps = 0;
    /// The coupling settings every scheme of a comparison shares.
    bool twoSidedDummies = false;
    Real accelerationRelaxation = 1.0;
};

class Simulation {
  public:
    /// Read and check every key of the case and build what it holds. Throws InputError
    /// (naming the file, line and key); writes nothing. `resumeFrom`: a snapshot of a run of
    /// this case to continue from (apps/Resume.hpp), or empty.
    static std::unique_ptr<Simulation> build(const CaseConfig& c,
                                             const std::filesystem::path& resumeFrom = {});

    const RunSettings& settings() const { return settings_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    const std::string& mode() const { return mode_; }
    /// Where the run starts (the snapshot's time and step count when resumed, else 0).
    Real startTime() const { return resume_ ? resume_->time : 0.0; }
    long long startStep() const { return resume_ ? resume_->step : 0; }
    /// The driver loop's clock and probe schedule to continue with, when resumed exactly.
    const std::optional<DriverState>& driverState() const { return driver_; }
    /// The restart arrays of a snapshot taken now (apps/RestartState.hpp).
    std::vector<io::RestartArray> restartArrays(const DriverState& d) const;

    /// Evaluate the initial rates (fluid) and fill the interface layer (coupling).
    void initialise();
    /// The step the parts allow: the fluid's (the solid is sub-cycled in it) or the solid's.
    Real stableTimeStep() const;
    /// Advance everything by dt from time t: the coupled step, the fluid step or the solid
    /// step under its external loads; then the sponge.
    void step(Real t, Real dt);
    /// After the clock has advanced to t: synchronise the fluid's time, watch the bodies.
    /// Throws NumericalError when a body has left the tank or torn apart.
    void afterStep(Real t);

    /// Solid sub-steps of the last coupled step (1 outside coupled mode): the progress line's.
    int lastSubSteps() const { return coupling_ ? last_.subSteps : 1; }

    std::vector<std::string> probeNames() const;
    /// The probes' values now (in probeNames() order); coupled runs also keep the tip series.
    void sampleProbes(Real t, std::vector<Real>& out);
    /// The particle sets of a snapshot: fluid, boundary sets, solid.
    std::vector<io::ParticleSetView> snapshotSets();

    /// run.json entries known before the run.
    void describe(io::RunReport& r, int threads) const;
    /// run.json entries at the end and the summary `floesph compare` tabulates.
    void summarise(io::RunReport& r, RunSummary& s, Real tReached, long long steps,
                   double wall) const;
    /// The closing line "floesph: N steps, … output in DIR".
    std::string doneLine(long long steps, double wall, int threads) const;

  private:
    Simulation() = default;
    /// The coupled-mode checks and edits (overlaps, the water under the floes), the scheme and
    /// the coupling keys.
    void buildCoupling(const CaseConfig& c, FluidSetup& fluid, SolidSetup& solid);
    /// Build the solvers (and the coupling) from the checked setups.
    void assemble(FluidSetup& fluid, SolidSetup& solid);
    void readReferences(const CaseConfig& c);

    std::string mode_;
    RunSettings settings_;
    std::vector<std::string> warnings_;
    std::optional<ResumePoint> resume_;
    std::optional<DriverState> driver_; ///< set when resumed from a restart state
    /// Read the restart state into the assembled solvers.
    void restore(const std::filesystem::path& snapshot);

    // The water, when the case has one.
    std::unique_ptr<FluidSolver> fluid_;
    /// The fluid case as built, its particles moved into fluid_: the wavemaker (for run.json's
    /// wave section), the sponge, the tank and the still water.
    FluidSetup fluidSetup_;
    std::size_t boundaryParticles_ = 0;
    Probes fluidProbes_;
    Field<Real> idScratch_;

    // The solid, when the case has one.
    std::unique_ptr<SolidSolver> solid_;
    SolidBodies bodies_;
    std::size_t clamped_ = 0;
    CaseLoads loads_;
    Field<Vec> externalForce_;
    BodyWatch watch_;
    SolidProbes solidProbes_;
    SolidViewBuffers solidBuffers_;
    std::optional<GrayCantilever> gray_;
    Real grayOmega_ = 0.0;
    Real bulkSoundSpeed_ = 0.0;

    // The coupling, when the case has both.
    std::unique_ptr<InterfaceScheme> pendingScheme_; ///< read by build(), owned by coupling_
    std::unique_ptr<CoupledStepper> coupling_;
    std::string schemeName_;
    SchemeInfo scheme_;
    Real relaxation_ = 0.2;
    bool twoSided_ = true;
    /// ω_c Δt of the fluid's own step factor (coupled runs with a plate).
    Real addedMassNumber() const;
    Real interfaceStiffness_ = 0.0;   ///< coupling.interface_stiffness β (0: off)
    bool springReaction_ = false;     ///< coupling.spring_reaction
    Vec springImpulse_ = Vec::Zero(); ///< Σ (the interface springs' force) Δt [N s/m]
    Real couplingCfl_ = 0.0;          ///< coupling.cfl: the added-mass step factor (0: none)
    Real massPerArea_ = 0.0;          ///< the lightest plate's ρ_s × thickness [kg/m²]
    std::size_t carved_ = 0;
    CoupledStepReport last_;
    Real work_ = 0.0, workExternal_ = 0.0, imbalance_ = 0.0, impulse_ = 0.0;
    long long subStepsTotal_ = 0;
    int subStepsMax_ = 0;
    // The references' Er_d; the series of the first tip_dx / tip_dy probes for the peaks.
    TipReferences references_;
    int tipDxColumn_ = -1, tipDyColumn_ = -1;
    Series tipDx_, tipDy_;
    std::vector<Real> solidValues_;
};

} // namespace floe::app
