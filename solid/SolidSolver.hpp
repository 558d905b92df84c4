#pragma once
/// \file SolidSolver.hpp
/// Elastic-solid SPH (Z19 §2, NUMERICS §3): continuity, momentum with artificial viscosity and
/// artificial stress, Hooke–Jaumann stress rate from the SFDI velocity gradient, XSPH, gravity,
/// clamped particles and an external force per particle (the coupling's load). The stress
/// divergence and gradient are total-Lagrangian by default (MomentumForm::TotalLagrangian:
/// SFDI weights of the initial configuration) or updated-Lagrangian (Z19 (17), SfdiAdjoint; see
/// SolidParameters for why TL is the default). The solver knows nothing of fluids or coupling.

#include "core/CellGrid.hpp"
#include "core/Kernel.hpp"
#include "core/NeighbourList.hpp"
#include "core/Types.hpp"
#include "solid/ArtificialStress.hpp"
#include "solid/ElasticMaterial.hpp"
#include "solid/HookeJaumann.hpp"
#include "solid/PlateLattice.hpp"
#include "solid/SaintVenantKirchhoff.hpp"
#include "solid/SfdiGradient.hpp"
#include "solid/SolidParameters.hpp"
#include "solid/SolidParticles.hpp"
#include "solid/SolidStepLoads.hpp"
#include "solid/TeamPairList.hpp"

#include <exception>
#include <span>

namespace floe {

/// What a step carries over to the next beyond the case as built: the particles (stress,
/// density, positions, velocities, …), the internal acceleration a^{n+1} kept for the next
/// kick, and the clocks. With it, SolidSolver::restore continues a run bit for bit.
struct SolidSolverState {
    SolidParticles particles;
    Field<Vec> internalAcceleration;
    Real time = 0.0;
    long long steps = 0;
    bool ratesValid = false;
};

/// Owns the solid particles and advances them in time.
///
/// Integrator (one neighbour rebuild and one evaluation of each rate per step): kick–drift–kick
/// (velocity Verlet / Störmer–Verlet), with (x, ρ, σ) as the "position-like" variables:
///  1. kick:  v^{n+½} = v^n + ½Δt a^n;
///  2. drift: at the mid-step positions x^n + ½Δt v^{n+½} (old neighbour list), with v^{n+½},
///     evaluate the velocity gradient L (SFDI, kernel, or TL's Ḟ F⁻¹), the continuity rate and
///     the XSPH correction; then
///     x^{n+1} = x^n + Δt (v^{n+½} + XSPH), ρ by the implicit midpoint of Dρ/Dt = ρ c (c the
///     continuity sum), σ by the objective Hughes–Winget update of Z19 (8) (HookeJaumann::advance);
///  3. rebuild the neighbour list at x^{n+1}, evaluate a^{n+1} (momentum: the chosen form);
///  4. kick:  v^{n+1} = v^{n+½} + ½Δt a^{n+1}.
/// For linear elasticity on a fixed geometry this is the staggered (σ, v) leapfrog, second order
/// and symplectic; the viscosity in a^{n+1} uses v^{n+½} (it is dissipative anyway).
/// a^{n+1} is kept for the first kick of the next step, so each step costs one gradient pass and
/// one momentum pass.
///
/// Threads: steps() runs its steps in one parallel region (step() is steps() of one) whose
/// loops share the particles out by index, the same to each thread in every loop. Every
/// particle's arithmetic is the same whoever computes it, and every sum runs over a list in a
/// fixed order, so the results are bit-for-bit the same for any thread count (and any
/// ThreadPolicy).
class SolidSolver {
  public:
    /// `spacing` is the initial particle spacing Δx_s (h_s = kappa Δx_s; Δd of the artificial
    /// stress). Throws InputError for inconsistent particles, a non-positive spacing or bad
    /// parameters. Clamped particles get zero velocity.
    SolidSolver(SolidParticles particles, const ElasticMaterial& material, Real spacing,
                const SolidParameters& parameters = {});

    const SolidParticles& particles() const { return p_; }
    /// Mutable access (to set initial velocities, pre-stress, …). Marks the stored acceleration
    /// stale so that the next step re-evaluates it; do not resize the store.
    SolidParticles& mutableParticles() {
        ratesValid_ = false;
        return p_;
    }

