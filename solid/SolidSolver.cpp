#include "solid/SolidSolver.hpp"

#include "core/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace floe {

namespace {
// Below this many particles a step runs on one thread. A step waits at three barriers on the
// lattice (more off it, and the fork and join of its region when it runs alone); a barrier costs
// about a microsecond while the threads spin, but tens when they sleep (OMP_WAIT_POLICY=PASSIVE, or
// cores shared with other jobs), against roughly 0.4 µs of work per particle and step on one
// thread: below about 500 particles a second thread cannot win back what its barriers cost.
constexpr std::size_t kParallelMin = 512;

Real chooseSoundSpeed(const ElasticMaterial& m, SoundSpeed choice) {
    return choice == SoundSpeed::PWave ? m.pWaveSpeed() : m.bulkSoundSpeed();
}
Real checkedSpacing(Real dx) {
    if (!(dx > 0.0) || !std::isfinite(dx))
        throw InputError("solid solver: particle spacing dx = " + std::to_string(dx) +
                         " m; it must be positive");
    return dx;
}
} // namespace

SolidSolver::SolidSolver(SolidParticles particles, const ElasticMaterial& material, Real spacing,
                         const SolidParameters& parameters)
    : p_(std::move(particles)), material_(material), params_((parameters.validate(), parameters)),
      dx_(checkedSpacing(spacing)), kernel_(params_.kappa * dx_),
      c_(chooseSoundSpeed(material_, params_.soundSpeed)), hooke_(material_), kirchhoff_(material_),
      artStress_(params_.artificialStressEpsilon, params_.artificialStressExponent,
                 kernel_.W(dx_)) {
    p_.checkConsistent();
    const std::size_t n = p_.size();
    if (n == 0) throw InputError("solid solver: no solid particles");
    for (std::size_t i = 0; i < n; ++i) {
        if (!(p_.mass[i] > 0.0) || !(p_.density[i] > 0.0))
            throw InputError("solid solver: particle " + std::to_string(i) +
                             " has non-positive mass or density");
        if (p_.clamped[i]) p_.velocity[i].setZero();
    }
    accInternal_.assign(n, Vec::Zero());
    stressOverRho2_.assign(n, Mat::Zero());
    artificial_.assign(n, Mat::Zero());
    midPosition_.assign(n, Vec::Zero());
    volume_.assign(n, 0.0);
    laggedVelocity_.assign(n, Vec::Zero());
    xsphVelocity_.assign(n, Vec::Zero());
    continuity_.assign(n, 0.0);
    gradient_.assign(n, Mat::Zero());
    if (params_.neighbourSkin > 0.0) listPosition_.assign(n, Vec::Zero());
    if (params_.momentumForm == MomentumForm::SfdiAdjoint) momentInverse_.assign(n, Mat::Zero());
    if (params_.momentumForm == MomentumForm::TotalLagrangian) setUpReferenceConfiguration();
}

void SolidSolver::setUpReferenceConfiguration() {
    const std::size_t n = p_.size();
    refPosition_ = p_.position;
    refVolume_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        refVolume_[i] = p_.volume(i);
    CellGrid grid;
    grid.build(refPosition_, kernel_.support());
    refList_.buildSelf(refPosition_, grid, kernel_.support());
    momentInverse_.assign(n, Mat::Zero());
    for (std::size_t i = 0; i < n; ++i)
        sfdi_.invert(SfdiGradient::momentMatrix(i, refPosition_, refList_.of(i), kernel_),
                     momentInverse_[i]);
    buildReferenceWeights();
    stressPK1_.assign(n, Mat::Zero());
    deformation_.assign(n, Mat::Identity());
    // The lattice path computes the viscosity per side, which gives the pair-list pass's
    // terms (Π_ij = Π_ji, ∇_j W_ji = −∇_i W_ij), and has no hourglass term.
    const bool hourglass = params_.hourglassStiffness > 0.0;
    if (viscousByPairs() && !hourglass &&
        lattice_.build(refPosition_, refList_, refWeight_, refWeightBack_, dx_)) {
        midDeformation_.assign(n, Mat::Identity());
        syncLattice();
    }
    if (viscousByPairs()) buildReferenceMirror();
}

void SolidSolver::buildReferenceWeights() {
    // g⁰_ij and g⁰_ji of every reference pair, in the list's order: they depend on the
    // reference configuration alone, and the step reads them five times per pair.
    const std::size_t n = p_.size(), pairs = refList_.pairCount();
    refWeight_.resize(pairs);
    refWeightBack_.resize(pairs);
    const bool hourglass = params_.hourglassStiffness > 0.0;
    if (hourglass) {
        refSeparation_.resize(pairs);
        hourglassWeight_.assign(pairs, 0.0);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const auto ref = refList_.of(i);
        const std::size_t k0 = refList_.offsets()[i];
        for (std::size_t k = 0; k < ref.size(); ++k) {
            const Index j = ref[k];
            const std::size_t js = static_cast<std::size_t>(j);
            refWeight_[k0 + k] = referenceWeightVector(i, j);
            refWeightBack_[k0 + k] = referenceWeightVector(js, static_cast<Index>(i));
            if (!hourglass) continue;
            const Vec X = refPosition_[js] - refPosition_[i];
            refSeparation_[k0 + k] = X;
            const Real R2 = X.squaredNorm();
            if (R2 > 0.0)
                hourglassWeight_[k0 + k] = refVolume_[i] * refVolume_[js] *
                                           kernel_.W(std::sqrt(R2)) * material_.youngsModulus() /
                                           R2;
        }
    }
}

