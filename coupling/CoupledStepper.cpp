#include "coupling/CoupledStepper.hpp"

#include "core/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace floe {

CoupledStepper::CoupledStepper(FluidSolver& fluid, SolidSolver& solid,
                               std::unique_ptr<InterfaceScheme> scheme, Real accelerationRelaxation,
                               bool twoSidedDummies, std::span<const SolidBody> bodies)
    : fluid_(fluid), solid_(solid), scheme_(std::move(scheme)),
      relaxation_(accelerationRelaxation) {
    if (!scheme_) throw InputError("coupled stepper: no interface scheme");
    if (!(relaxation_ > 0.0 && relaxation_ <= 1.0))
        throw InputError("coupling.acceleration_relaxation = " + std::to_string(relaxation_) +
                         " is out of range; allowed: 0 < value <= 1 (1: no relaxation, Z19)");
    const SolidParticles& s = solid_.particles();
    const std::size_t n = s.size();
    dummy_.name = "ice";
    for (std::size_t i = 0; i < n; ++i)
        dummy_.add(s.position[i], s.volume(i));
    dummy_.moving = true;
    meanVelocity_.assign(s.velocity.begin(), s.velocity.end());
    meanAcceleration_.assign(n, Vec::Zero());
    layerStart_.assign(s.position.begin(), s.position.end());
    load_.assign(n, Vec::Zero());
    extra_.assign(fluid_.particles().size(), Vec::Zero());
    // The layer moves on with the averaged velocity during a fluid step; its acceleration is
    // the averaged one, which the Adami extrapolation uses (Z19 (22)).
    dummy_.motion = [this](Real t, BoundaryParticles& b) {
        const Real tau = t - layerT0_;
        for (std::size_t i = 0; i < b.size(); ++i) {
            b.position[i] = layerStart_[i] + tau * meanVelocity_[i];
            b.velocity[i] = meanVelocity_[i];
            b.acceleration[i] = meanAcceleration_[i];
        }
    };
    if (scheme_->info().needsSurface || twoSidedDummies)
        geometry_ = InterfaceGeometry(s.initialPosition, solid_.spacing(), bodies);
    if (twoSidedDummies) {
        dummy_.sideNormal.assign(n, Vec::Zero());
        dummy_.backPressure.assign(n, 0.0);
    }
    // Pairs within the fluid support, plus one solid spacing so that schemes may evaluate the
    // fluid at points up to a spacing off a solid particle (Antoci 2007's interface points).
    radius_ = fluid_.kernel().support() + solid_.spacing();
    fluid_.attach(dummy_);
}

void CoupledStepper::fillLayer() {
    const SolidParticles& s = solid_.particles();
    for (std::size_t i = 0; i < s.size(); ++i) {
        layerStart_[i] = s.position[i];
        dummy_.position[i] = s.position[i];
        dummy_.volume[i] = s.volume(i);
        dummy_.velocity[i] = meanVelocity_[i];
        dummy_.acceleration[i] = meanAcceleration_[i];
    }
    layerT0_ = fluid_.time();
    if (!geometry_.empty()) geometry_.update(s.position);
    if (dummy_.twoSided())
        for (std::size_t i = 0; i < s.size(); ++i)
            dummy_.sideNormal[i] =
                geometry_.normal()[static_cast<std::size_t>(geometry_.surfaceOf()[i])];
}

void CoupledStepper::rebuildLists() {
    const FluidParticles& f = fluid_.particles();
    solidGrid_.build(dummy_.position, radius_);
    fluidToSolid_.buildCross(f.position, dummy_.position, solidGrid_, radius_);
    solidToFluid_.transposeOf(fluidToSolid_, dummy_.size());
}

InterfaceState CoupledStepper::state(Real dt) const {
    return InterfaceState{fluid_.particles(),
                          solid_.particles(),
                          geometry_,
                          fluidToSolid_,
                          solidToFluid_,
                          radius_,
                          fluid_.kernel(),
                          fluid_.eos(),
                          fluid_.parameters().gravity,
                          fluid_.parameters().dx,
                          solid_.spacing(),
                          meanVelocity_,
                          meanAcceleration_,
                          dt};
}

void CoupledStepper::initialise(Real t0) {
    fluid_.synchroniseTime(t0);
    fillLayer();
    rebuildLists();
    scheme_->fillDummyLayer(state(0.0), dummy_);
    fluid_.initialise(t0);
    clock_ = SubCycleClock(t0);
}

void CoupledStepper::restore(const Carried& c, Real t) {
    if (c.meanVelocity.size() != meanVelocity_.size() ||
        c.meanAcceleration.size() != meanAcceleration_.size())
        throw std::invalid_argument("CoupledStepper::restore: the state is of another case");
    meanVelocity_ = c.meanVelocity;
    meanAcceleration_ = c.meanAcceleration;
    clock_ = SubCycleClock(t);
}

