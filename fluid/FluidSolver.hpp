#pragma once
/// \file FluidSolver.hpp
/// Weakly compressible δ-SPH (NUMERICS §2): Tait EOS, continuity with the Antuono δ-term and
/// renormalised density gradient, Colagrossi momentum, Monaghan viscosity, XSPH, Z19 (21) time
/// step, and a second-order integrator that is Störmer–Verlet in both pairs that matter:
/// position Verlet for (x, v) and velocity-Verlet for the acoustic pair (ρ, v). See step().

#include "core/CellGrid.hpp"
#include "core/ColouredPairs.hpp"
#include "core/Kernel.hpp"
#include "core/NeighbourList.hpp"
#include "core/Types.hpp"
#include "fluid/BoundaryParticles.hpp"
#include "fluid/Eos.hpp"
#include "fluid/FluidParameters.hpp"
#include "fluid/FluidParticles.hpp"

#include <memory>
#include <span>
#include <vector>

namespace floe {

/// Wall-clock seconds spent in the solver's phases (for the run report and the benchmarks).
struct FluidTimers {
    double neighbours = 0.0; ///< cell grids and neighbour lists
    double boundary = 0.0;   ///< dummy-particle pressure
    double forces = 0.0;     ///< density gradient and the rate loop
    double integrate = 0.0;  ///< kicks, drift, watchdog, reordering
};

/// Everything a step carries over to the next beyond the case as built: the particles in
/// their store order (the order sets the order of every sum) with the rates the integrator
/// carries (acceleration, Dρ/Dt, XSPH), the positions the current neighbour lists were built
/// at, the boundary sets' kinematics, the clocks and the step-size inputs. With it,
/// FluidSolver::restore continues a run bit for bit.
struct FluidSolverState {
    FluidParticles particles;
    Field<Index> ids;
    Field<Vec> builtPosition;
    std::vector<Field<Vec>> boundaryPosition, boundaryVelocity, boundaryAcceleration,
        boundaryBuiltPosition;
    /// Recomputed before every use; kept so that the first snapshot of a resumed run shows
    /// the walls as the last one of the run it continues.
    std::vector<Field<Real>> boundaryPressure;
    Real time = 0.0;
    long long steps = 0;
    Real maxSpeed = 0.0, maxAcceleration = 0.0;
};

class FluidSolver {
  public:
    FluidSolver(const FluidParameters& params, FluidParticles particles);

    /// A boundary set the solver owns (walls, wavemaker). Returns a stable reference.
    BoundaryParticles& addBoundary(BoundaryParticles set);
    /// A boundary set owned elsewhere (the ice's dummy layer); it must outlive the solver.
    void attach(BoundaryParticles& set);

    /// Builds neighbour lists and the rates at the start time; call once before step().
    void initialise(Real t0 = 0.0);

    /// The state to continue from (between steps, after initialise()).
    FluidSolverState state() const;
    /// Instead of initialise(): continue from `s`, taken by state() of a solver built from the
    /// same case (same particle and boundary counts; std::invalid_argument otherwise). The
    /// neighbour lists are rebuilt at the positions they were built at, so they are the same
    /// lists, in the same order.
    void restore(const FluidSolverState& s);

    /// Z19 (21) with the force criterion read as √(h/a_max) (NUMERICS §2 Fix).
    Real stableTimeStep() const;
    /// h/(c0 + v_max) of the last rate evaluation: the fluid's acoustic step before its factor.
    Real acousticTimeScale() const;

    /// One step of length dt. `extraAcceleration` (per fluid particle, optional) is added to
    /// the rates of this step, e.g. repulsive forces from an interface scheme.
    /// Throws NumericalError when the watchdog trips.
    void step(Real dt, std::span<const Vec> extraAcceleration = {});

    /// Multiplies every fluid particle's velocity by `factor(position)`: the hook for a sponge
    /// layer, Z19 (28). Call it between steps; it then acts on v^{n+1}, which is where Z19
    /// applies the sponge ("at the end of each time step"). A factor applied once per step
    /// damps at a rate −ln(factor)/Δt, so it depends on Δt (see SpongeLayer). The stored
    /// accelerations and density rates are untouched: they are recomputed by the next step.
    template <class F> void scaleVelocities(F&& factor) {
        for (std::size_t i = 0; i < p_.size(); ++i)
            p_.velocity[i] *= factor(p_.position[i]);
    }