void SolidSolver::buildReferenceMirror() {
    // The entry of (j, i) for each entry (i, j): the list holds both, the distance test being
    // symmetric (viscousPairPass writes a pair's term to both).
    const std::size_t n = p_.size();
    refMirror_.resize(refList_.pairCount());
    viscousTerm_.assign(refList_.pairCount(), Vec::Zero());
    for (std::size_t i = 0; i < n; ++i) {
        const auto ref = refList_.of(i);
        const std::size_t k0 = refList_.offsets()[i];
        for (std::size_t k = 0; k < ref.size(); ++k) {
            const std::size_t js = static_cast<std::size_t>(ref[k]);
            const auto back = refList_.of(js);
            const auto at = std::find(back.begin(), back.end(), static_cast<Index>(i));
            if (at == back.end())
                throw std::logic_error("SolidSolver: the reference list is not symmetric");
            refMirror_[k0 + k] = static_cast<Index>(refList_.offsets()[js] +
                                                    static_cast<std::size_t>(at - back.begin()));
        }
    }
}

Vec SolidSolver::referenceWeightVector(std::size_t i, Index j) const {
    // g⁰_ij = w(|X_ji|) M⁰_i⁻¹ X_ji with the SFDI weight w = W/r² (SfdiGradient).
    const Vec Xji = refPosition_[static_cast<std::size_t>(j)] - refPosition_[i];
    const Real r2 = Xji.squaredNorm();
    if (!(r2 > 0.0)) return Vec::Zero();
    return (kernel_.W(std::sqrt(r2)) / r2) * (momentInverse_[i] * Xji);
}

Mat SolidSolver::deformationGradient(std::size_t i, std::span<const Vec> x) const {
    // F_i = Σ_j (x_j − x_i) ⊗ g⁰_ij: the SFDI fit of x(X), exact (F = I at t = 0) for affine maps.
    const auto ref = refList_.of(i);
    const std::size_t k0 = refList_.offsets()[i];
    Mat F = Mat::Zero();
    for (std::size_t k = 0; k < ref.size(); ++k)
        F.noalias() +=
            (x[static_cast<std::size_t>(ref[k])] - x[i]) * refWeight_[k0 + k].transpose();
    return F;
}

bool SolidSolver::plainVelocityAndVolume(const Vec& v, Real volume) {
    // Far from overflow: |V_j W_ij (v_j − v_i)| stays below about 1e225 for any kernel with
    // h > 1e-10 m, so no sum of such terms overflows.
    constexpr Real big = 1.0e100;
    for (int d = 0; d < kDim; ++d)
        if (!(std::abs(v[d]) < big) || (v[d] == 0.0 && std::signbit(v[d]))) return false;
    return volume < big;
}

int SolidSolver::chooseTeam() {
    const int team = omp_get_max_threads();
    if (p_.size() < kParallelMin || team == 1 || threadPolicy_ == ThreadPolicy::One) return 1;
    if (threadPolicy_ == ThreadPolicy::Team) return team;
    // Adaptive: the option in use until the next probe, then a block of kProbeBlock steps on
    // the other one. Unknown figures are probed first (the team, then one thread).
    if (probeLeft_ == 0) {
        if (secondsPerStep_[1] < 0.0)
            probed_ = 1;
        else if (secondsPerStep_[0] < 0.0)
            probed_ = 0;
        else if (steps_ >= nextProbe_)
            probed_ = 1 - inUse_;
        else
            return inUse_ == 1 ? team : 1;
        probeLeft_ = kProbeBlock;
        probeSeconds_ = 0.0;
    }
    return probed_ == 1 ? team : 1;
}

void SolidSolver::timeStep(int team, double seconds) {
    if (threadPolicy_ != ThreadPolicy::Adaptive || p_.size() < kParallelMin) return;
    const int option = team > 1 ? 1 : 0;
    if (probeLeft_ == 0) { // a step of the option in use: smooth its figure
        double& s = secondsPerStep_[option];
        s = 0.75 * s + 0.25 * seconds;
        return;
    }
    // A probe's first step pays for the switch (threads waking, caches refilling) and is not
    // counted; the block's other steps give the option's figure. Timing single steps had made
    // a quiet two-core team lose most probes (it ran 28 % of the gate plate's steps at 1 088
    // particles although it was 1.5x faster: docs/PERFORMANCE.md).
    if (probeLeft_ < kProbeBlock) probeSeconds_ += seconds;
    if (--probeLeft_ > 0) return;
    secondsPerStep_[option] = probeSeconds_ / static_cast<double>(kProbeBlock - 1);
    const double other = secondsPerStep_[1 - option];
    const bool probeWon = other < 0.0 || secondsPerStep_[option] < other;
    if (probeWon) inUse_ = option;
    // A probe that loses waits twice as long for the next one (up to 8192 steps, so that a
    // team that is far slower costs little); one that wins starts the count afresh.
    probeInterval_ = probeWon ? 64 : std::min<long long>(2 * probeInterval_, 8192);
    nextProbe_ = steps_ + probeInterval_;
}

void SolidSolver::prepareParticle(std::size_t i) {
    const bool totalLagrangian = params_.momentumForm == MomentumForm::TotalLagrangian;
    const bool lattice = usesPlateLattice(); // F_i is then in deformation_ (computeAcceleration)
    Mat F;
    if (totalLagrangian) F = lattice ? deformation_[i] : deformationGradient(i, p_.position);
    if (params_.law == ConstitutiveLaw::SaintVenantKirchhoff) {
        // Hyper-elastic: σ is a function of the current F, set here before anything reads it
        // (advanceParticle then leaves it alone).
        const KirchhoffStress s = kirchhoff_.cauchy(F);
        p_.stress[i] = s.cauchy;
        p_.stressZZ[i] = s.zz;
    }
    // SolidPairs::Reference: mass conservation in the reference configuration, ρ = m / (V⁰ J).
    if (referencePairs()) p_.density[i] = p_.mass[i] / (refVolume_[i] * F.determinant());
    const Real rho = p_.density[i];
    if (params_.momentumForm == MomentumForm::Z19) stressOverRho2_[i] = p_.stress[i] / (rho * rho);
    if (params_.artificialStressEpsilon > 0.0)
        artificial_[i] = artStress_.tensor(p_.stress[i], rho);
    if (params_.momentumForm == MomentumForm::SfdiAdjoint)
        sfdi_.invert(SfdiGradient::momentMatrix(i, p_.position, list_.of(i), kernel_),
                     momentInverse_[i]);
    if (totalLagrangian) {
        // First Piola–Kirchhoff stress P = J σ F⁻ᵀ (in-plane; plane strain F_zz = 1; plane
        // stress takes F_zz = 1 too, the small-strain reading of HookeJaumann.hpp). With
        // Saint Venant–Kirchhoff this is F S to round-off.
        deformation_[i] = F;
        stressPK1_[i] = F.determinant() * p_.stress[i] * F.inverse().transpose();
    }
    if (lattice) {
        lattice_.setDensity(i, p_.density[i]);
        lattice_.setStress(i, stressPK1_[i]);
    }
}

