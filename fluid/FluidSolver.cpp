#include "fluid/FluidSolver.hpp"

#include "core/Error.hpp"
#include "fluid/FluidPairPhysics.hpp"
#include "fluid/RenormalisedGradient.hpp"
#include "fluid/WallState.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace floe {

namespace {
class ScopedTimer {
  public:
    explicit ScopedTimer(double& acc) : acc_(acc), t0_(omp_get_wtime()) {}
    ~ScopedTimer() { acc_ += omp_get_wtime() - t0_; }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

  private:
    double& acc_;
    double t0_;
};

/// The pressure fluid particle i sees on boundary particle j, r_ij = x_i − x_j: the front or
/// the back pressure of a two-sided set (BoundaryParticles::sideNormal), else the one pressure.
inline Real sidePressure(const BoundaryParticles& s, Index j, const Vec& rij, bool sided) {
    if (sided && rij.dot(s.sideNormal[j]) < 0.0) return s.backPressure[j];
    return s.pressure[j];
}

std::string vecString(const Vec& v) {
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < kDim; ++d)
        s << (d ? ", " : "") << v[d];
    s << ")";
    return s.str();
}
} // namespace

FluidSolver::FluidSolver(const FluidParameters& params, FluidParticles particles)
    : params_(params), p_(std::move(particles)), kernel_(params.kappa * params.dx),
      eos_(params.rho0, params.soundSpeed, params.gamma) {
    if (!(params.dx > 0.0)) throw InputError("fluid solver: dx must be positive");
    const std::size_t n = p_.size();
    id_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        id_[i] = static_cast<Index>(i);
    gradRho_.resize(n);
    viscousVelocity_.resize(n);
    halfDensity_.resize(n);
    volume_.resize(n);
}

BoundaryParticles& FluidSolver::addBoundary(BoundaryParticles set) {
    BoundaryLink link;
    link.owned = std::make_unique<BoundaryParticles>(std::move(set));
    link.set = link.owned.get();
    boundaries_.push_back(std::move(link));
    return *boundaries_.back().set;
}

void FluidSolver::attach(BoundaryParticles& set) {
    BoundaryLink link;
    link.set = &set;
    boundaries_.push_back(std::move(link));
}

void FluidSolver::moveBoundaries(Real t) {
    for (auto& b : boundaries_)
        if (b.set->motion) b.set->motion(t, *b.set);
}

void FluidSolver::initialise(Real t0) {
    t_ = t0;
    moveBoundaries(t_);
    reorderByCell();
    rebuildNeighbours();
    // Rates at t0: the continuity rate for the first half kick of ρ, and the acceleration for
    // the first viscous-velocity prediction and the first time step.
    updatePressures();
    for (std::size_t i = 0; i < p_.size(); ++i)
        viscousVelocity_[i] = p_.velocity[i];
    forcePass({});
    densityGradientPass();
    continuityPass();
    initialised_ = true;
}

FluidSolverState FluidSolver::state() const {
    FluidSolverState s;
    s.particles = p_;
    s.ids = id_;
    s.builtPosition = builtPosition_;
    for (const auto& b : boundaries_) {
        s.boundaryPosition.push_back(b.set->position);
        s.boundaryVelocity.push_back(b.set->velocity);
        s.boundaryAcceleration.push_back(b.set->acceleration);
        s.boundaryPressure.push_back(b.set->pressure);
        s.boundaryBuiltPosition.push_back(b.builtPosition);
    }
    s.time = t_;
    s.steps = steps_;
    s.maxSpeed = maxSpeed_;
    s.maxAcceleration = maxAccel_;
    return s;
}