    Real time() const { return t_; }
    /// Adopt the caller's time after a step (its Clock sums steps with compensation and lands
    /// exactly on output times; the solver's own sum drifts by round-off). |t − time()| must be
    /// a round-off difference.
    void synchroniseTime(Real t) { t_ = t; }
    const FluidParticles& particles() const { return p_; }
    const FluidParameters& parameters() const { return params_; }
    const WendlandC2& kernel() const { return kernel_; }
    const TaitEos& eos() const { return eos_; }
    /// Grid over the current fluid positions (valid between steps).
    const CellGrid& grid() const { return grid_; }
    /// The fluid's neighbours: the self list (every pair from both sides), or with halfPairs
    /// the neighbours j > i of each i, each pair once (ColouredPairs' list).
    const NeighbourList& fluidNeighbours() const {
        return params_.halfPairs ? pairs_.laterList() : fluidList_;
    }
    /// Entries of the full self list (each pair counted from both sides), either way.
    std::size_t fluidNeighbourEntries() const {
        return params_.halfPairs ? 2 * pairs_.pairCount() : fluidList_.pairCount();
    }
    std::size_t boundaryCount() const { return boundaries_.size(); }
    const BoundaryParticles& boundary(std::size_t k) const { return *boundaries_[k].set; }
    /// Original index of each particle (the store is re-sorted by cell now and then).
    const Field<Index>& ids() const { return id_; }
    const FluidTimers& timers() const { return timers_; }
    Real maxSpeed() const { return maxSpeed_; }
    /// Number of neighbour-list builds so far.
    long long neighbourRebuilds() const { return rebuilds_; }
    /// Number of re-sorts of the store so far: ids() and every index change only then.
    long long reorders() const { return reorders_; }
    /// Gives particle i (current order) an impulse [N s/m in 2-D]: v_i += J / m_i. For forces
    /// computed outside the step (the coupling's interface springs' reaction), between steps.
    void applyImpulse(std::size_t i, const Vec& impulse) { p_.velocity[i] += impulse / p_.mass[i]; }
    Real maxAcceleration() const { return maxAccel_; }

  private:
    struct BoundaryLink {
        BoundaryParticles* set = nullptr;
        std::unique_ptr<BoundaryParticles> owned;
        CellGrid grid;
        NeighbourList fluidToBoundary;
        NeighbourList boundaryToFluid;
        Field<Vec> builtPosition; ///< positions when the lists were built
    };

    void rebuildNeighbours();
    /// Rebuild the lists only when particles have moved far enough to leave the skin.
    void ensureNeighbours();
    void updatePressures(); ///< also refreshes the volumes m/ρ
    void forcePass(std::span<const Vec> extraAcceleration);
    void densityGradientPass();
    void continuityPass();
    // The momentum pass, each pair from both sides or (FluidParameters::halfPairs) once;
    // Viscous = false leaves out the artificial viscosity, for α = 0.
    template <bool Viscous> void forcePassFull(std::span<const Vec> extraAcceleration);
    /// With `Gradient` the pass also sums the δ-term's renormalised density gradient at the
    /// same state into gradRho_ (FluidParameters::midStepDensityGradient).
    template <bool Viscous, bool Gradient>
    void forcePassHalf(std::span<const Vec> extraAcceleration);
    // The continuity pass with each fluid pair once.
    void continuityPassHalf();
    /// The boundary sets' terms of particle i's momentum and continuity sums, added to `acc`
    /// and `drho` in list order (shared by both forms of the passes).
    void addBoundaryForces(std::size_t i, const Vec& xi, Real pI, Real invRhoI, Vec& acc) const;
    /// Particle i's fluid sum `acc` plus the boundary terms, gravity and the extra acceleration,
    /// stored as its acceleration and returned (shared by both forms of the momentum pass).
    Vec completeAcceleration(std::size_t i, Vec acc, Real pI, Real invRhoI,
                             std::span<const Vec> extraAcceleration);
    void addBoundaryContinuity(std::size_t i, const Vec& xi, const Vec& vi, Real& drho) const;
    void recordBoundaryForces();
    void moveBoundaries(Real t);
    void reorderByCell();
    void checkState() const;

    FluidParameters params_;
    FluidParticles p_;
    WendlandC2 kernel_;
    TaitEos eos_;
    Real t_ = 0.0;
    long long steps_ = 0;
    bool initialised_ = false;

    CellGrid grid_;
    NeighbourList fluidList_; ///< the self list, without halfPairs
    ColouredPairs pairs_;     ///< with halfPairs: the pairs j > i, once, in colours
    std::vector<BoundaryLink> boundaries_;

    Field<Index> id_;
    // scratch, sized once
    Field<Vec> gradRho_;
    Field<Vec> viscousVelocity_; ///< velocity predicted to mid-step for the viscous term
    Field<Real> halfDensity_;
    Field<Real> volume_; ///< m/ρ, refreshed whenever ρ changes before a pass
    Field<Real> reorderScalar_;
    // scratch of the half-pair passes (sized on first use)
    Field<Mat> pairMatrix_;
    Field<Vec> pairVector_, pairVector2_;
    Field<Real> pairScalar_, pairScalar2_;
    Field<Vec> reorderVector_;
    Field<Index> reorderIndex_;

    /// Verlet lists: built with radius 2h(1 + skin) and kept while no two particles can have
    /// closed the skin; pairs beyond 2h add exactly zero. 0.1 costs 21 % more list entries
    /// (rejected by a distance check) and saves most rebuilds.
    static constexpr Real kSkin = 0.1;
    Field<Vec> builtPosition_;
    long long rebuilds_ = 0;
    long long reorders_ = 0;
    Real maxSpeed_ = 0.0;
    Real maxAccel_ = 0.0;
    FluidTimers timers_;
};

} // namespace floe