template <MomentumForm Form, bool Artificial>
Vec SolidSolver::internalAcceleration(std::size_t i) const {
    // Form and Artificial are template parameters so that each combination compiles to its own
    // loop, with the pair tensor T in registers (a run-time choice of its initial value kept it
    // in memory, and the scalar writes to its diagonal then stalled the vector reads of it).
    constexpr bool useArtificial = Artificial;
    constexpr bool adjoint = Form == MomentumForm::SfdiAdjoint;
    constexpr bool totalLagrangian = Form == MomentumForm::TotalLagrangian;
    // With the SFDI-adjoint and TL forms T starts at zero, so a pair that is not approaching
    // adds zero to a when there is no artificial stress, and TL skips it: the sum is the same,
    // because an accumulator that starts at +0 is never −0, and x + (±0) = x for such an x.
    constexpr bool skipSeparating = totalLagrangian && !useArtificial;
    const Mat identity = Mat::Identity();
    // Momentum Z19 (17) / NUMERICS §3, over the full (both-directions) list, so each i is
    // written by one thread only:
    //   dv_i/dt = Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j² − Π_ij I + f_ij^n (R_i + R_j)) ∇_i W_ij.
    const Vec xi = p_.position[i];
    const Vec vi = laggedVelocity_[i];
    const Real rhoi = p_.density[i];
    Vec a = Vec::Zero();
    if constexpr (skipSeparating) {
        if (viscousByPairs()) {
            // The viscous terms of viscousPairPass(), in the list's order; a pair that does not
            // approach holds ±0, which leaves a (never −0: it starts at +0) unchanged, as the
            // skipped pair did.
            const auto ref = refList_.of(i);
            const std::size_t k0 = refList_.offsets()[i];
            for (std::size_t k = 0; k < ref.size(); ++k)
                a.noalias() += p_.mass[ref[k]] * viscousTerm_[k0 + k];
        }
    }
    for (Index j : (skipSeparating && viscousByPairs()) ? std::span<const Index>() : pairsOf(i)) {
        const Vec rij = xi - p_.position[j];
        // Monaghan (1992) viscosity on approaching pairs only (NUMERICS §2).
        const Real vr = (vi - laggedVelocity_[j]).dot(rij);
        if (skipSeparating && !(vr < 0.0)) continue;
        const Real r2 = rij.squaredNorm();
        const Real r = std::sqrt(r2);
        const Vec gradW = kernel_.gradW(rij, r);
        Mat T;
        if constexpr (Form == MomentumForm::Z19)
            T = stressOverRho2_[i] + stressOverRho2_[j];
        else
            T.setZero();
        if (vr < 0.0) {
            const Real Pi = viscousPi(vr, r2, 0.5 * (rhoi + p_.density[j]));
            // T.diagonal() −= Π as one whole-matrix operation: Π ≥ +0 is finite, so Π I is
            // +0 off the diagonal and x − (+0) = x there. Element writes to the diagonal made
            // the vector reads of T below wait for the stores.
            T.noalias() -= Pi * identity;
        }
        if constexpr (useArtificial)
            T += artStress_.pairFactor(kernel_.W(r)) * (artificial_[i] + artificial_[j]);
        a.noalias() += p_.mass[j] * (T * gradW);
        if (adjoint && r2 > 0.0) {
            // g_ij = w M_i⁻¹ r_ji and g_ji = w M_j⁻¹ r_ij, w = W_ij/r² (SfdiGradient).
            const Real w = kernel_.W(r) / r2;
            const Vec gij = -w * (momentInverse_[i] * rij);
            const Vec gji = w * (momentInverse_[j] * rij);
            a.noalias() +=
                (p_.volume(i) * (p_.stress[i] * gij) - p_.volume(j) * (p_.stress[j] * gji)) /
                p_.mass[i];
        }
    }
    if constexpr (totalLagrangian) a.noalias() += totalLagrangianForce(i) / p_.mass[i];
    return a;
}

Vec SolidSolver::totalLagrangianForce(std::size_t i) const {
    // m_i a_i = Σ_j (V⁰_i P_i g⁰_ij − V⁰_j P_j g⁰_ji) over the reference neighbours
    // (MomentumForm::TotalLagrangian): −∂/∂x_i of Σ_k V⁰_k P_k : F_k.
    const auto ref = refList_.of(i);
    const std::size_t k0 = refList_.offsets()[i];
    Vec f = Vec::Zero();
    for (std::size_t k = 0; k < ref.size(); ++k) {
        const std::size_t js = static_cast<std::size_t>(ref[k]);
        f.noalias() += refVolume_[i] * (stressPK1_[i] * refWeight_[k0 + k]) -
                       refVolume_[js] * (stressPK1_[js] * refWeightBack_[k0 + k]);
    }
    if (params_.hourglassStiffness > 0.0) addHourglassForce(i, f);
    return f;
}