void FluidSolver::restore(const FluidSolverState& s) {
    const std::size_t n = p_.size();
    bool fits = s.particles.size() == n && s.ids.size() == n && s.builtPosition.size() == n &&
                s.boundaryPosition.size() == boundaries_.size() &&
                s.boundaryVelocity.size() == boundaries_.size() &&
                s.boundaryAcceleration.size() == boundaries_.size() &&
                s.boundaryPressure.size() == boundaries_.size() &&
                s.boundaryBuiltPosition.size() == boundaries_.size();
    for (std::size_t k = 0; fits && k < boundaries_.size(); ++k) {
        const BoundaryParticles& b = *boundaries_[k].set;
        fits = s.boundaryPosition[k].size() == b.size() &&
               s.boundaryVelocity[k].size() == b.velocity.size() &&
               s.boundaryAcceleration[k].size() == b.acceleration.size() &&
               s.boundaryPressure[k].size() == b.pressure.size() &&
               s.boundaryBuiltPosition[k].size() == b.size();
    }
    if (!fits) throw std::invalid_argument("FluidSolver::restore: the state is of another case");
    p_ = s.particles;
    id_ = s.ids;
    t_ = s.time;
    steps_ = s.steps;
    // The lists at the positions they were built at, then the current positions back.
    p_.position = s.builtPosition;
    for (std::size_t k = 0; k < boundaries_.size(); ++k)
        boundaries_[k].set->position = s.boundaryBuiltPosition[k];
    rebuildNeighbours();
    p_.position = s.particles.position;
    for (std::size_t k = 0; k < boundaries_.size(); ++k) {
        boundaries_[k].set->position = s.boundaryPosition[k];
        boundaries_[k].set->velocity = s.boundaryVelocity[k];
        boundaries_[k].set->acceleration = s.boundaryAcceleration[k];
        boundaries_[k].set->pressure = s.boundaryPressure[k];
    }
    // The step-size inputs of the last rate evaluation (stableTimeStep reads them).
    maxSpeed_ = s.maxSpeed;
    maxAccel_ = s.maxAcceleration;
    initialised_ = true;
}

Real FluidSolver::acousticTimeScale() const {
    return kernel_.h() / (eos_.c0() + maxSpeed_);
}

Real FluidSolver::stableTimeStep() const {
    const Real h = kernel_.h();
    Real dt = acousticTimeScale();
    if (maxAccel_ > 0.0) dt = std::min(dt, std::sqrt(h / maxAccel_));
    return params_.cfl * dt;
}

void FluidSolver::rebuildNeighbours() {
    ScopedTimer timer(timers_.neighbours);
    const Real radius = kernel_.support() * (1.0 + kSkin);
    grid_.build(p_.position, radius);
    if (params_.halfPairs) {
        // The half passes read only the pairs j > i, which ColouredPairs builds and holds: the
        // full list is never built.
        pairs_.build(grid_, p_.position, radius);
    } else {
        fluidList_.buildSelf(p_.position, grid_, radius);
    }
    builtPosition_.assign(p_.position.begin(), p_.position.end());
    for (auto& b : boundaries_) {
        b.grid.build(b.set->position, radius);
        b.fluidToBoundary.buildCross(p_.position, b.set->position, b.grid, radius);
        b.boundaryToFluid.buildCross(b.set->position, p_.position, grid_, radius);
        b.builtPosition.assign(b.set->position.begin(), b.set->position.end());
    }
    ++rebuilds_;
}

void FluidSolver::ensureNeighbours() {
    Real fluidMove2 = 0.0;
    {
        ScopedTimer timer(timers_.neighbours);
        const auto n = static_cast<std::ptrdiff_t>(p_.size());
#pragma omp parallel for schedule(static) reduction(max : fluidMove2)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            fluidMove2 = std::max(fluidMove2, (p_.position[i] - builtPosition_[i]).squaredNorm());
    }
    Real boundaryMove2 = 0.0;
    for (const auto& b : boundaries_)
        if (b.set->motion || b.set->moving ||
            b.set->pressureSource == BoundaryParticles::PressureSource::External)
            for (std::size_t k = 0; k < b.set->size(); ++k)
                boundaryMove2 = std::max(boundaryMove2,
                                         (b.set->position[k] - b.builtPosition[k]).squaredNorm());
    const Real df = std::sqrt(fluidMove2), db = std::sqrt(boundaryMove2);
    // Two fluid particles close by at most 2 df, a fluid and a boundary particle by df + db.
    if (df + std::max(df, db) > kSkin * kernel_.support()) rebuildNeighbours();
}

