// SolidSolver's work on the plate lattice (PlateLattice): the particles' own updates fused
// into the lattice's vectorised loops (SolidSolver::fusesLatticeUpdates; docs/PERFORMANCE.md,
// "The particle updates on the lattice"). The rest of the step is in SolidSolver.cpp.
#include "solid/SolidSolver.hpp"

#include <cmath>
#include <cstdint>

namespace floe {

void SolidSolver::syncLattice() {
    if (!lattice_.active()) return;
    for (std::size_t i = 0; i < p_.size(); ++i) {
        lattice_.setPosition(i, p_.position[i]);
        lattice_.setVelocity(i, laggedVelocity_[i], 0); // both slots: a first evaluation
        lattice_.setVelocity(i, laggedVelocity_[i], 1); // reads either
        lattice_.setMassAndVolume(i, p_.mass[i], refVolume_[i]);
    }
}

template <bool First>
bool SolidSolver::latticeKick(Real halfDt, std::span<const Vec> externalForce, int slot,
                              std::size_t begin, std::size_t end) {
    // kickParticle for [begin, end) in one vectorised loop (a clamped particle's v and a are
    // zero); the first kick also does the rest of step()'s first loop (the mid-step positions,
    // the volumes, v^{n+½} for the sums) and returns whether every particle is
    // plainVelocityAndVolume().
    const Real* __restrict mass = p_.mass.data();
    const Real* __restrict density = p_.density.data();
    const Vec* __restrict internal = accInternal_.data();
    const std::uint8_t* __restrict clamped = p_.clamped.data();
    const Vec* __restrict position = p_.position.data();
    const Vec* __restrict force = externalForce.empty() ? nullptr : externalForce.data();
    Vec* __restrict velocity = p_.velocity.data();
    Vec* __restrict acceleration = p_.acceleration.data();
    Vec* __restrict mid = midPosition_.data();
    Vec* __restrict lagged = laggedVelocity_.data();
    Real* __restrict volume = volume_.data();
    PlateLattice& lattice = lattice_;
    const Real gx = params_.gravity[0], gy = params_.gravity[1];
    constexpr Real big = 1.0e100;
    int plain = 1;
#pragma omp simd reduction(& : plain)
    for (std::size_t i = begin; i < end; ++i) {
        const bool moves = clamped[i] == 0;
        Real ax = internal[i][0] + gx, ay = internal[i][1] + gy;
        if (force) {
            ax += force[i][0] / mass[i];
            ay += force[i][1] / mass[i];
        }
        ax = moves ? ax : 0.0;
        ay = moves ? ay : 0.0;
        acceleration[i][0] = ax;
        acceleration[i][1] = ay;
        const Real vx = moves ? velocity[i][0] + halfDt * ax : 0.0;
        const Real vy = moves ? velocity[i][1] + halfDt * ay : 0.0;
        velocity[i][0] = vx;
        velocity[i][1] = vy;
        if constexpr (First) {
            const Real mx = position[i][0] + halfDt * vx, my = position[i][1] + halfDt * vy;
            mid[i][0] = mx;
            mid[i][1] = my;
            const Real V = mass[i] / density[i];
            volume[i] = V;
            lagged[i][0] = vx;
            lagged[i][1] = vy;
            lattice.setMidPosition(i, Vec(mx, my));
            lattice.setVelocity(i, Vec(vx, vy), slot);
            // plainVelocityAndVolume without branches: |v| < 1e100, not −0, V < 1e100
            const bool negZero = ((vx == 0.0) & (std::copysign(1.0, vx) < 0.0)) |
                                 ((vy == 0.0) & (std::copysign(1.0, vy) < 0.0));
            plain &= ((std::abs(vx) < big) & (std::abs(vy) < big) & !negZero & (V < big)) ? 1 : 0;
        }
    }
    return plain != 0;
}

template bool SolidSolver::latticeKick<true>(Real, std::span<const Vec>, int, std::size_t,
                                             std::size_t);
template bool SolidSolver::latticeKick<false>(Real, std::span<const Vec>, int, std::size_t,
                                              std::size_t);

void SolidSolver::latticePrepare(std::size_t begin, std::size_t end) {
    // F alone (no velocities: any slot)
    const Mat* __restrict stress = p_.stress.data();
    const Real* __restrict mass = p_.mass.data();
    const Real* __restrict volume0 = refVolume_.data();
    Real* __restrict density = p_.density.data();
    PlateLattice& lattice = lattice_;
    lattice_.forEachGradient<false>(
        false, 0, begin, end, [=, &lattice](std::size_t i, const LatticeGradients& F) {
            // ρ = m/(V⁰ J): mass conservation in the reference configuration
            // (SolidPairs::Reference)
            const Real J = F.f00 * F.f11 - F.f01 * F.f10;
            const Real rho = mass[i] / (volume0[i] * J);
            density[i] = rho;
            lattice.setDensity(i, rho);
            // P = J σ F⁻ᵀ = σ cof F, cof F = [[F₁₁, −F₁₀], [−F₀₁, F₀₀]]: no division
            const Mat& s = stress[i];
            lattice.setStress(i, s(0, 0) * F.f11 - s(0, 1) * F.f01,
                              s(0, 1) * F.f00 - s(0, 0) * F.f10, s(1, 0) * F.f11 - s(1, 1) * F.f01,
                              s(1, 1) * F.f00 - s(1, 0) * F.f10);
        });
}

void SolidSolver::latticeAdvance(Real dt, int slot, std::size_t begin, std::size_t end) {
    Mat* __restrict stress = p_.stress.data();
    Real* __restrict stressZZ = p_.stressZZ.data();
    Mat* __restrict strainRate = p_.strainRate.data();
    Mat* __restrict spin = p_.spin.data();
    Vec* __restrict position = p_.position.data();
    const Vec* __restrict velocity = p_.velocity.data();
    const std::uint8_t* __restrict clamped = p_.clamped.data();
    const HookeJaumann& hooke = hooke_;
    PlateLattice& lattice = lattice_;
    lattice_.forEachGradient<true>(
        true, slot, begin, end, [=, &hooke, &lattice](std::size_t i, const LatticeGradients& g) {
            // L = Ḟ F⁻¹ at the mid-step state
            const Real inv = 1.0 / (g.f00 * g.f11 - g.f01 * g.f10);
            const Real i00 = g.f11 * inv, i01 = -g.f01 * inv, i10 = -g.f10 * inv, i11 = g.f00 * inv;
            const Real l00 = g.d00 * i00 + g.d01 * i10, l01 = g.d00 * i01 + g.d01 * i11;
            const Real l10 = g.d10 * i00 + g.d11 * i10, l11 = g.d10 * i01 + g.d11 * i11;
            Mat& D = strainRate[i];
            D(0, 0) = l00;
            D(0, 1) = D(1, 0) = 0.5 * (l01 + l10);
            D(1, 1) = l11;
            Mat& W = spin[i];
            W(0, 0) = W(1, 1) = 0.0;
            W(0, 1) = 0.5 * (l01 - l10);
            W(1, 0) = 0.5 * (l10 - l01);
            Mat& s = stress[i];
            hooke.advance2d(s(0, 0), s(0, 1), s(1, 0), s(1, 1), stressZZ[i], l00, l01, l10, l11,
                            dt);
            // x^{n+1} = x^n + dt v^{n+½} (no XSPH on the lattice); a clamped particle stays.
            Vec& x = position[i];
            const bool moves = clamped[i] == 0;
            const Real x0 = moves ? x[0] + dt * velocity[i][0] : x[0];
            const Real x1 = moves ? x[1] + dt * velocity[i][1] : x[1];
            x[0] = x0;
            x[1] = x1;
            lattice.setPosition(i, x0, x1);
        });
}

} // namespace floe