void SolidSolver::addHourglassForce(std::size_t i, Vec& f) const {
    // Ganzenmüller (2015): δ^i_ij = (F_i X_ij − x_ij)·x_ij/|x_ij|, X_ij = X_j − X_i,
    // f_i = −½ γ Σ_j V⁰_i V⁰_j W(|X_ij|) E/|X_ij|² (δ^i_ij + δ^j_ji) x_ij/|x_ij|, added to f
    // term by term (the order of the sum the stress terms began).
    const Real gammaHG = params_.hourglassStiffness;
    const auto ref = refList_.of(i);
    const std::size_t k0 = refList_.offsets()[i];
    for (std::size_t k = 0; k < ref.size(); ++k) {
        const std::size_t js = static_cast<std::size_t>(ref[k]);
        const Vec& X = refSeparation_[k0 + k];
        const Vec x = p_.position[js] - p_.position[i];
        const Real R2 = X.squaredNorm(), r = x.norm();
        if (!(R2 > 0.0) || !(r > 0.0)) continue;
        const Vec e = x / r;
        const Real di = (deformation_[i] * X - x).dot(e);
        const Real dj = (deformation_[js] * X - x).dot(e); // F_j X_ji − x_ji = −(…)
        const Real c = hourglassWeight_[k0 + k];
        f.noalias() += (0.5 * gammaHG * c * (di + dj)) * (-e);
    }
}

SolidSolverState SolidSolver::state() const {
    return SolidSolverState{p_, accInternal_, time_, steps_, ratesValid_};
}

void SolidSolver::restore(const SolidSolverState& s) {
    const std::size_t n = p_.size();
    if (s.particles.size() != n || s.internalAcceleration.size() != n)
        throw std::invalid_argument("SolidSolver::restore: the state is of another case");
    p_ = s.particles;
    accInternal_ = s.internalAcceleration;
    time_ = s.time;
    steps_ = s.steps;
    ratesValid_ = s.ratesValid;
    syncLattice();
    if (!ratesValid_ || referencePairs()) return;
    // The same grid and lists the last step built at these positions (one thread builds the
    // same lists as a team).
    list_.prepare(1, n);
    grid_.build(p_.position, listRadius());
    buildList(p_.position);
}

void SolidSolver::buildList(std::span<const Vec> x) {
    const bool verlet = params_.neighbourSkin > 0.0;
#pragma omp master
    ++listBuilds_;
    list_.buildSelf(x, grid_, listRadius(), verlet);
    if (!verlet) return;
    // Each thread notes its own particles' positions (the loops that read them give it the
    // same particles).
    const std::size_t n = p_.size();
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i)
        listPosition_[i] = x[i];
}

void SolidSolver::foldLargest(Real& shared, Real mine) {
#pragma omp critical(floe_solid_moved)
    shared = std::max(shared, mine);
}

void SolidSolver::computeAcceleration(bool rebuild, int slot, std::size_t mineBegin,
                                      std::size_t mineEnd) {
    // Updated Lagrangian: neighbours are those of the current configuration, rebuilt every step
    // (or, with a skin, when a particle has moved half of it). Each thread builds the lists of
    // its own particles, which are all it reads until the barrier after the next loop.
    if (rebuild) buildList(p_.position);
    const std::size_t n = p_.size();
    const bool lattice = usesPlateLattice();
    if (fusesLatticeUpdates()) {
        latticePrepare(mineBegin, mineEnd);
        // the momentum sum reads the neighbours' ρ and P
#pragma omp barrier
        lattice_.momentum(kernel_, LatticeViscosity{params_.alpha, params_.beta, c_}, accInternal_,
                          slot, mineBegin, mineEnd);
        return;
    }
    // The lattice's sums write F and a of this thread's particles only, which the loops after
    // them read: no barrier after either (the prepare loop's is the one the momentum needs).
    if (lattice) lattice_.deformation(deformation_, mineBegin, mineEnd);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        prepareParticle(i);
    if (lattice) {
        lattice_.momentum(kernel_, LatticeViscosity{params_.alpha, params_.beta, c_}, accInternal_,
                          slot, mineBegin, mineEnd);
        return;
    }
    if (viscousByPairs()) viscousPairPass();
    const bool art = params_.artificialStressEpsilon > 0.0;
    switch (params_.momentumForm) {
    case MomentumForm::Z19:
        art ? accelerationPass<MomentumForm::Z19, true>()
            : accelerationPass<MomentumForm::Z19, false>();
        break;
    case MomentumForm::SfdiAdjoint:
        art ? accelerationPass<MomentumForm::SfdiAdjoint, true>()
            : accelerationPass<MomentumForm::SfdiAdjoint, false>();
        break;
    case MomentumForm::TotalLagrangian:
        art ? accelerationPass<MomentumForm::TotalLagrangian, true>()
            : accelerationPass<MomentumForm::TotalLagrangian, false>();
        break;
    }
}

void SolidSolver::viscousPairPass() {
    // Each pair once, from its lower index: Π_ij = Π_ji and ∇_j W_ji = −∇_i W_ij to the bit
    // (the same operands, negated), so the entry (j, i) gets the negated term, and the momentum
    // sum adds m_j × term in the list's order. That saves half of the pairs' two divisions and
    // square root (the solid step 9–14 % faster, docs/PERFORMANCE.md). It is not bit for bit
    // the per-side sum: the compiled per-side loop rounded m_j (T ∇W) otherwise (neither
    // m_j × term nor its FMA reproduces it), so the last bits differ.
    const std::size_t n = p_.size();
    const Mat identity = Mat::Identity();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        const auto ref = refList_.of(i);
        const std::size_t k0 = refList_.offsets()[i];
        const Vec xi = p_.position[i];
        const Vec vi = laggedVelocity_[i];
        const Real rhoi = p_.density[i];
        for (std::size_t k = 0; k < ref.size(); ++k) {
            const Index j = ref[k];
            if (static_cast<std::size_t>(j) < i) continue;
            const Vec rij = xi - p_.position[j];
            const Real vr = (vi - laggedVelocity_[j]).dot(rij);
            Vec term = Vec::Zero();
            if (vr < 0.0) { // Monaghan (1992) viscosity on approaching pairs only (NUMERICS §2)
                const Real r2 = rij.squaredNorm();
                const Real r = std::sqrt(r2);
                const Vec gradW = kernel_.gradW(rij, r);
                const Real Pi = viscousPi(vr, r2, 0.5 * (rhoi + p_.density[j]));
                Mat T = Mat::Zero();
                T.noalias() -= Pi * identity; // as internalAcceleration forms it
                term = T * gradW;
            }
            viscousTerm_[k0 + k] = term;
            viscousTerm_[static_cast<std::size_t>(refMirror_[k0 + k])] = -term;
        }
    }
}