void FluidSolver::updatePressures() {
    ScopedTimer timer(timers_.boundary);
    const auto n = static_cast<std::ptrdiff_t>(p_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        p_.pressure[i] = eos_.pressure(p_.density[i]);
        volume_[i] = p_.mass[i] / p_.density[i];
    }
    for (auto& b : boundaries_) {
        BoundaryParticles& s = *b.set;
        if (s.twoSided()) {
            if (s.sideNormal.size() != s.size())
                throw std::invalid_argument("boundary set '" + s.name +
                                            "': one side normal per particle is needed");
            if (s.pressureSource == BoundaryParticles::PressureSource::Adami)
                s.backPressure.resize(s.size());
            else if (s.backPressure.size() != s.size())
                throw std::invalid_argument("boundary set '" + s.name +
                                            "': two-sided with an external pressure needs "
                                            "one back pressure per particle");
        }
        if (s.pressureSource != BoundaryParticles::PressureSource::Adami) continue;
        extrapolateAdamiPressure({s.position, s.acceleration, p_.position, p_.pressure, p_.density,
                                  b.boundaryToFluid, kernel_, params_.gravity, s.sideNormal},
                                 s.pressure, s.backPressure);
    }
}

void FluidSolver::densityGradientPass() {
    if (params_.midStepDensityGradient) return; // summed by the force pass (forcePassHalf)
    ScopedTimer timer(timers_.forces);
    // The δ-term is fluid-only, so the density gradient uses fluid neighbours only.
    if (params_.halfPairs) {
        pairMatrix_.resize(p_.size());
        pairVector_.resize(p_.size());
        renormalisedGradient(p_.position, p_.density, volume_, pairs_, kernel_,
                             params_.renormMinEigenvalue, pairMatrix_, pairVector_, gradRho_);
        return;
    }
    renormalisedGradient(p_.position, p_.density, volume_, fluidList_, kernel_,
                         params_.renormMinEigenvalue, gradRho_);
}

void FluidSolver::forcePass(std::span<const Vec> extraAcceleration) {
    // With α = 0 (the wave tank) Π_ij is +0 for every pair and adds nothing: the loops without
    // it give the same sums bit for bit and skip a dot product, a branch that about half the
    // pairs take (approaching or not: unpredictable) and a division per pair.
    const bool viscous = params_.alpha != 0.0;
    if (params_.halfPairs) {
        if (params_.midStepDensityGradient)
            return viscous ? forcePassHalf<true, true>(extraAcceleration)
                           : forcePassHalf<false, true>(extraAcceleration);
        return viscous ? forcePassHalf<true, false>(extraAcceleration)
                       : forcePassHalf<false, false>(extraAcceleration);
    }
    if (params_.midStepDensityGradient)
        throw std::invalid_argument(
            "FluidSolver: the mid-step density gradient needs the half pair loops");
    return viscous ? forcePassFull<true>(extraAcceleration)
                   : forcePassFull<false>(extraAcceleration);
}

