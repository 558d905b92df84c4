#pragma once
/// \file CoupledStepper.hpp
/// One coupled step, fluid first (ARCHITECTURE "One coupled step", Z19 §3.3):
///  1. n = subStepCount(Δt, solid stable step);
///  2. the ice's dummy layer takes the solid's positions and volumes V_s = m_s/ρ_s and the
///     solid velocity and acceleration averaged over the previous fluid step; during the fluid
///     step it moves on with that velocity (so its positions and velocity agree in the
///     continuity equation); the fluid–solid neighbour lists are rebuilt;
///  3. the scheme fills the layer's pressure and adds extra fluid accelerations;
///  4. the fluid takes its step;
///  5. the scheme computes the load on each solid particle;
///  6. the solid takes n equal sub-steps under that load, held constant;
///  7. the solid's averaged velocity (Δx/Δt) and acceleration (Δv/Δt) are kept for step 2.
///
/// Stability (not in Z19): the acceleration in the Adami pressure of the layer, Z19 (22), lags
/// one fluid step behind the solid. Its term −ρ_f (a_s · r_sf) acts like an added mass of about
/// ρ_f h_f per unit area, and with the lag the loop a^{n+1} = (F − k a^n)/m flips sign every
/// step and grows once k exceeds the solid's mass per area (the thin rubber gate: 5.5 kg/m²
/// against ≈ 4–6 kg/m² at the coarse resolutions; measured: the load alternates by ±10⁴ N/m).
/// So the layer sees a relaxed acceleration ā* ← ω ā + (1 − ω) ā*: at the step-to-step
/// (Nyquist) frequency the loop gain falls by ω/(2 − ω), while the response to the structure's
/// own motion (≫ Δt) only lags by (1 − ω)/ω steps. ω = 1 is Z19 as written.
/// Neither solver knows of the other: the fluid sees a BoundaryParticles set, the solid an
/// external force per particle.

#include "core/CellGrid.hpp"
#include "core/NeighbourList.hpp"
#include "coupling/InterfaceGeometry.hpp"
#include "coupling/InterfaceScheme.hpp"
#include "coupling/SubCycle.hpp"
#include "coupling/SubStepLoads.hpp"
#include "fluid/FluidSolver.hpp"
#include "solid/ExternalLoad.hpp"
#include "solid/SolidBody.hpp"
#include "solid/SolidSolver.hpp"

#include <memory>

namespace floe {

/// What one coupled step did; sums are over the solid particles [N/m in 2-D].
struct CoupledStepReport {
    Real dt = 0.0;
    int subSteps = 0;
    Vec loadOnSolid = Vec::Zero(); ///< Σ_s F_s (the scheme's load)
    /// The interface force the fluid received: −Σ (recorded pressure reactions) − Σ m_f a_extra.
    /// Only known for layers with recordForce (else the pressure part is not counted).
    Vec loadOnFluid = Vec::Zero();
    /// |loadOnSolid + loadOnFluid| Δt: the momentum the interface created this step [N s/m].
    Real momentumImbalance = 0.0;
    /// Σ_s F_s · (x_s^{n+1} − x_s^n): work of the load on the solid this step [J/m].
    Real workOnSolid = 0.0;
    /// The external loads (moorings, point loads), summed over the solid and averaged over the
    /// sub-steps [N/m], and their work this step [J/m].
    Vec externalOnSolid = Vec::Zero();
    /// The interface springs' force (setInterfaceStiffness), summed and averaged [N/m].
    Vec springOnSolid = Vec::Zero();
    Real workExternal = 0.0;
};

class CoupledStepper {
  public:
    /// Attaches the dummy layer to `fluid` (both solvers must outlive the stepper, and the
    /// fluid must not have been initialised yet). Throws InputError when the scheme needs an
    /// interface geometry the solid cannot give.
    /// `accelerationRelaxation` ω in (0, 1] (see above); InputError outside.
    /// `twoSidedDummies`: give the layer side normals (BoundaryParticles::sideNormal, from the
    /// interface geometry, so 2-D convex lattice bodies only) so that fluid on one face of a
    /// solid thinner than 2h_f does not see the other face's pressure (docs/NUMERICS.md,
    /// "Thin solids"). Off: one pressure per dummy, as in Z19.
    /// `bodies`: the solid's separate bodies (empty: one body), each with its own surface.
    CoupledStepper(FluidSolver& fluid, SolidSolver& solid, std::unique_ptr<InterfaceScheme> scheme,
                   Real accelerationRelaxation = 1.0, bool twoSidedDummies = false,
                   std::span<const SolidBody> bodies = {});