    const ElasticMaterial& material() const { return material_; }
    const SolidParameters& parameters() const { return params_; }
    const WendlandC2& kernel() const { return kernel_; }
    Real spacing() const { return dx_; }
    Real smoothingLength() const { return kernel_.h(); }
    /// The sound speed chosen by parameters().soundSpeed.
    Real soundSpeed() const { return c_; }
    /// The neighbour list at the current positions (valid after the first step): every pair
    /// within the support 2h, and with a skin (SolidParameters::neighbourSkin) some beyond.
    const TeamPairList& neighbours() const { return list_; }
    /// How many times the current-configuration lists have been built (every step without a
    /// skin).
    long long listBuilds() const { return listBuilds_; }
    /// How many steps ran on more than one thread (ThreadPolicy: how often the team won).
    long long teamSteps() const { return teamSteps_; }

    /// How step() chooses its threads. The results are bit-for-bit the same whatever it
    /// chooses; only the speed differs.
    enum class ThreadPolicy {
        /// The default: from 512 particles, the team of omp_get_max_threads() or one thread,
        /// whichever has been stepping faster (both timed, the slower one re-timed now and
        /// then): on cores shared with other jobs a team waits at every barrier for a thread
        /// that is not running, and can be many times slower than one thread.
        Adaptive,
        /// From 512 particles always the team (to measure it); fewer run on one thread.
        Team,
        /// Always one thread.
        One,
    };
    void setThreadPolicy(ThreadPolicy policy) { threadPolicy_ = policy; }
    /// Threads the last step ran on.
    int lastTeamSize() const { return lastTeam_; }

    /// With the reference pairs, the total-Lagrangian form, no artificial stress, hourglass
    /// control or XSPH, and a solid made of plate rectangles that do not touch, the pair sums
    /// run on the plates' lattice (PlateLattice: the same terms in another order, round-off
    /// apart); `on = false` keeps the pair-list sums (to compare the two).
    void setPlateLattice(bool on) { latticeAllowed_ = on; }
    /// Whether the next step's pair sums run on the lattice.
    bool usesPlateLattice() const {
        return latticeAllowed_ && lattice_.active() && !(params_.xsph > 0.0);
    }
    /// The plates' lattice (inactive when the solid is not made of plates or has no reference
    /// pairs).
    const PlateLattice& plateLattice() const { return lattice_; }
    /// Whether, on the lattice, the particles' own updates run inside its loops as well (the
    /// Hooke–Jaumann law; latticeAdvance, latticePrepare).
    bool fusesLatticeUpdates() const {
        return usesPlateLattice() && params_.law == ConstitutiveLaw::HookeJaumann;
    }

    /// Simulated time (sum of the steps taken) and step count.
    Real time() const { return time_; }
    long long steps() const { return steps_; }

    /// Δt_s = C_s h_s / c (Z19 (20)), c the chosen sound speed.
    Real stableTimeStep() const { return params_.dtFactor * kernel_.h() / c_; }

    /// Advance by dt. `externalForce`: empty, or one force per particle [N; N/m in 2-D] added to
    /// the momentum equation as F/m (held constant over the step). Clamped particles ignore it.
    /// Throws InputError for a bad dt or force size, NumericalError from the watchdog (a NaN
    /// anywhere, or density outside [densityMin, densityMax] ρ0).
    void step(Real dt, std::span<const Vec> externalForce = {});
    /// `count` steps of dt, step k under loads.force(k), with loads' hooks between them: the
    /// same results, bit for bit, as step(dt, force(k)) for k = 0 … count − 1 with
    /// stepped(k) after each, but the steps run in one parallel region, so the threads are
    /// woken once and wait at three barriers per step instead of five synchronisations (a
    /// coupled fluid step's 85 sub-steps of the floe_flexure plate; docs/PERFORMANCE.md). An
    /// adaptive ThreadPolicy splits them into a region per run of one choice. Throws as step()
    /// does, after the step that failed.
    void steps(int count, Real dt, SolidStepLoads& loads);

    /// The state to continue from (between steps).
    SolidSolverState state() const;
    /// Continue from `s`, taken by state() of a solver built from the same case (same
    /// particle count; std::invalid_argument otherwise). The neighbour list the next drift
    /// reads is rebuilt at the current positions, as the last step left it.
    void restore(const SolidSolverState& s);

    /// Σ ½ m v².
    Real kineticEnergy() const;
    /// Strain energy of linear elasticity from the stress, Σ V_i [s:s/(4G) + p²/(2K)] (3-D
    /// deviator s and pressure p; σ_zz included in 2-D).
    Real elasticEnergy() const;
    /// Σ −m g·x (zero without gravity).
    Real gravityPotentialEnergy() const;