template <bool Viscous> void FluidSolver::forcePassFull(std::span<const Vec> extraAcceleration) {
    // Momentum, Z19 (16): −Σ_j m_j [(p_i + p_j)/(ρ_i ρ_j) + Π_ij] ∇_i W_ij + g.
    ScopedTimer timer(timers_.forces);
    const auto n = static_cast<std::ptrdiff_t>(p_.size());
    const Real h = kernel_.h();
    const Real c0 = eos_.c0();
    const Real alpha = params_.alpha;
    const Real support2 = kernel_.support() * kernel_.support();
    Real vmax2 = 0.0, amax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : vmax2, amax2)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Vec xi = p_.position[i];
        const Vec vi = viscousVelocity_[i];
        const Real rhoI = p_.density[i];
        const Real invRhoI = 1.0 / rhoI;
        const Real pI = p_.pressure[i];
        Vec acc = Vec::Zero();
        for (Index j : fluidList_.of(static_cast<std::size_t>(i))) {
            const Vec rij = xi - p_.position[j];
            const Real r2 = rij.squaredNorm();
            if (r2 >= support2) continue; // inside the skin but beyond 2h
            const Real Fij = kernel_.dWdrOverR(std::sqrt(r2));
            // m_j (p_i + p_j)/(ρ_i ρ_j) written as V_j (p_i + p_j)/ρ_i: no division per pair.
            Real factor = volume_[j] * (pI + p_.pressure[j]) * invRhoI;
            // Monaghan viscosity, fluid–fluid pairs only; mean sound speed c0 (the weakly
            // compressible ρ stays within ~1 % of ρ0, so c(ρ) differs from c0 by < 3 %).
            if constexpr (Viscous) {
                const Real vr = (vi - viscousVelocity_[j]).dot(rij);
                if (vr < 0.0)
                    factor += p_.mass[j] * fluid::artificialViscosity(vr, r2, h, alpha, c0,
                                                                      0.5 * (rhoI + p_.density[j]));
            }
            acc -= (Fij * factor) * rij;
        }
        acc =
            completeAcceleration(static_cast<std::size_t>(i), acc, pI, invRhoI, extraAcceleration);
        vmax2 = std::max(vmax2, p_.velocity[i].squaredNorm());
        amax2 = std::max(amax2, acc.squaredNorm());
    }
    maxSpeed_ = std::sqrt(vmax2);
    maxAccel_ = std::sqrt(amax2);
    recordBoundaryForces();
}

Vec FluidSolver::completeAcceleration(std::size_t i, Vec acc, Real pI, Real invRhoI,
                                      std::span<const Vec> extraAcceleration) {
    addBoundaryForces(i, p_.position[i], pI, invRhoI, acc);
    acc += params_.gravity;
    if (!extraAcceleration.empty()) acc += extraAcceleration[i];
    p_.acceleration[i] = acc;
    return acc;
}

void FluidSolver::addBoundaryForces(std::size_t i, const Vec& xi, Real pI, Real invRhoI,
                                    Vec& acc) const {
    const Real support2 = kernel_.support() * kernel_.support();
    for (const auto& b : boundaries_) {
        const BoundaryParticles& s = *b.set;
        const bool sided = s.twoSided();
        for (Index j : b.fluidToBoundary.of(i)) {
            const Vec rij = xi - s.position[j];
            const Real r2 = rij.squaredNorm();
            if (r2 >= support2) continue;
            const Real pJ = sidePressure(s, j, rij, sided);
            // NUMERICS §2: −Σ_j (V_j/ρ_i)(p_i + p_j) ∇_i W_ij; free slip, no viscosity.
            acc -= (kernel_.dWdrOverR(std::sqrt(r2)) * s.volume[j] * (pI + pJ) * invRhoI) * rij;
        }
    }
}

void FluidSolver::addBoundaryContinuity(std::size_t i, const Vec& xi, const Vec& vi,
                                        Real& drho) const {
    const Real support2 = kernel_.support() * kernel_.support();
    for (const auto& b : boundaries_) {
        const BoundaryParticles& s = *b.set;
        for (Index j : b.fluidToBoundary.of(i)) {
            const Vec rij = xi - s.position[j];
            const Real r2 = rij.squaredNorm();
            if (r2 >= support2) continue;
            // free slip (Z19 §3.4): the dummy's own velocity
            drho += s.volume[j] * kernel_.dWdrOverR(std::sqrt(r2)) * (vi - s.velocity[j]).dot(rij);
        }
    }
}

