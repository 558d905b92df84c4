#include "solid/PlateLattice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <type_traits>
#include <utility>

namespace floe {

bool PlateLattice::build(std::span<const Vec> X, const NeighbourList& pairs,
                         std::span<const Vec> weight, std::span<const Vec> weightBack, Real dx) {
    *this = PlateLattice{};
    const std::size_t n = X.size();
    if (n == 0 || pairs.size() != n || weight.size() != pairs.pairCount() ||
        weightBack.size() != pairs.pairCount() || !(dx > 0.0))
        return false;
    Cells cells;
    std::vector<Block> blocks = rectangles(X, dx, cells);
    std::vector<std::pair<long, long>> offsets;
    if (!slotOffsets(pairs, cells, offsets)) return false;
    // The kernels are compiled for a few slot counts (kFixedSlots): the real slots come first,
    // then slots of offset (0, 0) with zero weights up to the next such count.
    std::size_t S = offsets.size();
    for (std::size_t fixed : kFixedSlots)
        if (fixed >= S) {
            S = fixed;
            break;
        }
    const std::size_t realSlots = offsets.size();
    std::size_t pad = 0;
    for (Block& b : blocks) {
        const std::ptrdiff_t nx = b.offset[0];
        b.offset.resize(S);
        for (std::size_t s = 0; s < realSlots; ++s) {
            b.offset[s] = offsets[s].second + offsets[s].first * nx;
            pad = std::max(pad, static_cast<std::size_t>(std::abs(b.offset[s])));
        }
    }
    layWeights(pairs, weight, weightBack, cells, offsets, S);
    n_ = n;
    pad_ = pad;
    slotA_.assign(S, 0);
    slotB_.assign(S, 0);
    for (std::size_t s = 0; s < realSlots; ++s) {
        slotA_[s] = static_cast<int>(offsets[s].second);
        slotB_[s] = static_cast<int>(offsets[s].first);
    }
    chooseGradientSlots(S);
    for (Block& b : blocks) {
        b.gradientOffset.clear();
        for (std::size_t s : gradientSlot_)
            b.gradientOffset.push_back(b.offset[s]);
    }
    blocks_ = std::move(blocks);
    for (std::vector<Real>* f : {&cx_, &cy_, &mx_, &my_, &vx_[0], &vy_[0], &vx_[1], &vy_[1], &rho_,
                                 &p00_, &p01_, &p10_, &p11_, &mass_, &vol0_})
        f->assign(n + 2 * pad, 0.0);
    return true;
}

std::vector<PlateLattice::Block> PlateLattice::rectangles(std::span<const Vec> X, Real dx,
                                                          Cells& cells) {
    // Runs of particles on one row at dx apart (x fastest), then whole rows of the same length
    // dx above one another. Each block's offset holds its row length for now.
    const std::size_t n = X.size();
    const Real tol = 1.0e-6 * dx;
    auto at = [&](std::size_t k, Real x, Real y) {
        return std::abs(X[k][0] - x) <= tol && std::abs(X[k][1] - y) <= tol;
    };
    std::vector<Block> blocks;
    cells.blockOf.assign(n, 0);
    cells.column.assign(n, 0);
    cells.row.assign(n, 0);
    for (std::size_t first = 0; first < n;) {
        const Real x0 = X[first][0], y0 = X[first][1];
        std::size_t nx = 1;
        while (first + nx < n && at(first + nx, x0 + static_cast<Real>(nx) * dx, y0))
            ++nx;
        std::size_t ny = 1;
        for (;; ++ny) {
            const std::size_t start = first + ny * nx;
            if (start + nx > n) break;
            bool whole = true;
            for (std::size_t c = 0; c < nx && whole; ++c)
                whole =
                    at(start + c, x0 + static_cast<Real>(c) * dx, y0 + static_cast<Real>(ny) * dx);
            if (!whole) break;
        }
        Block b;
        b.first = first;
        b.count = nx * ny;
        for (std::size_t k = 0; k < b.count; ++k) {
            cells.blockOf[first + k] = blocks.size();
            cells.column[first + k] = static_cast<long>(k % nx);
            cells.row[first + k] = static_cast<long>(k / nx);
        }
        b.offset.assign(1, static_cast<std::ptrdiff_t>(nx));
        blocks.push_back(std::move(b));
        first += nx * ny;
    }
    return blocks;
}

bool PlateLattice::slotOffsets(const NeighbourList& pairs, const Cells& cells,
                               std::vector<std::pair<long, long>>& offsets) {
    // Every lattice offset (rows, columns) a pair has, sorted rows first; false when a pair
    // joins two rectangles or there is no pair at all (isolated particles: nothing to gain).
    offsets.clear();
    for (std::size_t i = 0; i < pairs.size(); ++i)
        for (Index j : pairs.of(i)) {
            const std::size_t js = static_cast<std::size_t>(j);
            if (cells.blockOf[js] != cells.blockOf[i]) return false;
            offsets.emplace_back(cells.row[js] - cells.row[i], cells.column[js] - cells.column[i]);
        }
    std::sort(offsets.begin(), offsets.end());
    offsets.erase(std::unique(offsets.begin(), offsets.end()), offsets.end());
    return !offsets.empty();
}

void PlateLattice::layWeights(const NeighbourList& pairs, std::span<const Vec> weight,
                              std::span<const Vec> weightBack, const Cells& cells,
                              const std::vector<std::pair<long, long>>& offsets, std::size_t S) {
    // g⁰_ij and g⁰_ji of each list entry at its slot s, s n + i; zero where there is no pair.
    const std::size_t n = pairs.size();
    gx_.assign(S * n, 0.0);
    gy_ = bx_ = by_ = valid_ = gx_;
    for (std::size_t i = 0; i < n; ++i) {
        const auto list = pairs.of(i);
        const std::size_t k0 = pairs.offsets()[i];
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::size_t js = static_cast<std::size_t>(list[k]);
            const std::pair<long, long> ab(cells.row[js] - cells.row[i],
                                           cells.column[js] - cells.column[i]);
            const std::size_t s = static_cast<std::size_t>(
                std::lower_bound(offsets.begin(), offsets.end(), ab) - offsets.begin());
            const std::size_t e = s * n + i;
            gx_[e] = weight[k0 + k][0];
            gy_[e] = weight[k0 + k][1];
            bx_[e] = weightBack[k0 + k][0];
            by_[e] = weightBack[k0 + k][1];
            valid_[e] = 1.0;
        }
    }
}