  private:
    // The watchdog: a particle is bad if its position, velocity or stress is not finite or
    // its density is outside [densityMin, densityMax] ρ0 (or NaN).
    bool particleOk(std::size_t i) const;
    /// The first particle of [begin, end) that fails particleOk(), or size(): one vectorised
    /// pass, and a second, scalar, only when some particle fails.
    std::size_t firstBad(std::size_t begin, std::size_t end) const;
    /// Fold one thread's first bad index into `shared` (badParticle_ or badKick_; from a
    /// parallel region).
    void reportBad(std::size_t first, std::size_t& shared);
    /// Throw the watchdog's NumericalError naming badParticle_, if it is a particle.
    void throwIfBad() const;

    /// With `rebuild`, the neighbour list at the current positions (grid_ built on them by the
    /// caller: the grid throws for a runaway particle, which must not happen inside a parallel
    /// region); then a^{n+1} into accInternal_. Work-shared: every thread of a parallel region
    /// calls it, or one thread outside any. [mineBegin, mineEnd): the particles this thread's
    /// `omp for schedule(static)` loops over all particles get (the lattice's sums take them).
    /// `slot`: the lattice's velocity slot of the step (PlateLattice::setVelocity).
    void computeAcceleration(bool rebuild, int slot, std::size_t mineBegin, std::size_t mineEnd);
    /// The current-configuration list at `x` (grid_ built on x), and, for Verlet lists, where
    /// it was built. Work-shared, ends without a barrier.
    void buildList(std::span<const Vec> x);
    bool referencePairs() const { return params_.pairs == SolidPairs::Reference; }
    /// The pairs of particle i's viscosity, XSPH and continuity sums (SolidPairs).
    std::span<const Index> pairsOf(std::size_t i) const {
        return referencePairs() ? refList_.of(i) : list_.of(i);
    }
    /// Radius of the current-configuration lists: 2h (1 + neighbourSkin).
    Real listRadius() const { return kernel_.support() * (1.0 + params_.neighbourSkin); }
    /// Fold one thread's largest squared displacement into `shared` (from a parallel region).
    static void foldLargest(Real& shared, Real mine);
    /// MomentumForm::TotalLagrangian, at construction: the reference positions, volumes, pairs
    /// and their weights, the plate lattice when it applies, and each pair's mirror entry.
    void setUpReferenceConfiguration();
    void buildReferenceWeights();
    void buildReferenceMirror();
    /// MomentumForm::TotalLagrangian: m_i times the stress part of a_i, with the hourglass
    /// control when it is on.
    Vec totalLagrangianForce(std::size_t i) const;
    void addHourglassForce(std::size_t i, Vec& f) const;
    /// Per-particle inputs of the momentum sum: σ/ρ², R_i, M_i⁻¹ or F_i and P_i.
    void prepareParticle(std::size_t i);
    /// fusesLatticeUpdates(): prepareParticle for the particles [begin, end) inside the
    /// lattice's loop over F_i: ρ_i = m_i/(V⁰_i J_i) and P_i = J σ F⁻ᵀ = σ cof F, into the
    /// particles and the lattice. Ends without a barrier.
    void latticePrepare(std::size_t begin, std::size_t end);
    /// fusesLatticeUpdates(): advanceParticle for [begin, end) inside the lattice's loop over
    /// Ḟ_i and F_i at mid-step: L = Ḟ F⁻¹, ε̇ and Ω, σ by HookeJaumann::advance2d, and the
    /// position (also into the lattice). Ends without a barrier.
    void latticeAdvance(Real dt, int slot, std::size_t begin, std::size_t end);
    /// accInternal_ for every particle (work-shared), one instantiation per option.
    template <MomentumForm Form, bool Artificial> void accelerationPass();
    /// SolidPairs::Reference with the TL form and no artificial stress: the viscous term of
    /// every reference pair, evaluated once per pair into viscousTerm_ (for both of its
    /// entries). Work-shared; ends with a barrier.
    void viscousPairPass();
    /// Whether the momentum sum reads its viscous terms from viscousPairPass().
    bool viscousByPairs() const {
        return referencePairs() && params_.momentumForm == MomentumForm::TotalLagrangian &&
               !(params_.artificialStressEpsilon > 0.0);
    }
    /// Monaghan (1992) Π_ij of an approaching pair (vr = v_ij·r_ij < 0), NUMERICS §2:
    /// (−α c μ + β μ²)/ρ̄_ij, μ = h vr / (r² + 0.01 h²).
    Real viscousPi(Real vr, Real r2, Real rhoBar) const {
        const Real h = kernel_.h();
        const Real mu = h * vr / (r2 + 0.01 * h * h);
        return (-params_.alpha * c_ * mu + params_.beta * mu * mu) / rhoBar;
    }
    /// The lattice's fields that steps do not write (positions, v^{n+½}, masses, V⁰) from the
    /// particles, before a first evaluation.
    void syncLattice();
    /// The momentum-equation acceleration of particle i without gravity and F/m.
    template <MomentumForm Form, bool Artificial> Vec internalAcceleration(std::size_t i) const;
    void kickParticle(std::size_t i, Real halfDt, std::span<const Vec> externalForce);
    /// fusesLatticeUpdates(): kickParticle for [begin, end), vectorised; `First`: with the rest
    /// of the step's first loop, returning whether all are plainVelocityAndVolume().
    template <bool First>
    bool latticeKick(Real halfDt, std::span<const Vec> externalForce, int slot, std::size_t begin,
                     std::size_t end);
    /// Velocity gradient, continuity sum and XSPH velocity of particle i at the mid-step state.
    template <bool Xsph> void driftRates(std::size_t i);
    /// Stress, density and position update of particle i from its drift rates (with
    /// `latticeRates`, L = Ḟ F⁻¹ from the lattice's sums first).
    void advanceParticle(std::size_t i, Real dt, bool latticeRates = false);
    /// Every velocity component finite, below 1e100 in magnitude and not −0, and the volume
    /// below 1e100: the drift may then skip the XSPH sum when ε̄ = 0 (see step()).
    static bool plainVelocityAndVolume(const Vec& v, Real volume);
    /// A thread's particles in steps()'s region, and whether the last closing kick found one
    /// of them bad.
    struct StepChunk {
        std::size_t begin, end;
        bool failed;
    };
    /// What the threads of steps()'s region share besides the solver: the largest squared
    /// displacements folded in a step (two slots, by the step's parity, so that the master
    /// resets the next step's while this step's is read), and the step timing (master only).
    struct RegionShared {
        Real movedMid2[2] = {0.0, 0.0};
        Real movedEnd2[2] = {0.0, 0.0};
        double stamp = 0.0; ///< wall time at the last step's end
        int untimed = -1;   ///< the step not to time (the first ever), or −1
        int team = 1;
        long long slotBase = 0; ///< step k's velocity slot is (slotBase + k) mod 2
    };
    /// One step of steps() inside its region, called by every thread; false on every thread
    /// alike when the watchdog or the grid stopped it. Its four phases follow.
    bool stepInRegion(int k, Real dt, SolidStepLoads& loads, StepChunk& mine, RegionShared& shared);
    /// What step k of a region fixes before its loops, the same on every thread.
    struct RegionStep {
        int k = 0;
        Real dt = 0.0, halfDt = 0.0;
        std::span<const Vec> externalForce; ///< the loads' force of step k
        int slot = 0;                       ///< the lattice's velocity slot of step k
        bool verlet = false;                ///< Verlet lists (rebuilt on displacement)
        Real moveLimit2 = 0.0;              ///< the squared displacement that rebuilds them
        Real* movedMid2 = nullptr;          ///< this step's folded displacements (RegionShared)
        Real* movedEnd2 = nullptr;
        bool rebuild = false; ///< the lists are rebuilt at the step's end (set by endOfStep)
    };
    RegionStep regionStep(int k, Real dt, SolidStepLoads& loads, RegionShared& shared) const;
    /// 1. The opening kick of this thread's particles, the mid-step positions and volumes, then a
    /// barrier; false when the last step's closing kick failed somewhere. Rebuilds a Verlet
    /// list that the mid-step positions outgrew.
    bool openingKick(const RegionStep& s, const StepChunk& mine);
    /// 2. The drift: the rates at mid-step and the update to the step's end, checked; a barrier.
    void drift(const RegionStep& s, const StepChunk& mine);
    /// 3. The hooks and the master's bookkeeping of a finished step, and the grid for a list
    /// rebuild; false when the step failed.
    bool endOfStep(RegionStep& s, SolidStepLoads& loads, const StepChunk& mine,
                   RegionShared& shared);
    /// 4. a^{n+1} and the closing kick, checked (a barrier off the fused lattice path only).
    void closingKick(const RegionStep& s, StepChunk& mine);
    /// How many of `remaining` steps may run in one region on the team chooseTeam() chose.
    int runLength(int remaining) const;
    /// Threads for the next step under threadPolicy_ (1 below the parallel threshold).
    int chooseTeam();
    /// ThreadPolicy::Adaptive: note how long a step on `team` threads took.
    void timeStep(int team, double seconds);