template <bool Viscous, bool Gradient>
void FluidSolver::forcePassHalf(std::span<const Vec> extraAcceleration) {
    // forcePass with each pair once: the pressure term of j is V_i (p_i + p_j)/ρ_j ∇_j W_ji
    // and ∇_j W_ji = −∇_i W_ij; Π_ij = Π_ji. With Gradient, the sums of renormalisedGradient
    // (half pairs) on the same pair geometry: A from −F r rᵀ, b from (ρ_j − ρ_i) F r_ij.
    ScopedTimer timer(timers_.forces);
    const std::size_t n = p_.size();
    const auto ns = static_cast<std::ptrdiff_t>(n);
    const Real h = kernel_.h();
    const Real c0 = eos_.c0();
    const Real alpha = params_.alpha;
    const Real support2 = kernel_.support() * kernel_.support();
    pairVector_.resize(n);
    pairScalar_.resize(n);
    Field<Vec>& acc = pairVector_;
    Field<Real>& invRho = pairScalar_;
    if constexpr (Gradient) {
        pairMatrix_.resize(n);
        pairVector2_.resize(n);
    }
    Real vmax2 = 0.0, amax2 = 0.0;
#pragma omp parallel reduction(max : vmax2, amax2)
    {
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < ns; ++i) {
            acc[i].setZero();
            invRho[i] = 1.0 / p_.density[i];
            if constexpr (Gradient) {
                pairMatrix_[i].setZero();
                pairVector2_[i].setZero();
            }
        }
        pairs_.forEachRow([&](std::size_t i, std::span<const Index> later) {
            // Restrict pointers and a local kernel: see renormalisedGradient (half pairs).
            const Vec* __restrict x = p_.position.data();
            const Vec* __restrict vv = viscousVelocity_.data();
            const Real* __restrict pr = p_.pressure.data();
            const Real* __restrict rho = p_.density.data();
            const Real* __restrict vol = volume_.data();
            const Real* __restrict mass = p_.mass.data();
            const Real* __restrict inv = invRho.data();
            Vec* __restrict a = acc.data();
            Mat* __restrict mat = pairMatrix_.data();
            Vec* __restrict rh = pairVector2_.data();
            const WendlandC2 W = kernel_;
            const Real cut2 = support2;
            const Vec xi = x[i];
            const Vec vi = vv[i];
            const Real pI = pr[i], rhoI = rho[i], Vi = vol[i];
            const Real invRhoI = inv[i], mI = mass[i];
            Vec accI = Vec::Zero();
            Mat AI = Mat::Zero();
            Vec bI = Vec::Zero();
            for (Index jj : later) {
                const auto j = static_cast<std::size_t>(jj);
                const Vec rij = xi - x[j];
                const Real r2 = rij.squaredNorm();
                if (r2 >= cut2) continue;
                const Real Fij = W.dWdrOverR(std::sqrt(r2));
                if constexpr (Gradient)
                    addGradientPair(rij, Fij, rho[j] - rhoI, Vi, vol[j], AI, bI, mat[j], rh[j]);
                const Real pSum = pI + pr[j];
                Real fi = vol[j] * pSum * invRhoI;
                Real fj = Vi * pSum * inv[j];
                if constexpr (Viscous) {
                    const Real vr = (vi - vv[j]).dot(rij);
                    if (vr < 0.0) {
                        const Real pi =
                            fluid::artificialViscosity(vr, r2, h, alpha, c0, 0.5 * (rhoI + rho[j]));
                        fi += mass[j] * pi;
                        fj += mI * pi;
                    }
                }
                accI -= (Fij * fi) * rij;
                a[j] += (Fij * fj) * rij;
            }
            a[i] += accI;
            if constexpr (Gradient) {
                mat[i] += AI;
                rh[i] += bI;
            }
        });
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < ns; ++i) {
            const auto k = static_cast<std::size_t>(i);
            if constexpr (Gradient)
                gradRho_[k] =
                    renormalise(pairMatrix_[k], pairVector2_[k], params_.renormMinEigenvalue);
            const Vec a =
                completeAcceleration(k, acc[k], p_.pressure[k], invRho[k], extraAcceleration);
            vmax2 = std::max(vmax2, p_.velocity[k].squaredNorm());
            amax2 = std::max(amax2, a.squaredNorm());
        }
    }
    maxSpeed_ = std::sqrt(vmax2);
    maxAccel_ = std::sqrt(amax2);
    recordBoundaryForces();
}

