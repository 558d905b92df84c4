#pragma once
/// \file CoupledRun.hpp
/// `floesph run` for case.mode = coupled: water ([fluid], [geometry]) and an elastic solid
/// ([solid]) joined by an interface scheme ([coupling]), stepped by CoupledStepper.
///
/// Besides the case's probes, probes.csv of a coupled run always carries the interface and the
/// energy account (Z19 Fig. 6), per unit depth in 2-D:
///   load_x, load_y        net interface force on the solid [N/m];
///   substeps              solid sub-steps in the last fluid step;
///   E_fluid_kin, E_fluid_pot, E_fluid_int   Σ ½mv², Σ −m g·x, Σ m e(ρ) of the water [J/m];
///   E_solid_kin, E_solid_el, E_solid_pot    the solid's kinetic, strain and gravity energy;
///   W_interface           work done on the solid by the interface load since t = 0 [J/m].

#include "apps/CaseConfig.hpp"
#include "apps/Run.hpp"

#include <filesystem>
#include <string>

namespace floe::app {

/// What `floesph compare` tabulates of one coupled run.
struct CoupledSummary {
    std::string scheme;
    std::string status; ///< "completed" or "failed: …"
    Real tReached = 0.0;
    Real erDx = std::numeric_limits<Real>::quiet_NaN(); ///< Er_d of tip_dx (NaN: no reference)
    Real erDy = std::numeric_limits<Real>::quiet_NaN();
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

/// Run a coupled case already loaded from `caseFile`. Same exit codes as runCase. When
/// `summary` is given it is filled (also after a numerical failure).
int runCoupledCase(const std::filesystem::path& caseFile, const CaseConfig& config,
                   const RunOptions& options, CoupledSummary* summary = nullptr);

} // namespace floe::app
