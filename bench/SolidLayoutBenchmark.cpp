/// \file SolidLayoutBenchmark.cpp
/// A layout proposal for the solid's total-Lagrangian pair sums, measured before it was built
/// (issue 15; docs/PERFORMANCE.md, "The peer rebuilt on this host"). solid/PlateLattice is the
/// built version; this stand-alone kernel (y fastest, compile-time offsets, L formed in the
/// pass) stays as the yardstick its `rates` pass is compared with ("The plate lattice"). The kernel
/// is the drift's pass with the reference pairs (SolidSolver::driftRates): for each particle
///   Ḟ_i = Σ_j (v_j − v_i) ⊗ g⁰_ij,  F_i = Σ_j (x_j − x_i) ⊗ g⁰_ij,  L_i = Ḟ_i F_i⁻¹,
/// on the floe_flexure plate's lattice (400 × 4 particles, dx 2.5 mm, the pairs within 2 dx).
///  - layoutCsr: the solver's layout today, a compressed pair list and Eigen 2-vectors per
///    particle (array of structures), one particle at a time;
///  - layoutLatticeOffsets: a plate built on a lattice keeps its reference neighbours at
///    constant index offsets (±1 along a column, ±ny between columns), so with the fields as
///    separate arrays of doubles (padded at both ends) and the weights per slot (zero where a
///    neighbour is missing, at the plate's edges) the loop over particles vectorises with
///    contiguous loads and no gathers.
/// Both compute the same L to round-off (checked: the benchmark fails if they differ by more
/// than 1e-12 relative). Run:
///   build/release/bench/bench_solid_layout --benchmark_repetitions=3
///   --benchmark_report_aggregates_only=true

#include "core/Types.hpp"

#include <Eigen/LU>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

using namespace floe;

namespace {

constexpr int kNx = 400, kNy = 4, kN = kNx * kNy, kSlots = 8, kPad = kNy + 1;
constexpr double kDx = 0.0025;
constexpr int kSlotOffset[kSlots][2] = {{-1, -1}, {-1, 0}, {-1, 1}, {0, -1},
                                        {0, 1},   {1, -1}, {1, 0},  {1, 1}};

/// The plate, slightly perturbed (so that F is not the identity), its reference pairs in CSR
/// order and in lattice slots.
struct Plate {
    std::vector<Vec> x, v;
    std::vector<int> offsets, neighbours;
    std::vector<Vec> weight;            // g⁰_ij per CSR entry
    std::vector<double> X, Y, U, W;     // padded fields
    std::vector<double> slotGx, slotGy; // g⁰ per slot, slot-major
    int slotIndexOffset[kSlots];

    Plate() : x(kN), v(kN), offsets(kN + 1, 0) {
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u(-1e-5, 1e-5);
        for (int i = 0; i < kNx; ++i)
            for (int j = 0; j < kNy; ++j) {
                const int k = i * kNy + j;
                x[k] = Vec(i * kDx + u(rng), j * kDx + u(rng));
                v[k] = Vec(u(rng), u(rng));
            }
        for (int a = 0; a < kN; ++a) {
            const int ia = a / kNy;
            for (int b = std::max(0, (ia - 2) * kNy); b < std::min(kN, (ia + 3) * kNy); ++b) {
                if (a == b || (x[a] - x[b]).norm() >= 1.99 * kDx) continue;
                neighbours.push_back(b);
                weight.push_back((x[b] - x[a]) * 1.0e3); // any fixed weights will do
            }
            offsets[a + 1] = static_cast<int>(neighbours.size());
        }
        X.assign(kN + 2 * kPad, 0.0);
        Y = U = W = X;
        for (int i = 0; i < kN; ++i) {
            X[kPad + i] = x[i][0];
            Y[kPad + i] = x[i][1];
            U[kPad + i] = v[i][0];
            W[kPad + i] = v[i][1];
        }
        slotGx.assign(static_cast<std::size_t>(kSlots) * kN, 0.0);
        slotGy = slotGx;
        for (int s = 0; s < kSlots; ++s)
            slotIndexOffset[s] = kSlotOffset[s][0] * kNy + kSlotOffset[s][1];
        for (int a = 0; a < kN; ++a)
            for (int k = offsets[a]; k < offsets[a + 1]; ++k) {
                const int b = neighbours[k];
                for (int s = 0; s < kSlots; ++s)
                    if (b / kNy - a / kNy == kSlotOffset[s][0] &&
                        b % kNy - a % kNy == kSlotOffset[s][1]) {
                        slotGx[s * kN + a] = weight[k][0];
                        slotGy[s * kN + a] = weight[k][1];
                    }
            }
    }