void FluidSolver::continuityPassHalf() {
    // continuityPass with each pair once: v_ij·∇_j W_ji = v_ji·∇_i W_ij, ψ_ji = ψ_ij (both of
    // its terms are symmetric) while ∇_j W_ji = −∇_i W_ij, and W_ji v_ij = −W_ij v_ji.
    ScopedTimer timer(timers_.forces);
    const std::size_t n = p_.size();
    const auto ns = static_cast<std::ptrdiff_t>(n);
    const Real h = kernel_.h();
    const Real deltaHc = params_.delta * h * eos_.c0();
    const Real xsph = params_.xsph;
    const Real support2 = kernel_.support() * kernel_.support();
    pairScalar_.resize(n);
    pairScalar2_.resize(n);
    pairVector_.resize(n);
    Field<Real>& drho = pairScalar_;
    Field<Real>& diffusion = pairScalar2_;
    Field<Vec>& dv = pairVector_;
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < ns; ++i) {
            drho[i] = 0.0;
            diffusion[i] = 0.0;
            dv[i].setZero();
        }
        pairs_.forEachRow([&](std::size_t i, std::span<const Index> later) {
            // Restrict pointers and a local kernel: see renormalisedGradient (half pairs).
            const Vec* __restrict x = p_.position.data();
            const Vec* __restrict v = p_.velocity.data();
            const Real* __restrict rho = p_.density.data();
            const Real* __restrict vol = volume_.data();
            const Vec* __restrict grad = gradRho_.data();
            Real* __restrict dr = drho.data();
            Real* __restrict df = diffusion.data();
            Vec* __restrict dvel = dv.data();
            const WendlandC2 W = kernel_;
            const Real cut2 = support2, hh = h, xs = xsph;
            const Vec xi = x[i];
            const Vec vi = v[i];
            const Real rhoI = rho[i], Vi = vol[i];
            const Vec gI = grad[i];
            Real drhoI = 0.0, diffusionI = 0.0;
            Vec dvI = Vec::Zero();
            for (Index jj : later) {
                const auto j = static_cast<std::size_t>(jj);
                const Vec rij = xi - x[j];
                const Real r2 = rij.squaredNorm();
                if (r2 >= cut2) continue;
                const Real r = std::sqrt(r2);
                const Vec gradW = W.dWdrOverR(r) * rij;
                const Vec vji = v[j] - vi;
                const Real vg = vji.dot(gradW);
                const Real pg =
                    fluid::deltaDiffusion(rhoI, rho[j], rij, r2, hh, gI, grad[j]).dot(gradW);
                drhoI -= vol[j] * vg;
                dr[j] -= Vi * vg;
                diffusionI += vol[j] * pg;
                df[j] -= Vi * pg;
                if (xs != 0.0) {
                    const Vec wv = W.W(r) * vji;
                    dvI += vol[j] * wv;
                    dvel[j] -= Vi * wv;
                }
            }
            dr[i] += drhoI;
            df[i] += diffusionI;
            dvel[i] += dvI;
        });
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < ns; ++i) {
            const auto k = static_cast<std::size_t>(i);
            Real d = drho[k];
            addBoundaryContinuity(k, p_.position[k], p_.velocity[k], d);
            p_.densityRate[k] = p_.density[k] * d + deltaHc * diffusion[k];
            p_.xsphVelocity[k] = xsph * dv[k];
        }
    }
}

void FluidSolver::recordBoundaryForces() {
    // The reaction on boundary particle j of the fluid's pressure term, pair by pair:
    //   F_j = Σ_i m_i (V_j/ρ_i)(p_i + p_j) ∇_i W_ij = Σ_i V_i V_j (p_i + p_j) ∇_i W_ij,
    // the same pairs, positions and pressures as the loop above (the transposed list), so the
    // fluid's and the boundary's momentum changes cancel to round-off.
    const Real support2 = kernel_.support() * kernel_.support();
    for (auto& b : boundaries_) {
        BoundaryParticles& s = *b.set;
        if (!s.recordForce) continue;
        s.force.resize(s.size());
        const auto nb = static_cast<std::ptrdiff_t>(s.size());
        const bool sided = s.twoSided();
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t j = 0; j < nb; ++j) {
            const Vec xj = s.position[j];
            Vec f = Vec::Zero();
            for (Index i : b.boundaryToFluid.of(static_cast<std::size_t>(j))) {
                const Vec rij = p_.position[i] - xj;
                const Real r2 = rij.squaredNorm();
                if (r2 >= support2) continue;
                const Real pJ = sidePressure(s, static_cast<Index>(j), rij, sided);
                f += (kernel_.dWdrOverR(std::sqrt(r2)) * volume_[i] * (p_.pressure[i] + pJ)) * rij;
            }
            s.force[j] = s.volume[j] * f;
        }
    }
}

