#pragma once
/// \file PlateLattice.hpp
/// The total-Lagrangian solid's reference pairs laid out by lattice slot, for loops that the
/// compiler vectorises across particles (issue 15; docs/PERFORMANCE.md, "The plate lattice").
///
/// Every solid is built from `solid.plate` rectangles (PlateBuilder: a lattice of spacing Δx,
/// x fastest), and with SolidPairs::Reference its pairs never change. Within one rectangle of
/// nx columns the neighbour at lattice offset (a, b) of particle i is particle i + a + b nx,
/// the same index offset for every particle: a "slot". With the fields as arrays of doubles,
/// padded at both ends, and the reference weights g⁰_ij, g⁰_ji per slot (zero where the pair is
/// not in the reference list: at the rectangle's edges, or a diagonal neighbour beyond the
/// support), a pair sum becomes a loop over particles with contiguous loads and no gathers.
///
/// The slot sums add the same terms as SolidSolver's pair-list sums, in another order (the
/// slots' order, not the cell-grid order of the list) and with +0 for the absent pairs, so they
/// agree with them to round-off, not bit for bit. A neighbour that is not in the list still has
/// its fields read (another particle of the array, or the zero padding), multiplied by a zero
/// weight: a non-finite field there can turn a sum NaN that the list would have left finite;
/// the step's watchdog fails either way.
#include "core/Kernel.hpp"
#include "core/NeighbourList.hpp"
#include "core/Types.hpp"

#include <algorithm>
#include <cstddef>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace floe {

/// Monaghan (1992) viscosity constants of the solid (SolidSolver::viscousPi).
struct LatticeViscosity {
    Real alpha = 0.0, beta = 0.0, soundSpeed = 0.0;
};

/// F_i and Ḟ_i of one particle as the lattice's sums give them (row-major entries).
struct LatticeGradients {
    Real f00, f01, f10, f11; ///< F_i
    Real d00, d01, d10, d11; ///< Ḟ_i (zero for a sum of F alone)
};

class PlateLattice {
  public:
    /// Lays out `pairs` (the reference pairs of X, symmetric: (i, j) with (j, i)) and their
    /// weights g⁰_ij (`weight`, per list entry) and g⁰_ji (`weightBack`) by slot, when every
    /// particle belongs to a rectangle of the lattice of spacing dx numbered x fastest and every
    /// pair joins two particles of one rectangle; returns false and holds nothing otherwise
    /// (two plates that touch, a solid not from PlateBuilder).
    bool build(std::span<const Vec> X, const NeighbourList& pairs, std::span<const Vec> weight,
               std::span<const Vec> weightBack, Real dx);
    bool active() const { return !blocks_.empty(); }
    std::size_t size() const { return n_; }
    std::size_t slotCount() const { return slotA_.size(); }
    std::size_t blockCount() const { return blocks_.size(); }
    /// The slots F and Ḟ sum over (gradientSlot_): slotCount() or a smaller compiled count.
    std::size_t gradientSlotCount() const { return gradientSlot_.size(); }

    // Fields, written by particle (by the thread that owns it) and read as neighbours.
    void setPosition(std::size_t i, const Vec& x) {
        cx_[pad_ + i] = x[0];
        cy_[pad_ + i] = x[1];
    }
    void setMidPosition(std::size_t i, const Vec& x) {
        mx_[pad_ + i] = x[0];
        my_[pad_ + i] = x[1];
    }
    /// v^{n+½}: the drift's velocities and those of the momentum sum's viscosity, in one of
    /// two slots (0 or 1). The solid's steps alternate between them, so that a step's opening
    /// kick may write its velocities while another thread's momentum sum of the step before
    /// still reads the other slot (SolidSolver::steps: no barrier between the steps).
    void setVelocity(std::size_t i, const Vec& v, int slot) {
        vx_[slot][pad_ + i] = v[0];
        vy_[slot][pad_ + i] = v[1];
    }
    void setDensity(std::size_t i, Real rho) { rho_[pad_ + i] = rho; }
    /// P_i, the first Piola–Kirchhoff stress.
    void setStress(std::size_t i, const Mat& P) {
        p00_[pad_ + i] = P(0, 0);
        p01_[pad_ + i] = P(0, 1);
        p10_[pad_ + i] = P(1, 0);
        p11_[pad_ + i] = P(1, 1);
    }
    void setPosition(std::size_t i, Real x, Real y) {
        cx_[pad_ + i] = x;
        cy_[pad_ + i] = y;
    }
    void setStress(std::size_t i, Real P00, Real P01, Real P10, Real P11) {
        p00_[pad_ + i] = P00;
        p01_[pad_ + i] = P01;
        p10_[pad_ + i] = P10;
        p11_[pad_ + i] = P11;
    }
    /// m_i and V⁰_i (fixed by the case; set again when the particles are changed).
    void setMassAndVolume(std::size_t i, Real mass, Real volume0) {
        mass_[pad_ + i] = mass;
        vol0_[pad_ + i] = volume0;
    }