void CoupledStepper::setAddedMassLimit(Real factor, Real massPerArea) {
    if (!(factor >= 0.0) || !std::isfinite(factor) || !(massPerArea > 0.0) ||
        !std::isfinite(massPerArea))
        throw InputError("coupled stepper: added-mass factor " + std::to_string(factor) +
                         " must be >= 0 and the interface mass per area " +
                         std::to_string(massPerArea) + " kg/m^2 positive");
    addedMassFactor_ = factor;
    massPerArea_ = massPerArea;
}

Real CoupledStepper::addedMassNumber(Real dt) const {
    if (!(massPerArea_ > 0.0)) return 0.0;
    const Real hf = fluid_.kernel().h();
    return dt / fluid_.acousticTimeScale() *
           std::sqrt(fluid_.parameters().rho0 * hf / massPerArea_);
}

Real CoupledStepper::stableTimeStep() const {
    const Real dt = fluid_.stableTimeStep();
    if (!(addedMassFactor_ > 0.0)) return dt;
    const Real hf = fluid_.kernel().h();
    const Real limit = addedMassFactor_ *
                       std::sqrt(massPerArea_ / (fluid_.parameters().rho0 * hf)) *
                       fluid_.acousticTimeScale();
    return std::min(dt, limit);
}

CoupledStepReport CoupledStepper::step(Real dt) {
    CoupledStepReport r;
    const Real t0 = fluid_.time();
    r.dt = dt;
    r.subSteps = subStepsFor(dt);
    const double w0 = omp_get_wtime();
    fillLayer();
    rebuildLists();
    const InterfaceState before = state(dt);
    scheme_->fillDummyLayer(before, dummy_);
    if (stiffness_ > 0.0) interfaceSprings(r);
    const std::size_t nf = fluid_.particles().size();
    extra_.assign(nf, Vec::Zero());
    const bool hasExtra = scheme_->addFluidAcceleration(before, extra_);
    for (std::size_t i = 0; i < nf && hasExtra; ++i)
        r.loadOnFluid += fluid_.particles().mass[i] * extra_[i];
    const double w1 = omp_get_wtime();
    // The fluid store may be re-sorted inside step(); the extra accelerations are per particle
    // of the current order, which step() uses before any re-sort.
    fluid_.step(dt, hasExtra ? std::span<const Vec>(extra_) : std::span<const Vec>());
    const double w2 = omp_get_wtime();
    scheme_->computeSolidLoad(state(dt), dummy_, load_);
    if (dummy_.recordForce)
        for (const Vec& f : dummy_.force)
            r.loadOnFluid -= f;
    for (const Vec& f : load_)
        r.loadOnSolid += f;
    r.momentumImbalance = (r.loadOnSolid + r.loadOnFluid).norm() * dt;
    const double w3 = omp_get_wtime();

    advanceSolid(t0, dt, r);
    if (stiffness_ > 0.0 && springReaction_) springReaction(dt / r.subSteps, r);
    clock_.advance(dt, r.subSteps);
    const double w4 = omp_get_wtime();
    interfaceSeconds_ += (w1 - w0) + (w3 - w2);
    solidSeconds_ += w4 - w3;
    return r;
}

void CoupledStepper::interfaceSprings(CoupledStepReport& r) {
    // k_i = β ρ_f c_f² V_i w_i / h_f², with c_f/h_f taken as 1/τ, τ = h_f/(c_f + v_max) (the
    // fluid's acoustic time scale), w_i = Σ_f V_f W_if the share of i's kernel in water: the
    // water's pressure answers a displacement δ of a face by about ρ_f c_f² δ / h_f per unit
    // area, spread over the particles the water reaches. Clamped particles do not move.
    const SolidParticles& s = solid_.particles();
    const FluidParticles& f = fluid_.particles();
    const WendlandC2& W = fluid_.kernel();
    const std::size_t n = s.size();
    springK_.resize(n);
    const Real tau = fluid_.acousticTimeScale();
    const Real scale = stiffness_ * fluid_.parameters().rho0 / (tau * tau);
    Real omegaMax = 0.0;
    if (springReaction_) {
        reactionStart_.assign(1, 0);
        reactionIndex_.clear();
        reactionId_.clear();
        reactionShare_.clear();
        reordersAtStart_ = fluid_.reorders();
    }
    for (std::size_t i = 0; i < n; ++i) {
        Real w = 0.0;
        const std::size_t first = reactionShare_.size();
        for (const Index j : solidToFluid_.of(i)) {
            const Real vw = f.mass[j] / f.density[j] * W.W((s.position[i] - f.position[j]).norm());
            w += vw;
            if (springReaction_ && vw > 0.0) {
                reactionIndex_.push_back(j);
                reactionId_.push_back(fluid_.ids()[j]);
                reactionShare_.push_back(vw);
            }
        }
        springK_[i] = s.clamped[i] ? 0.0 : scale * s.volume(i) * w;
        omegaMax = std::max(omegaMax, std::sqrt(springK_[i] / s.mass[i]));
        if (springReaction_) {
            for (std::size_t e = first; e < reactionShare_.size(); ++e)
                reactionShare_[e] /= w;
            reactionStart_.push_back(reactionShare_.size());
        }
    }
    // The springs are integrated explicitly in the sub-steps: keep ω_k Δt_s to 0.5 (an
    // oscillator's leapfrog is stable to 2) so they never set a stability limit of their own.
    const Real need = omegaMax * r.dt / 0.5;
    if (need > r.subSteps) r.subSteps = static_cast<int>(std::min<Real>(std::ceil(need), 1e6));
}