void FluidSolver::continuityPass() {
    // Continuity with the δ-term, Z19 (12): ρ_i Σ_j V_j v_ij·∇_i W_ij (fluid and dummies) plus
    // δ h c_f Σ_{j∈fluid} ψ_ij·∇_i W_ij V_j; and the XSPH correction Z19 (18).
    if (params_.halfPairs) return continuityPassHalf();
    ScopedTimer timer(timers_.forces);
    const auto n = static_cast<std::ptrdiff_t>(p_.size());
    const Real h = kernel_.h();
    const Real deltaHc = params_.delta * h * eos_.c0();
    const Real xsph = params_.xsph;
    const Real support2 = kernel_.support() * kernel_.support();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Vec xi = p_.position[i];
        const Vec vi = p_.velocity[i];
        const Real rhoI = p_.density[i];
        const Vec gI = gradRho_[i];
        Real drho = 0.0, diffusion = 0.0;
        Vec dv = Vec::Zero();
        for (Index j : fluidList_.of(static_cast<std::size_t>(i))) {
            const Vec rij = xi - p_.position[j];
            const Real r2 = rij.squaredNorm();
            if (r2 >= support2) continue;
            const Real r = std::sqrt(r2);
            const Real Fij = kernel_.dWdrOverR(r);
            const Vec gradW = Fij * rij;
            const Real rhoJ = p_.density[j];
            const Real Vj = volume_[j];
            const Vec vji = p_.velocity[j] - vi;
            drho -= Vj * vji.dot(gradW);
            diffusion +=
                Vj * fluid::deltaDiffusion(rhoI, rhoJ, rij, r2, h, gI, gradRho_[j]).dot(gradW);
            if (xsph != 0.0) dv += (Vj * kernel_.W(r)) * vji;
        }
        addBoundaryContinuity(static_cast<std::size_t>(i), xi, vi, drho);
        p_.densityRate[i] = rhoI * drho + deltaHc * diffusion;
        p_.xsphVelocity[i] = xsph * dv;
    }
}