template <MomentumForm Form, bool Artificial> void SolidSolver::accelerationPass() {
    const std::size_t n = p_.size();
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i)
        accInternal_[i] = internalAcceleration<Form, Artificial>(i);
}

void SolidSolver::kickParticle(std::size_t i, Real halfDt, std::span<const Vec> externalForce) {
    if (p_.clamped[i]) {
        // Prescribed motion: zero velocity, hence zero acceleration.
        p_.velocity[i].setZero();
        p_.acceleration[i].setZero();
        return;
    }
    Vec a = accInternal_[i] + params_.gravity;
    if (!externalForce.empty()) a += externalForce[i] / p_.mass[i];
    p_.acceleration[i] = a;
    p_.velocity[i] += halfDt * a;
}

template <bool Xsph> void SolidSolver::driftRates(std::size_t i) {
    const std::span<const Vec> x = midPosition_;
    const std::span<const Vec> v = p_.velocity;
    const VelocityGradient gradientChoice = params_.velocityGradient;
    const auto nb = pairsOf(i);
    // Continuity (Z19 (1)): Dρ_i/Dt = ρ_i Σ_j V_j v_ij·∇_i W_ij = ρ_i c_i;
    // XSPH (Z19 (18)): ε̄ Σ_j V_j (v_j − v_i) W_ij;
    // kernel velocity gradient B_i = Σ_j V_j (v_j − v_i) ⊗ ∇_i W_ij and its renormalisation
    // A_i = Σ_j V_j (r_j − r_i) ⊗ ∇_i W_ij (Randles & Libersky 1996), for the options.
    // Unlike the momentum sum this loop is not compiled once per option: without the B and A
    // code the compiler fuses the products of the sums above into FMAs differently, and c and
    // the XSPH velocity then differ in the last bit from the previous code's.
    const Vec xi = x[i];
    const Vec vi = v[i];
    Real c = 0.0;
    Vec dv = Vec::Zero();
    Mat B = Mat::Zero(), A = Mat::Zero();
    // With the reference pairs the density comes from J (prepareParticle): the loop is needed
    // for XSPH only.
    const bool pairLoop = !referencePairs() || Xsph;
    for (Index j : pairLoop ? nb : std::span<const Index>()) {
        const Vec rij = xi - x[j];
        const Real r = rij.norm();
        const Real Vj = volume_[j];
        const Vec vij = vi - v[j];
        const Vec gradW = kernel_.gradW(rij, r);
        c += Vj * vij.dot(gradW);
        if constexpr (Xsph) dv.noalias() -= (Vj * kernel_.W(r)) * vij;
        if (gradientChoice != VelocityGradient::Sfdi) {
            B.noalias() -= Vj * vij * gradW.transpose();
            A.noalias() -= Vj * rij * gradW.transpose();
        }
    }
    continuity_[i] = c;
    xsphVelocity_[i] = params_.xsph * dv;
    if (params_.momentumForm == MomentumForm::TotalLagrangian) {
        // L = Ḟ F⁻¹ with F, Ḟ from the reference weights at the mid-step positions (two sums
        // in one pass, each in its own order).
        const auto ref = refList_.of(i);
        const std::size_t k0 = refList_.offsets()[i];
        Mat Fdot = Mat::Zero(), F = Mat::Zero();
        for (std::size_t k = 0; k < ref.size(); ++k) {
            const std::size_t js = static_cast<std::size_t>(ref[k]);
            const Vec& g = refWeight_[k0 + k];
            Fdot.noalias() += (v[js] - vi) * g.transpose();
            F.noalias() += (x[js] - x[i]) * g.transpose();
        }
        gradient_[i] = Fdot * F.inverse();
        return;
    }
    switch (gradientChoice) {
    case VelocityGradient::Sfdi:
        // SFDI gradient (Z19 (19), NUMERICS §3) at the mid-step configuration.
        gradient_[i] = sfdi_.gradient(i, x, v, nb, kernel_);
        break;
    case VelocityGradient::Kernel:
        gradient_[i] = B;
        break;
    case VelocityGradient::KernelCorrected: {
        // A_i = −Σ_j V_j r_ij ⊗ r_ij (1/r dW/dr) is symmetric positive semi-definite
        // (∇W ∥ r_ij), ≈ I in the interior; invert it with the pseudo-inverse rule of SFDI
        // (an isolated particle gets L = 0).
        Mat Ainv;
        sfdi_.invert(A, Ainv);
        gradient_[i] = B * Ainv;
        break;
    }
    }
}

void SolidSolver::advanceParticle(std::size_t i, Real dt, bool latticeRates) {
    const Real halfDt = 0.5 * dt;
    if (latticeRates) gradient_[i] = gradient_[i] * midDeformation_[i].inverse(); // Ḟ F⁻¹
    const Mat& L = gradient_[i];
    p_.strainRate[i] = HookeJaumann::strainRate(L);
    p_.spin[i] = HookeJaumann::spin(L);
    if (params_.law == ConstitutiveLaw::HookeJaumann)
        hooke_.advance(p_.stress[i], p_.stressZZ[i], L, dt);
    // Implicit midpoint of Dρ/Dt = ρ c: time-symmetric, second order (with the reference
    // pairs ρ follows J instead, in prepareParticle).
    if (!referencePairs()) {
        const Real q = halfDt * continuity_[i];
        p_.density[i] *= (1.0 + q) / (1.0 - q);
    }
    if (!p_.clamped[i]) p_.position[i] += dt * (p_.velocity[i] + xsphVelocity_[i]);
}