void PlateLattice::chooseGradientSlots(std::size_t S) {
    // The slots of F and Ḟ: a slot whose g⁰ are all negligible (kNegligibleWeight) adds
    // terms below the last bit of any sum that is not itself within 1e-30 of zero, so leaving
    // it out gives the same F (floe_flexure's probes and snapshots equal to the bit over
    // 66 000 sub-steps) with a third less work on a plate whose lists reach the support
    // radius (the floe plate at h_s = dx_s: 8 of 12 slots). The momentum keeps every slot:
    // its viscosity is evaluated at the current distance, which falls inside the support.
    const std::size_t n = n_;
    Real largest = 0.0;
    for (std::size_t e = 0; e < S * n; ++e)
        largest = std::max({largest, std::abs(gx_[e]), std::abs(gy_[e])});
    std::vector<std::size_t> used, unused;
    for (std::size_t s = 0; s < S; ++s) {
        bool any = false;
        for (std::size_t i = 0; i < n && !any; ++i)
            any = std::abs(gx_[s * n + i]) > kNegligibleWeight * largest ||
                  std::abs(gy_[s * n + i]) > kNegligibleWeight * largest;
        (any ? used : unused).push_back(s);
    }
    std::size_t G = used.size();
    for (std::size_t fixed : kFixedSlots)
        if (fixed >= G) {
            G = fixed;
            break;
        }
    if (G >= S || used.empty()) { // no smaller compiled count: every slot
        G = S;
        used.resize(S);
        for (std::size_t s = 0; s < S; ++s)
            used[s] = s;
    }
    gradientSlot_ = used;
    for (std::size_t k = 0; gradientSlot_.size() < G; ++k)
        gradientSlot_.push_back(unused[k]); // negligible or zero weights
}