    // Pair sums for the particles [begin, end) — in a parallel region, the calling thread's
    // share, the particles its `omp for schedule(static)` loops over all n get, so that such a
    // loop after the sum reads what the sum wrote for its particles without a barrier. No
    // barrier at the end: a loop that reads other particles' results must wait for them.
    /// F_i = Σ_j (x_j − x_i) ⊗ g⁰_ij at the positions of setPosition.
    void deformation(std::span<Mat> F, std::size_t begin, std::size_t end) const;
    /// Ḟ_i = Σ_j (v_j − v_i) ⊗ g⁰_ij (the velocities of `slot`) and F_i at the mid-step
    /// positions (setMidPosition).
    void rates(std::span<Mat> Fdot, std::span<Mat> F, int slot, std::size_t begin,
               std::size_t end) const;
    /// The same sums handed to `sink` instead of stored: for each particle i of [begin, end),
    /// sink(i, F_i, Ḟ_i) with the matrices as LatticeGradients (Ḟ zero without Rates; F at the
    /// mid-step positions when `mid`; Ḟ from the velocities of `slot`). The sink runs inside the
    /// vectorised loop over particles, so what the particle does next (SolidSolver's stress update)
    /// costs no stores and loads of F and Ḟ; it must write particle i's own fields only.
    template <bool Rates, class Sink>
    void forEachGradient(bool mid, int slot, std::size_t begin, std::size_t end,
                         Sink&& sink) const {
        withFixedCount(gradientSlot_.size(), [&](auto fixed) {
            gradientsOf<decltype(fixed)::value, Rates>(mid, slot, begin, end, sink);
        });
    }
    /// The total-Lagrangian momentum with the viscosity of every approaching pair (the terms of
    /// SolidSolver::internalAcceleration with the reference pairs and no artificial stress):
    ///   a_i = Σ_j m_j (−Π_ij ∇_i W_ij) + (1/m_i) Σ_j (V⁰_i P_i g⁰_ij − V⁰_j P_j g⁰_ji),
    /// the viscosity with the velocities of `slot`.
    void momentum(const WendlandC2& kernel, const LatticeViscosity& viscosity,
                  std::span<Vec> acceleration, int slot, std::size_t begin, std::size_t end) const;