void SolidSolver::step(Real dt, std::span<const Vec> externalForce) {
    HeldForce held(externalForce);
    steps(1, dt, held);
}

int SolidSolver::runLength(int remaining) const {
    // Adaptive: the team chooseTeam() just chose stays until the next probe, and a probe's
    // block is its own run, so that a run's timeStep() calls never change the choice within it.
    const bool adaptive = threadPolicy_ == ThreadPolicy::Adaptive && p_.size() >= kParallelMin &&
                          omp_get_max_threads() > 1;
    if (!adaptive) return remaining;
    const long long left = probeLeft_ > 0 ? probeLeft_ : std::max(1LL, nextProbe_ - steps_);
    return static_cast<int>(std::min<long long>(remaining, left));
}

void SolidSolver::steps(int count, Real dt, SolidStepLoads& loads) {
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw InputError("solid solver: time step dt = " + std::to_string(dt) +
                         " s; it must be positive");
    if (count < 0)
        throw InputError("solid solver: " + std::to_string(count) + " steps; at least 0");
    const std::span<const Vec> first = count > 0 ? loads.force(0) : std::span<const Vec>{};
    if (!first.empty() && first.size() != p_.size())
        throw InputError("solid solver: external force has " + std::to_string(first.size()) +
                         " entries for " + std::to_string(p_.size()) + " particles");
    const std::size_t n = p_.size();
    // The first step ever also makes the first evaluation: not timed (ThreadPolicy).
    bool untimedFirst = !ratesValid_;
    for (int done = 0; done < count;) {
        const int team = chooseTeam();
        const int end = done + runLength(count - done);
        lastTeam_ = team;
        if (team > 1) teamSteps_ += end - done;
        list_.prepare(team, n);
        if (!ratesValid_) {
            for (std::size_t i = 0; i < n; ++i)
                if (p_.clamped[i]) p_.velocity[i].setZero();
            laggedVelocity_.assign(p_.velocity.begin(), p_.velocity.end());
            syncLattice();
            if (!referencePairs()) grid_.build(p_.position, listRadius());
            computeAcceleration(!referencePairs(), 0, 0, n); // on one thread, once (both slots)
            ratesValid_ = true;
        }
        badParticle_ = n;
        badKick_ = n;
        gridError_ = nullptr;
        plainState_ = true;
        RegionShared shared;
        shared.stamp = omp_get_wtime();
        shared.untimed = untimedFirst ? done : -1;
        shared.team = team;
        shared.slotBase = steps_ - done;
#pragma omp parallel num_threads(team)
        {
            // This thread's particles, [mine.begin, mine.end): schedule(static) without a chunk
            // size gives a thread one contiguous chunk, the same in every such loop over n, so
            // the steps' loops run over that chunk (on the lattice, vectorised) as an
            // `omp for` would.
            StepChunk mine{n, 0, false};
#pragma omp for schedule(static) nowait
            for (std::size_t i = 0; i < n; ++i) {
                if (mine.begin == n) mine.begin = i;
                mine.end = i + 1;
            }
            if (mine.begin == n) mine.begin = mine.end = 0; // no particles for this thread
            for (int k = done; k < end; ++k)
                if (!stepInRegion(k, dt, loads, mine, shared)) break;
        }
        untimedFirst = false;
        badParticle_ = std::min(badParticle_, badKick_);
        if (badParticle_ == n && gridError_) std::rethrow_exception(gridError_);
        throwIfBad();
        done = end;
    }
}

bool SolidSolver::stepInRegion(int k, Real dt, SolidStepLoads& loads, StepChunk& mine,
                               RegionShared& shared) {
    // One step inside steps()'s region, on every thread; false (on every thread alike) when the
    // watchdog or the grid stopped the run. Its loops are all schedule(static) over the n
    // particles, so a thread gets the same particles in each; where a loop reads only what its
    // own particles' earlier loops wrote, it follows without a barrier (nowait). From one step
    // to the next nothing waits: the closing kick and the next step's opening kick are both on
    // the thread's own particles, and the shared flags are reset where no thread reads them.
    RegionStep step = regionStep(k, dt, loads, shared);
    if (!openingKick(step, mine)) return false;
    drift(step, mine);
    if (!endOfStep(step, loads, mine, shared)) return false;
    closingKick(step, mine);
    return true;
}

SolidSolver::RegionStep SolidSolver::regionStep(int k, Real dt, SolidStepLoads& loads,
                                                RegionShared& shared) const {
    RegionStep s;
    s.k = k;
    s.dt = dt;
    s.halfDt = 0.5 * dt;
    s.externalForce = loads.force(k);
    // The lattice's velocity slot of this step (PlateLattice::setVelocity): the steps alternate.
    s.slot = static_cast<int>((shared.slotBase + k) & 1);
    // Verlet lists: rebuilt when a particle has moved half the skin from where they were
    // built; two particles then cannot have closed in from beyond the list radius to within
    // the support 2h.
    s.verlet = !referencePairs() && params_.neighbourSkin > 0.0;
    const Real halfSkin = 0.5 * params_.neighbourSkin * kernel_.support();
    s.moveLimit2 = halfSkin * halfSkin;
    // the largest squared displacement from where the lists were built of the mid-step and of
    // the end-of-step positions, folded by all threads: this step's slot (the master resets
    // the other one for the next step while this one is still read)
    s.movedMid2 = &shared.movedMid2[k & 1];
    s.movedEnd2 = &shared.movedEnd2[k & 1];
    return s;
}