void FluidSolver::step(Real dt, std::span<const Vec> extraAcceleration) {
    if (!initialised_) initialise(t_);
    if (!extraAcceleration.empty() && extraAcceleration.size() != p_.size())
        throw std::invalid_argument("FluidSolver::step: extra acceleration has the wrong size");
    const auto n = static_cast<std::ptrdiff_t>(p_.size());
    const Real half = 0.5 * dt;
    // The step, with the density "kicked" like a momentum and the velocity "drifted":
    //   x^{n+½} = x^n + ½dt (v^n + ξ^n),    ρ^{n+½} = ρ^n + ½dt Dρ(x^n, v^n)
    //   v^{n+1} = v^n + dt a(x^{n+½}, ρ^{n+½})
    //   x^{n+1} = x^{n+½} + ½dt (v^{n+1} + ξ^n),
    //   ρ^{n+1} = ρ^{n+½} + ½dt Dρ(x^{n+1}, v^{n+1}, ρ*),  ρ* = ρ^{n+½} + ½dt Dρ^n
    // This is position Verlet for (x, v) and velocity Verlet for the acoustic pair (ρ, v):
    // second order, and stable for the fast sound waves where a predictor–corrector on
    // (ρ, v) slowly amplifies them. The viscous term uses v predicted to mid-step,
    // v^n + ½dt a^{n−½}, so its O(dt²) error keeps the order. ξ (XSPH) lags by one step, which
    // is first order in the (small) XSPH term only.
    {
        ScopedTimer timer(timers_.integrate);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            p_.position[i] += half * (p_.velocity[i] + p_.xsphVelocity[i]);
            p_.density[i] += half * p_.densityRate[i];
            viscousVelocity_[i] = p_.velocity[i] + half * p_.acceleration[i];
        }
    }
    moveBoundaries(t_ + half);
    ensureNeighbours();
    updatePressures();
    forcePass(extraAcceleration);
    {
        ScopedTimer timer(timers_.integrate);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            p_.velocity[i] += dt * p_.acceleration[i];
            p_.position[i] += half * (p_.velocity[i] + p_.xsphVelocity[i]);
        }
    }
    t_ += dt;
    moveBoundaries(t_);
    ensureNeighbours();
    // Dρ depends on ρ itself (the ρ_i factor and the δ-term): evaluate it at ρ predicted to the
    // end of the step with the previous rate, whose O(dt²) error keeps the order.
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        halfDensity_[i] = p_.density[i];
        p_.density[i] += half * p_.densityRate[i];
        volume_[i] = p_.mass[i] / p_.density[i];
    }
    densityGradientPass();
    continuityPass();
    {
        ScopedTimer timer(timers_.integrate);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            p_.density[i] = halfDensity_[i] + half * p_.densityRate[i];
            p_.pressure[i] = eos_.pressure(p_.density[i]);
        }
        checkState();
        ++steps_;
        if (params_.reorderInterval > 0 && steps_ % params_.reorderInterval == 0) {
            reorderByCell();
            rebuildNeighbours();
        }
    }
}

void FluidSolver::checkState() const {
    const auto n = static_cast<std::ptrdiff_t>(p_.size());
    const Real lo = params_.densityMinRatio * params_.rho0,
               hi = params_.densityMaxRatio * params_.rho0;
    std::ptrdiff_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Real rho = p_.density[i];
        const Vec& x = p_.position[i];
        const bool ok = rho >= lo && rho <= hi && x.allFinite() && p_.velocity[i].allFinite() &&
                        (x.array() >= params_.domainMin.array()).all() &&
                        (x.array() <= params_.domainMax.array()).all();
        if (!ok) bad = std::min(bad, i);
    }
    if (bad == n) return;
    const Real rho = p_.density[bad];
    const Vec& x = p_.position[bad];
    std::ostringstream msg;
    msg << "fluid particle " << id_[bad] << " at t = " << t_ << " s: ";
    if (!x.allFinite() || !p_.velocity[bad].allFinite())
        msg << "position or velocity is not finite (NaN/inf)";
    else if (!(rho >= lo && rho <= hi))
        msg << "density " << rho << " kg/m^3 is outside [" << lo << ", " << hi
            << "] (ρ/ρ0 = " << rho / params_.rho0 << ")";
    else
        msg << "position " << vecString(x) << " left the domain " << vecString(params_.domainMin)
            << " – " << vecString(params_.domainMax);
    msg << " at " << vecString(x);
    throw NumericalError(msg.str());
}

void FluidSolver::reorderByCell() {
    // Re-sort the store in cell order so that neighbours are close in memory.
    grid_.build(p_.position, kernel_.support() * (1.0 + kSkin));
    const Field<Index>& order = grid_.order();
    const std::size_t n = p_.size();
    p_.visitFields([&](const char*, auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        if constexpr (std::is_same_v<T, Real>) {
            reorderScalar_.resize(n);
#pragma omp parallel for schedule(static)
            for (std::size_t k = 0; k < n; ++k)
                reorderScalar_[k] = field[order[k]];
            field.swap(reorderScalar_);
        } else {
            reorderVector_.resize(n);
#pragma omp parallel for schedule(static)
            for (std::size_t k = 0; k < n; ++k)
                reorderVector_[k] = field[order[k]];
            field.swap(reorderVector_);
        }
    });
    reorderIndex_.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        reorderIndex_[k] = id_[order[k]];
    id_.swap(reorderIndex_);
    ++reorders_;
}

} // namespace floe