  private:
    /// Slot counts with kernels compiled for that count (the others run unvectorised).
    static constexpr std::size_t kFixedSlots[] = {8, 12, 20, 24};
    /// A slot whose g⁰ are all below this fraction of the largest is left out of F and Ḟ: the
    /// slots at exactly the support radius carry g⁰ of 1e-52 (the lattice positions' round-off
    /// in q = r/h just below 2) against 1e2 for a neighbour.
    static constexpr Real kNegligibleWeight = 1.0e-30;
    /// F_i at the end-of-step (`mid` false) or mid-step positions, and with Rates Ḟ_i too,
    /// handed to sink (forEachGradient).
    template <std::size_t FixedS, bool Rates, class Sink>
    void gradientsOf(bool mid, int velocitySlot, std::size_t begin, std::size_t end,
                     Sink& sink) const;
    template <std::size_t FixedS>
    void momentumOf(const WendlandC2& kernel, const LatticeViscosity& viscosity,
                    std::span<Vec> acceleration, int slot, std::size_t begin,
                    std::size_t end) const;
    /// kernel(std::integral_constant<std::size_t, S>) with this lattice's slot count S when it
    /// is one of kFixedSlots, else with 0 (the count read at run time).
    template <class Kernel> void withSlotCount(Kernel&& kernel) const {
        withFixedCount(slotCount(), std::forward<Kernel>(kernel));
    }
    template <class Kernel> static void withFixedCount(std::size_t count, Kernel&& kernel) {
        // The slot counts compiled with a constant count (kFixedSlots), others with a count
        // read at run time (not vectorised by GCC 12: an inner loop of unknown length).
        switch (count) {
        case 8:
            return kernel(std::integral_constant<std::size_t, 8>{});
        case 12:
            return kernel(std::integral_constant<std::size_t, 12>{});
        case 20:
            return kernel(std::integral_constant<std::size_t, 20>{});
        case 24:
            return kernel(std::integral_constant<std::size_t, 24>{});
        default:
            return kernel(std::integral_constant<std::size_t, 0>{});
        }
    }
    struct Block {
        std::size_t first = 0, count = 0;
        std::vector<std::ptrdiff_t> offset;         ///< index offset of each slot, a + b nx
        std::vector<std::ptrdiff_t> gradientOffset; ///< offset of each of gradientSlot_
    };
    /// Each particle's rectangle and its column and row in it (build()).
    struct Cells {
        std::vector<std::size_t> blockOf;
        std::vector<long> column, row;
    };
    // The steps of build(): the rectangles, the lattice offsets of the pairs (the slots), the
    // weights by slot (into gx_ … valid_) and the slots F and Ḟ sum over (gradientSlot_).
    static std::vector<Block> rectangles(std::span<const Vec> X, Real dx, Cells& cells);
    static bool slotOffsets(const NeighbourList& pairs, const Cells& cells,
                            std::vector<std::pair<long, long>>& offsets);
    void layWeights(const NeighbourList& pairs, std::span<const Vec> weight,
                    std::span<const Vec> weightBack, const Cells& cells,
                    const std::vector<std::pair<long, long>>& offsets, std::size_t S);
    void chooseGradientSlots(std::size_t S);
    /// The particles of block b within [begin, end) (an empty range when none).
    static std::pair<std::ptrdiff_t, std::ptrdiff_t> part(const Block& b, std::size_t begin,
                                                          std::size_t end) {
        const std::size_t lo = std::max(b.first, begin);
        const std::size_t hi = std::max(lo, std::min(b.first + b.count, end));
        return {static_cast<std::ptrdiff_t>(lo), static_cast<std::ptrdiff_t>(hi)};
    }
    std::size_t n_ = 0, pad_ = 0;
    std::vector<int> slotA_, slotB_; ///< lattice offset (a, b) of each slot
    std::vector<Block> blocks_;
    // per slot s and particle i, at s n + i: g⁰_ij, g⁰_ji, and 1 where (i, j) is a pair
    std::vector<Real> gx_, gy_, bx_, by_, valid_;
    /// The slots F and Ḟ sum over, ascending: those where some g⁰_ij is not negligible
    /// (kNegligibleWeight; a slot at exactly the support radius carries 1e-52, and the
    /// momentum's viscosity still reads it, at the current distance), padded to a compiled
    /// count with slots whose g⁰ are all negligible or zero.
    std::vector<std::size_t> gradientSlot_;
    // padded fields, at pad_ + i
    std::vector<Real> cx_, cy_, mx_, my_, rho_, p00_, p01_, p10_, p11_, mass_, vol0_;
    std::vector<Real> vx_[2], vy_[2]; ///< by velocity slot (setVelocity)
};

template <std::size_t FixedS, bool Rates, class Sink>
void PlateLattice::gradientsOf(bool mid, int velocitySlot, std::size_t begin, std::size_t end,
                               Sink& sink) const {
    const std::size_t S = FixedS > 0 ? FixedS : gradientSlot_.size(), n = n_;
    const std::size_t* slot = gradientSlot_.data();
    const Real* __restrict x = (mid ? mx_ : cx_).data() + pad_;
    const Real* __restrict y = (mid ? my_ : cy_).data() + pad_;
    const Real* __restrict u = vx_[velocitySlot].data() + pad_;
    const Real* __restrict w = vy_[velocitySlot].data() + pad_;
    const Real* __restrict gx = gx_.data();
    const Real* __restrict gy = gy_.data();
    for (const Block& blk : blocks_) {
        const std::ptrdiff_t* offset = blk.gradientOffset.data();
        const auto [first, last] = part(blk, begin, end);
#pragma omp simd
        for (std::ptrdiff_t i = first; i < last; ++i) {
            Real f00 = 0.0, f01 = 0.0, f10 = 0.0, f11 = 0.0;
            Real d00 = 0.0, d01 = 0.0, d10 = 0.0, d11 = 0.0;
            const Real xi = x[i], yi = y[i];
            const Real ui = Rates ? u[i] : 0.0, wi = Rates ? w[i] : 0.0;
#pragma GCC unroll 24
            for (std::size_t s = 0; s < S; ++s) {
                const std::ptrdiff_t j = i + offset[s];
                const std::size_t e = slot[s] * n + static_cast<std::size_t>(i);
                const Real a = gx[e], b = gy[e];
                const Real ex = x[j] - xi, ey = y[j] - yi;
                f00 += ex * a;
                f01 += ex * b;
                f10 += ey * a;
                f11 += ey * b;
                if constexpr (Rates) {
                    const Real eu = u[j] - ui, ew = w[j] - wi;
                    d00 += eu * a;
                    d01 += eu * b;
                    d10 += ew * a;
                    d11 += ew * b;
                }
            }
            sink(static_cast<std::size_t>(i),
                 LatticeGradients{f00, f01, f10, f11, d00, d01, d10, d11});
        }
    }
}

} // namespace floe