bool SolidSolver::openingKick(const RegionStep& s, const StepChunk& mine) {
    // 1. Kick; the mid-step positions and the volumes the drift reads. A thread whose particles
    // failed the last step's closing kick leaves them as the watchdog found them (all threads
    // learn of it after the barrier below).
    const std::size_t n = p_.size();
    const bool lattice = usesPlateLattice();
    bool plain = true;
    Real moved2 = 0.0;
    if (mine.failed) {
    } else if (fusesLatticeUpdates()) {
        plain = latticeKick<true>(s.halfDt, s.externalForce, s.slot, mine.begin, mine.end);
    } else {
        for (std::size_t i = mine.begin; i < mine.end; ++i) {
            kickParticle(i, s.halfDt, s.externalForce);
            midPosition_[i] = p_.position[i] + s.halfDt * p_.velocity[i];
            volume_[i] = p_.mass[i] / p_.density[i];
            laggedVelocity_[i] = p_.velocity[i];
            if (lattice) {
                lattice_.setMidPosition(i, midPosition_[i]);
                lattice_.setVelocity(i, p_.velocity[i], s.slot);
            }
            plain = plain && plainVelocityAndVolume(p_.velocity[i], volume_[i]);
            if (s.verlet)
                moved2 = std::max(moved2, (midPosition_[i] - listPosition_[i]).squaredNorm());
        }
    }
    if (!plain) {
#pragma omp atomic write
        plainState_ = false;
    }
    if (s.verlet) foldLargest(*s.movedMid2, moved2);
#pragma omp barrier
    // The last step's closing kicks reported before this barrier, and nothing reports to
    // badKick_ until this step's: every thread reads the same value.
    if (badKick_ != n) return false;
    // A Verlet list must hold every pair within 2h at the mid-step positions the drift
    // reads (NaN compares false: a bad state is left to the watchdog below).
    if (s.verlet && *s.movedMid2 > s.moveLimit2) {
#pragma omp single
        {
            try {
                grid_.build(midPosition_, listRadius());
            } catch (...) {
                gridError_ = std::current_exception();
            }
        }
        if (!gridError_) buildList(midPosition_);
    }
    return true;
}

void SolidSolver::drift(const RegionStep& s, const StepChunk& mine) {
    // 2. Drift: rates at the mid-step state, then the update (which writes nothing the
    // rates of other particles read: they read the mid-step positions and the volumes).
    // Without XSPH (ε̄ = 0) the XSPH sum only multiplies 0; it is skipped when that cannot
    // show: in a plain state the sum is finite, so 0 × sum = ±0, and v + (±0) = v for a
    // velocity component that is not −0.
    // On the lattice (no XSPH), the sums Ḟ and F, then L = Ḟ F⁻¹ in the update; a state
    // that is not plain takes the pair lists' path, as it would without the lattice.
    const std::size_t n = p_.size();
    const bool lattice = usesPlateLattice();
    const bool latticeRates = lattice && plainState_;
    const bool fused = latticeRates && fusesLatticeUpdates();
    if (fused) {
        latticeAdvance(s.dt, s.slot, mine.begin, mine.end);
    } else if (latticeRates) {
        lattice_.rates(gradient_, midDeformation_, s.slot, mine.begin, mine.end);
    } else if (params_.xsph > 0.0 || !plainState_) {
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i)
            driftRates<true>(i);
    } else {
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i)
            driftRates<false>(i);
    }
    std::size_t first = n;
    Real moved2 = 0.0;
    if (fused) {
        first = firstBad(mine.begin, mine.end); // latticeAdvance did the update
    } else {
        // (`fused` is the same on every thread, so all or none meet this work-sharing loop)
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            advanceParticle(i, s.dt, latticeRates);
            if (lattice) lattice_.setPosition(i, p_.position[i]);
            if (first == n && !particleOk(i)) first = i;
            if (s.verlet)
                moved2 = std::max(moved2, (p_.position[i] - listPosition_[i]).squaredNorm());
        }
    }
    reportBad(first, badParticle_);
    if (s.verlet) foldLargest(*s.movedEnd2, moved2);
#pragma omp barrier
}

bool SolidSolver::endOfStep(RegionStep& s, SolidStepLoads& loads, const StepChunk& mine,
                            RegionShared& shared) {
    // After drift()'s barrier every thread reads the same shared flags, so each takes the same
    // branches below and meets the same work-sharing constructs. The positions are final.
    // The master's writes here reach the other threads at the barrier every path below meets
    // before the next step reads them (the grid's single, or computeAcceleration's); no other
    // thread reads the clock or the flags it resets in between.
    const int k = s.k;
    const bool ok = badParticle_ == p_.size();
    if (ok) loads.steppedChunk(k, mine.begin, mine.end);
#pragma omp master
    {
        time_ += s.dt;
        ++steps_;
        if (ok) {
            plainState_ = true;
            shared.movedMid2[(k + 1) & 1] = 0.0;
            shared.movedEnd2[(k + 1) & 1] = 0.0;
            loads.stepped(k);
            const double now = omp_get_wtime();
            if (k != shared.untimed) timeStep(shared.team, now - shared.stamp);
            shared.stamp = now;
        }
    }
    // This step's displacement slot, which the master above left alone: the same on every
    // thread.
    s.rebuild = !referencePairs() && (!s.verlet || !(*s.movedEnd2 <= s.moveLimit2));
    // The check comes before the neighbour search sees a bad position; the grid is one
    // O(n) counting sort, and throws for a runaway particle (rethrown after the region).
    // Without a rebuild (the reference pairs) there is nothing to wait for here.
    if (ok && !gridError_ && s.rebuild) {
#pragma omp single
        {
            try {
                grid_.build(p_.position, listRadius());
            } catch (...) {
                gridError_ = std::current_exception();
            }
        }
    }
    return ok && !gridError_;
}