    /// Loads from outside the water (moorings, point loads), evaluated at the start of every
    /// solid sub-step and added to the interface load (borrowed; may be null).
    void setExternalLoads(ExternalLoads* loads) { external_ = loads; }

    /// Fill the dummy layer and initialise the fluid at t0.
    void initialise(Real t0 = 0.0);

    /// What a coupled step carries over to the next beyond the two solvers' own states: the
    /// solid's averaged velocity and the relaxed averaged acceleration the dummy layer and
    /// the schemes see (everything else is rebuilt at the start of each step).
    struct Carried {
        Field<Vec> meanVelocity, meanAcceleration;
    };
    Carried carried() const { return {meanVelocity_, meanAcceleration_}; }
    /// Instead of initialise(), after both solvers were restored: continue from `c` (taken by
    /// carried() of a stepper of the same case; std::invalid_argument otherwise) at time t.
    /// The sub-cycle clock starts again at t (it counts this run's steps).
    void restore(const Carried& c, Real t);

    /// The added-mass limit of this explicit coupling (docs/PERFORMANCE.md, "The coupled step's
    /// added-mass limit"): the fluid's pressure answers the ice layer's motion within one step,
    /// so a light solid of mass m_s per unit interface area on fluid of density ρ_f is an
    /// oscillator of frequency ω_c ~ c_f √(ρ_f / (m_s h_f)), and the staggered step diverges once
    /// ω_c Δt = (Δt (c_f + v_max)/h_f) √(ρ_f h_f / m_s) exceeds about 0.25–0.29 (measured on
    /// four setups). With `factor` C_c > 0 the coupled step is also kept to
    /// C_c √(m_s / (ρ_f h_f)) h_f/(c_f + v_max); 0 (the default) leaves the fluid's step alone.
    void setAddedMassLimit(Real factor, Real massPerArea);
    /// Interface springs, which lift the added-mass limit above (docs/PERFORMANCE.md, "Interface
    /// springs"). Within a fluid step the solid moves under a load the fluid computed for the
    /// ice layer moving on the previous step's mean velocity; the water answers the solid's
    /// departure from that path only in the next step, and that one-step-late answer is what
    /// diverges. With `beta` > 0 each sub-step adds the answer early, on the solid only:
    /// −k_i (x_i − x_i⁰ − t v_layer,i), k_i = β ρ_f V_i w_i / τ² (τ = h_f/(c_f + v_max), so
    /// ρ_f/τ² ≈ ρ_f c_f²/h_f², the water's stiffness per area over h_f), w_i = Σ_f V_f W_if the
    /// share of particle i's kernel in water (0 on dry and clamped particles). Not momentum-
    /// exact unless setSpringReaction: the springs' force is reported
    /// (CoupledStepReport::springOnSolid) and counted in the momentum imbalance. The sub-steps are
    /// raised if needed so that √(k_i/m_i) Δt_s ≤ 0.5. 0 (default): off, bit for bit as without.
    void setInterfaceStiffness(Real beta) { stiffness_ = beta; }
    /// With `on`, the springs' impulse on each solid particle over a fluid step is handed back
    /// to the water around it at the step's end, −J_i V_f W_if / w_i to each fluid particle f
    /// (the kernel shares the springs' k_i were taken from), so that the interface stays
    /// momentum-exact per step with the springs (docs/NUMERICS.md, "Interface springs").
    void setSpringReaction(bool on) { springReaction_ = on; }
    /// ω_c Δt of a step Δt by the formula above (the added-mass number).
    Real addedMassNumber(Real dt) const;
    Real interfaceMassPerArea() const { return massPerArea_; }