    void csr(std::vector<Mat>& L) const {
        for (int i = 0; i < kN; ++i) {
            Mat Fdot = Mat::Zero(), F = Mat::Zero();
            const Vec xi = x[i], vi = v[i];
            for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
                const int j = neighbours[k];
                Fdot.noalias() += (v[j] - vi) * weight[k].transpose();
                F.noalias() += (x[j] - xi) * weight[k].transpose();
            }
            L[i] = Fdot * F.inverse();
        }
    }

    void lattice(std::vector<double>& L) const {
        const double* __restrict px = X.data() + kPad;
        const double* __restrict py = Y.data() + kPad;
        const double* __restrict pu = U.data() + kPad;
        const double* __restrict pw = W.data() + kPad;
        const double* __restrict gx = slotGx.data();
        const double* __restrict gy = slotGy.data();
        double* __restrict out = L.data();
        int o[kSlots];
        std::copy(slotIndexOffset, slotIndexOffset + kSlots, o);
#pragma omp simd
        for (int i = 0; i < kN; ++i) {
            double f00 = 0, f01 = 0, f10 = 0, f11 = 0, d00 = 0, d01 = 0, d10 = 0, d11 = 0;
            const double xi = px[i], yi = py[i], ui = pu[i], wi = pw[i];
            for (int s = 0; s < kSlots; ++s) {
                const int j = i + o[s];
                const double a = gx[s * kN + i], b = gy[s * kN + i];
                const double ex = px[j] - xi, ey = py[j] - yi, eu = pu[j] - ui, ew = pw[j] - wi;
                f00 += ex * a;
                f01 += ex * b;
                f10 += ey * a;
                f11 += ey * b;
                d00 += eu * a;
                d01 += eu * b;
                d10 += ew * a;
                d11 += ew * b;
            }
            const double inv = 1.0 / (f00 * f11 - f01 * f10);
            const double i00 = f11 * inv, i01 = -f01 * inv, i10 = -f10 * inv, i11 = f00 * inv;
            out[4 * i] = d00 * i00 + d01 * i10;
            out[4 * i + 1] = d00 * i01 + d01 * i11;
            out[4 * i + 2] = d10 * i00 + d11 * i10;
            out[4 * i + 3] = d10 * i01 + d11 * i11;
        }
    }
};

void checkSame(const Plate& p) {
    std::vector<Mat> a(kN);
    std::vector<double> b(4 * kN);
    p.csr(a);
    p.lattice(b);
    for (int i = 0; i < kN; ++i)
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c) {
                const double x = a[i](r, c), y = b[4 * i + 2 * r + c];
                if (!(std::abs(x - y) <= 1e-12 * (std::abs(x) + 1e-30) + 1e-300))
                    throw std::runtime_error("the two layouts disagree");
            }
}

void layoutCsr(benchmark::State& state) {
    const Plate p;
    checkSame(p);
    std::vector<Mat> L(kN);
    for (auto _ : state) {
        p.csr(L);
        benchmark::DoNotOptimize(L.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kN);
    state.counters["pairs_per_particle"] =
        static_cast<double>(p.neighbours.size()) / static_cast<double>(kN);
}

void layoutLatticeOffsets(benchmark::State& state) {
    const Plate p;
    checkSame(p);
    std::vector<double> L(4 * kN);
    for (auto _ : state) {
        p.lattice(L);
        benchmark::DoNotOptimize(L.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kN);
    state.counters["slots_per_particle"] = kSlots;
}

} // namespace

BENCHMARK(layoutCsr)->MinTime(1.0);
BENCHMARK(layoutLatticeOffsets)->MinTime(1.0);
BENCHMARK_MAIN();