void CoupledStepper::springReaction(Real dts, CoupledStepReport& r) {
    // The water receives −J_i, the springs' impulse on solid particle i over the step, in the
    // kernel shares that made k_i: the springs become a pair force between i and the water
    // around it, so Σ momentum is unchanged. The fluid step may have re-sorted the store; the
    // targets are then found by their original ids. Serial, in particle order: the same sums
    // for any thread count.
    const bool resorted = fluid_.reorders() != reordersAtStart_;
    if (resorted) {
        const Field<Index>& ids = fluid_.ids();
        fluidIndexOfId_.resize(ids.size());
        for (std::size_t k = 0; k < ids.size(); ++k)
            fluidIndexOfId_[static_cast<std::size_t>(ids[k])] = static_cast<Index>(k);
    }
    const std::size_t n = solid_.particles().size();
    for (std::size_t i = 0; i < n; ++i) {
        if (springK_[i] == 0.0) continue;
        const Vec impulse = -dts * subLoads_.springSum()[i];
        for (std::size_t e = reactionStart_[i]; e < reactionStart_[i + 1]; ++e) {
            const Index j = resorted ? fluidIndexOfId_[static_cast<std::size_t>(reactionId_[e])]
                                     : reactionIndex_[e];
            fluid_.applyImpulse(static_cast<std::size_t>(j), reactionShare_[e] * impulse);
        }
    }
    r.loadOnFluid -= r.springOnSolid;
    r.momentumImbalance = (r.loadOnSolid + r.springOnSolid + r.loadOnFluid).norm() * r.dt;
}

void CoupledStepper::advanceSolid(Real t0, Real dt, CoupledStepReport& r) {
    // The solid's sub-steps over the fluid step, under the interface load held from its end
    // (and the external loads, evaluated at each sub-step's start); then the mean velocity
    // and the relaxed acceleration the dummy layer shows the fluid in the next step.
    const SolidParticles& s = solid_.particles();
    x0_.assign(s.position.begin(), s.position.end());
    v0_.assign(s.velocity.begin(), s.velocity.end());
    const Real dts = dt / r.subSteps;
    const bool external = external_ && !external_->empty();
    const bool springs = stiffness_ > 0.0;
    SubStepLoads::Springs path;
    if (springs) path = {springK_, x0_, meanVelocity_};
    subLoads_.begin(s, r.subSteps, t0, dts, load_, external_, path);
    solid_.steps(r.subSteps, dts, subLoads_);
    const Real count = static_cast<Real>(r.subSteps);
    if (external) {
        r.externalOnSolid = subLoads_.externalSum() / count;
        r.workExternal = subLoads_.externalWork();
    }
    if (springs) {
        for (std::size_t i = 0; i < s.size(); ++i) {
            r.springOnSolid += subLoads_.springSum()[i];
            r.workOnSolid += subLoads_.springWork()[i];
        }
        r.springOnSolid /= count;
        // The springs are the water's answer felt a step early, on the solid only: they count
        // in the interface's momentum imbalance (their net impulse over a run is small,
        // docs/PERFORMANCE.md, but not zero) unless their reaction reaches the water.
        r.momentumImbalance = (r.loadOnSolid + r.springOnSolid + r.loadOnFluid).norm() * r.dt;
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
        meanVelocity_[i] = (s.position[i] - x0_[i]) / dt;
        meanAcceleration_[i] = relaxation_ * ((s.velocity[i] - v0_[i]) / dt) +
                               (1.0 - relaxation_) * meanAcceleration_[i];
        if (!s.clamped[i]) r.workOnSolid += load_[i].dot(s.position[i] - x0_[i]);
    }
}

} // namespace floe