    /// The fluid's stable step (the solid is sub-cycled within it), and the added-mass limit
    /// when one is set.
    Real stableTimeStep() const;
    int subStepsFor(Real dt) const { return subStepCount(dt, solid_.stableTimeStep()); }

    CoupledStepReport step(Real dt);

    const BoundaryParticles& dummyLayer() const { return dummy_; }
    const InterfaceGeometry& geometry() const { return geometry_; }
    /// k_i of the last step (empty when the interface springs are off).
    const Field<Real>& springStiffness() const { return springK_; }
    const InterfaceScheme& scheme() const { return *scheme_; }
    const SubCycleClock& clock() const { return clock_; }
    /// The last load on every solid particle.
    const Field<Vec>& load() const { return load_; }
    /// Wall-clock seconds in the solid sub-steps and in the interface (lists and scheme).
    double solidSeconds() const { return solidSeconds_; }
    double interfaceSeconds() const { return interfaceSeconds_; }

  private:
    void fillLayer();
    void rebuildLists();
    InterfaceState state(Real dt) const;
    /// The solid over one fluid step of length dt from t0, in r.subSteps sub-steps.
    void advanceSolid(Real t0, Real dt, CoupledStepReport& r);
    /// k_i of setInterfaceStiffness for this step (lists fresh, before the fluid step); raises
    /// r.subSteps if the springs need it.
    void interfaceSprings(CoupledStepReport& r);
    /// The springs' reaction on the water (setSpringReaction), after the sub-steps.
    void springReaction(Real dts, CoupledStepReport& r);

    FluidSolver& fluid_;
    SolidSolver& solid_;
    std::unique_ptr<InterfaceScheme> scheme_;
    BoundaryParticles dummy_;
    InterfaceGeometry geometry_;
    SubCycleClock clock_;

    CellGrid solidGrid_;
    NeighbourList fluidToSolid_;
    NeighbourList solidToFluid_;
    Real radius_ = 0.0;

    Field<Vec> meanVelocity_;
    Field<Vec> meanAcceleration_; ///< relaxed (what the layer and the schemes see)
    Real relaxation_ = 1.0;
    Real addedMassFactor_ = 0.0;  ///< C_c (0: no limit)
    Real massPerArea_ = 0.0;      ///< m_s, the lightest body's mass per unit interface area
    Real stiffness_ = 0.0;        ///< β of setInterfaceStiffness (0: off)
    Field<Real> springK_;         ///< k_i of this step (setInterfaceStiffness)
    bool springReaction_ = false; ///< setSpringReaction
    /// The springs' reaction targets, per solid particle i the entries
    /// [reactionStart_[i], reactionStart_[i+1]): fluid index and original id at the step's
    /// start, and share V_f W_if / w_i.
    std::vector<std::size_t> reactionStart_;
    std::vector<Index> reactionIndex_, reactionId_;
    std::vector<Real> reactionShare_;
    std::vector<Index> fluidIndexOfId_; ///< current fluid index of each original id (re-sorts)
    long long reordersAtStart_ = 0;
    Field<Vec> layerStart_; ///< dummy positions at the start of the fluid step
    Real layerT0_ = 0.0;
    Field<Vec> load_;
    Field<Vec> extra_;
    Field<Vec> x0_, v0_;
    ExternalLoads* external_ = nullptr;
    SubStepLoads subLoads_; ///< the solid's force in each sub-step
    double solidSeconds_ = 0.0;
    double interfaceSeconds_ = 0.0;
};

} // namespace floe