    SolidParticles p_;
    ElasticMaterial material_;
    SolidParameters params_;
    Real dx_;
    WendlandC2 kernel_;
    Real c_;
    HookeJaumann hooke_;
    SaintVenantKirchhoff kirchhoff_;
    ArtificialStress artStress_;
    SfdiGradient sfdi_;

    CellGrid grid_;
    TeamPairList list_;
    /// Verlet lists (neighbourSkin > 0): the positions list_ was built at.
    Field<Vec> listPosition_;
    long long listBuilds_ = 0;
    long long teamSteps_ = 0;
    bool ratesValid_ = false;
    Real time_ = 0.0;
    long long steps_ = 0;
    std::size_t badParticle_ = 0; ///< first particle failing the check, or size()
    /// The same for the closing kick's check, read one barrier later than badParticle_
    /// (steps(): the next step's drift reports to badParticle_ meanwhile).
    std::size_t badKick_ = 0;
    ThreadPolicy threadPolicy_ = ThreadPolicy::Adaptive;
    int lastTeam_ = 1;
    /// Adaptive: smoothed wall seconds per step on one thread [0] and on the team [1] (< 0:
    /// not timed yet); the option in use; the step at which the other is probed again, and the
    /// interval to the next such probe (doubled while the probes lose); the probe under way
    /// (steps left of its block, the option, the seconds summed over its counted steps).
    static constexpr int kProbeBlock = 8;
    double secondsPerStep_[2] = {-1.0, -1.0};
    int inUse_ = 1;
    long long nextProbe_ = 64;
    long long probeInterval_ = 64;
    int probeLeft_ = 0;
    int probed_ = 1;
    double probeSeconds_ = 0.0;
    std::exception_ptr gridError_; ///< thrown by the grid inside the step's parallel region
    bool plainState_ = true;       ///< every particle plainVelocityAndVolume() after the kick