template <std::size_t FixedS>
void PlateLattice::momentumOf(const WendlandC2& kernel, const LatticeViscosity& viscosity,
                              std::span<Vec> acceleration, int slot, std::size_t begin,
                              std::size_t end) const {
    const std::size_t S = FixedS > 0 ? FixedS : slotCount(), n = n_;
    const Real* __restrict x = cx_.data() + pad_;
    const Real* __restrict y = cy_.data() + pad_;
    const Real* __restrict u = vx_[slot].data() + pad_;
    const Real* __restrict w = vy_[slot].data() + pad_;
    const Real* __restrict rho = rho_.data() + pad_;
    const Real* __restrict m = mass_.data() + pad_;
    const Real* __restrict V0 = vol0_.data() + pad_;
    const Real* __restrict P00 = p00_.data() + pad_;
    const Real* __restrict P01 = p01_.data() + pad_;
    const Real* __restrict P10 = p10_.data() + pad_;
    const Real* __restrict P11 = p11_.data() + pad_;
    const Real* __restrict gx = gx_.data();
    const Real* __restrict gy = gy_.data();
    const Real* __restrict bx = bx_.data();
    const Real* __restrict by = by_.data();
    const Real* __restrict valid = valid_.data();
    Vec* __restrict out = acceleration.data();
    const Real h = kernel.h(), eta2 = 0.01 * h * h;
    const Real alphaC = viscosity.alpha * viscosity.soundSpeed, beta = viscosity.beta;
    for (const Block& blk : blocks_) {
        const std::ptrdiff_t* offset = blk.offset.data();
        const auto [first, last] = part(blk, begin, end);
#pragma omp simd
        for (std::ptrdiff_t i = first; i < last; ++i) {
            const Real xi = x[i], yi = y[i], ui = u[i], wi = w[i], rhoi = rho[i], Vi = V0[i];
            const Real q00 = P00[i], q01 = P01[i], q10 = P10[i], q11 = P11[i];
            Real ax = 0.0, ay = 0.0, fx = 0.0, fy = 0.0;
#pragma GCC unroll 24
            for (std::size_t s = 0; s < S; ++s) {
                const std::ptrdiff_t j = i + offset[s];
                const std::size_t e = s * n + static_cast<std::size_t>(i);
                // Monaghan (1992) viscosity on approaching pairs (NUMERICS §2):
                // −Π_ij ∇_i W_ij, Π = (−α c μ + β μ²)/ρ̄, μ = h v_ij·r_ij / (r² + 0.01 h²).
                const Real rx = xi - x[j], ry = yi - y[j];
                const Real vr = (ui - u[j]) * rx + (wi - w[j]) * ry;
                const Real r2 = rx * rx + ry * ry;
                const Real dw = kernel.dWdrOverR(std::sqrt(r2));
                const Real mu = h * vr / (r2 + eta2);
                const Real Pi = (-alphaC * mu + beta * mu * mu) / (0.5 * (rhoi + rho[j]));
                const bool approaching = (vr < 0.0) & (valid[e] != 0.0);
                const Real c = approaching ? -Pi * dw * m[j] : 0.0;
                ax += c * rx;
                ay += c * ry;
                // V⁰_i P_i g⁰_ij − V⁰_j P_j g⁰_ji (MomentumForm::TotalLagrangian)
                const Real a = gx[e], b = gy[e], a2 = bx[e], b2 = by[e];
                fx += Vi * (q00 * a + q01 * b) - V0[j] * (P00[j] * a2 + P01[j] * b2);
                fy += Vi * (q10 * a + q11 * b) - V0[j] * (P10[j] * a2 + P11[j] * b2);
            }
            Vec& ai = out[i];
            ai[0] = ax + fx / m[i];
            ai[1] = ay + fy / m[i];
        }
    }
}

void PlateLattice::deformation(std::span<Mat> F, std::size_t begin, std::size_t end) const {
    Mat* __restrict out = F.data();
    forEachGradient<false>(false, 0, begin, end, [out](std::size_t i, const LatticeGradients& g) {
        Mat& Fi = out[i];
        Fi(0, 0) = g.f00;
        Fi(0, 1) = g.f01;
        Fi(1, 0) = g.f10;
        Fi(1, 1) = g.f11;
    });
}

void PlateLattice::rates(std::span<Mat> Fdot, std::span<Mat> F, int slot, std::size_t begin,
                         std::size_t end) const {
    Mat* __restrict outF = F.data();
    Mat* __restrict outD = Fdot.data();
    forEachGradient<true>(true, slot, begin, end,
                          [outF, outD](std::size_t i, const LatticeGradients& g) {
                              Mat& Fi = outF[i];
                              Fi(0, 0) = g.f00;
                              Fi(0, 1) = g.f01;
                              Fi(1, 0) = g.f10;
                              Fi(1, 1) = g.f11;
                              Mat& Di = outD[i];
                              Di(0, 0) = g.d00;
                              Di(0, 1) = g.d01;
                              Di(1, 0) = g.d10;
                              Di(1, 1) = g.d11;
                          });
}

void PlateLattice::momentum(const WendlandC2& kernel, const LatticeViscosity& viscosity,
                            std::span<Vec> acceleration, int slot, std::size_t begin,
                            std::size_t end) const {
    withSlotCount([&](auto S) {
        momentumOf<decltype(S)::value>(kernel, viscosity, acceleration, slot, begin, end);
    });
}

} // namespace floe