void SolidSolver::closingKick(const RegionStep& s, StepChunk& mine) {
    // 3. Rebuild (with a skin, when needed) and a^{n+1} (which reads laggedVelocity_,
    // so that the kick may change the velocities while other threads still sum),
    // 4. kick, check.
    const std::size_t n = p_.size();
    computeAcceleration(s.rebuild, s.slot, mine.begin, mine.end);
    std::size_t first = n;
    if (fusesLatticeUpdates()) {
        latticeKick<false>(s.halfDt, s.externalForce, s.slot, mine.begin, mine.end);
        first = firstBad(mine.begin, mine.end);
    } else {
        for (std::size_t i = mine.begin; i < mine.end; ++i) {
            kickParticle(i, s.halfDt, s.externalForce);
            if (first == n && !particleOk(i)) first = i;
        }
    }
    mine.failed = first != n;
    reportBad(first, badKick_);
    // Off the fused lattice path the momentum sums read the neighbours' laggedVelocity_, which
    // the next step's opening kick writes: wait for them. (On it they read the lattice's
    // velocity slot of this step, and the next step writes the other one.)
    if (!fusesLatticeUpdates()) {
#pragma omp barrier
    }
}

namespace {
/// The watchdog's test (SolidSolver::particleOk) on one particle's state. Without a branch per
/// entry: x − x is +0 for a finite x and NaN for ±∞ and NaN, so a sum of such differences is 0
/// exactly when every entry is finite (two partial sums, to shorten the chain of additions).
/// Eigen's allFinite() tested and branched entry by entry (5 % of a floe run's time).
[[gnu::always_inline]] inline bool stateOk(const Vec& x, const Vec& v, const Mat& s, Real zz,
                                           Real rho, Real rhoLo, Real rhoHi) {
    Real a = zz - zz, b = 0.0;
    for (int d = 0; d < kDim; ++d) {
        a += (x[d] - x[d]) + (v[d] - v[d]);
        for (int e = 0; e < kDim; ++e)
            b += s(d, e) - s(d, e);
    }
    // Non-short-circuit & on the comparisons (false for NaN too).
    return ((a + b) == 0.0) & (rho >= rhoLo) & (rho <= rhoHi);
}
} // namespace

bool SolidSolver::particleOk(std::size_t i) const {
    // Twice per particle per sub-step off the lattice; on it, firstBad runs stateOk vectorised
    // and calls this only to find the particle that failed.
    const Real rho0 = material_.referenceDensity();
    return stateOk(p_.position[i], p_.velocity[i], p_.stress[i], p_.stressZZ[i], p_.density[i],
                   params_.densityMin * rho0, params_.densityMax * rho0);
}

std::size_t SolidSolver::firstBad(std::size_t begin, std::size_t end) const {
    const Vec* __restrict x = p_.position.data();
    const Vec* __restrict v = p_.velocity.data();
    const Mat* __restrict s = p_.stress.data();
    const Real* __restrict zz = p_.stressZZ.data();
    const Real* __restrict rho = p_.density.data();
    const Real rho0 = material_.referenceDensity();
    const Real lo = params_.densityMin * rho0, hi = params_.densityMax * rho0;
    int bad = 0;
#pragma omp simd reduction(| : bad)
    for (std::size_t i = begin; i < end; ++i)
        bad |= stateOk(x[i], v[i], s[i], zz[i], rho[i], lo, hi) ? 0 : 1;
    if (bad == 0) return p_.size();
    for (std::size_t i = begin; i < end; ++i)
        if (!particleOk(i)) return i;
    return p_.size();
}

void SolidSolver::reportBad(std::size_t first, std::size_t& shared) {
    // The first index over all threads: the same particle whoever found it.
    if (first >= p_.size()) return; // this thread found none: nothing to fold in
#pragma omp critical(floe_solid_check)
    if (first < shared) shared = first;
}

void SolidSolver::throwIfBad() const {
    if (badParticle_ >= p_.size()) return;
    const std::size_t i = badParticle_;
    const Real rho0 = material_.referenceDensity();
    const Real lo = params_.densityMin * rho0, hi = params_.densityMax * rho0;
    std::string what;
    if (!p_.position[i].allFinite())
        what = "position is not finite";
    else if (!p_.velocity[i].allFinite())
        what = "velocity is not finite";
    else if (!p_.stress[i].allFinite() || !std::isfinite(p_.stressZZ[i]))
        what = "stress is not finite";
    else if (!std::isfinite(p_.density[i]))
        what = "density is not finite";
    else {
        std::ostringstream s;
        s << "density " << p_.density[i] << " kg/m^3 is outside [" << lo << ", " << hi
          << "] (densityMin/densityMax x rho0)";
        what = s.str();
    }
    std::ostringstream msg;
    msg << "solid solver: particle " << i << " at t = " << time_ << " s (step " << steps_
        << "): " << what;
    throw NumericalError(msg.str());
}

// The energies are summed on one thread in index order, so that they too are the same for any
// thread count (an OpenMP reduction adds its partial sums in an order that depends on it); they
// are O(n) and read only for output.
Real SolidSolver::kineticEnergy() const {
    Real e = 0.0;
    const std::size_t n = p_.size();
    for (std::size_t i = 0; i < n; ++i)
        e += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
    return e;
}

Real SolidSolver::elasticEnergy() const {
    const Real G = material_.shearModulus(), K = material_.bulkModulus();
    Real e = 0.0;
    const std::size_t n = p_.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Real pr = pressureOf(p_.stress[i], p_.stressZZ[i]);
        const Real ss = deviatorSquared(p_.stress[i], p_.stressZZ[i]);
        e += p_.volume(i) * (ss / (4.0 * G) + pr * pr / (2.0 * K));
    }
    return e;
}

Real SolidSolver::gravityPotentialEnergy() const {
    Real e = 0.0;
    const std::size_t n = p_.size();
    for (std::size_t i = 0; i < n; ++i)
        e -= p_.mass[i] * params_.gravity.dot(p_.position[i]);
    return e;
}

} // namespace floe