    // Work buffers, sized once: no allocation per step.
    Field<Vec> accInternal_;    ///< momentum-equation acceleration without gravity and F/m
    Field<Mat> stressOverRho2_; ///< σ_i/ρ_i² (Z19 form only)
    Field<Mat> artificial_;     ///< R_i
    Field<Vec> midPosition_;    ///< x^n + ½Δt v^{n+½}
    Field<Real> volume_;        ///< m_i/ρ_i at the start of the drift
    Field<Vec> laggedVelocity_; ///< the velocities a^{n+1} is evaluated with (v^{n+½})
    Field<Vec> xsphVelocity_;   ///< ε̄ Σ V_j (v_j − v_i) W_ij
    Field<Real> continuity_;    ///< c_i = Σ V_j v_ij·∇_i W_ij
    Field<Mat> gradient_;       ///< L_i
    Field<Mat> momentInverse_;  ///< M_i⁻¹ (SfdiAdjoint), M⁰_i⁻¹ (TotalLagrangian)

    // MomentumForm::TotalLagrangian: the reference configuration, fixed at construction, and
    // what follows from it alone (computed once instead of every step).
    Field<Vec> refPosition_;      ///< X_i
    Field<Real> refVolume_;       ///< V⁰_i
    NeighbourList refList_;       ///< neighbours of X_i within the kernel support
    Field<Vec> refWeight_;        ///< g⁰_ij for the k-th pair (i, j) of refList_
    Field<Vec> refWeightBack_;    ///< g⁰_ji for the same pair
    Field<Vec> refSeparation_;    ///< X_j − X_i (hourglass control only)
    Field<Real> hourglassWeight_; ///< V⁰_i V⁰_j W(|X_ij|) E/|X_ij|² (hourglass control only)
    Field<Mat> stressPK1_;        ///< P_i = J_i σ_i F_i⁻ᵀ at the current positions
    Field<Mat> deformation_;      ///< F_i at the current positions (TotalLagrangian)
    /// viscousByPairs(): for the k-th entry (i, j) of refList_, the entry of (j, i), and the
    /// viscous term −Π_ij ∇_i W_ij of the pair (zero when it does not approach).
    Field<Index> refMirror_;
    Field<Vec> viscousTerm_;
    /// usesPlateLattice(): the pair sums by lattice slot, and F at the mid-step positions.
    PlateLattice lattice_;
    bool latticeAllowed_ = true;
    Field<Mat> midDeformation_;
    /// F_i at positions x from the reference weights.
    Mat deformationGradient(std::size_t i, std::span<const Vec> x) const;
    Vec referenceWeightVector(std::size_t i, Index j) const; ///< g⁰_ij
};

} // namespace floe
