#include "fluid/RenormalisedGradient.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace floe {

Vec renormalise(const Mat& A, const Vec& b, Real minEigenvalue) {
    // A is symmetric by construction; its smallest eigenvalue decides whether to renormalise.
    Real lambdaMin;
    if constexpr (kDim == 2) {
        const Real tr = A(0, 0) + A(1, 1);
        const Real det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
        lambdaMin = 0.5 * tr - std::sqrt(std::max(0.25 * tr * tr - det, 0.0));
    } else {
        Eigen::SelfAdjointEigenSolver<Mat> es;
        es.computeDirect(A, Eigen::EigenvaluesOnly);
        lambdaMin = es.eigenvalues()[0];
    }
    return lambdaMin >= minEigenvalue ? Vec(A.inverse() * b) : b;
}

void renormalisedGradient(std::span<const Vec> position, std::span<const Real> f,
                          std::span<const Real> volume, const NeighbourList& list,
                          const WendlandC2& kernel, Real minEigenvalue, std::span<Vec> gradient) {
    const auto n = static_cast<std::ptrdiff_t>(position.size());
    const Real support2 = kernel.support() * kernel.support();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Vec xi = position[i];
        const Real fi = f[i];
        Mat A = Mat::Zero();
        Vec b = Vec::Zero();
        for (Index j : list.of(static_cast<std::size_t>(i))) {
            const Vec rij = xi - position[j];
            const Real r2 = rij.squaredNorm();
            if (r2 >= support2) continue; // lists may carry a skin
            const Real Fij = kernel.dWdrOverR(std::sqrt(r2));
            const Real Vj = volume[j];
            A.noalias() -= (Vj * Fij) * (rij * rij.transpose()); // ∇_i W ⊗ r_ji = −F r_ij r_ijᵀ
            b += ((f[j] - fi) * Vj * Fij) * rij;
        }
        gradient[i] = renormalise(A, b, minEigenvalue);
    }
}

void renormalisedGradient(std::span<const Vec> position, std::span<const Real> f,
                          std::span<const Real> volume, const ColouredPairs& pairs,
                          const WendlandC2& kernel, Real minEigenvalue, std::span<Mat> matrix,
                          std::span<Vec> rhs, std::span<Vec> gradient) {
    const auto n = static_cast<std::ptrdiff_t>(position.size());
    const Real support2 = kernel.support() * kernel.support();
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            matrix[i].setZero();
            rhs[i].setZero();
        }
        // Pair (i, j) by addGradientPair: i's terms are summed in registers and added once, j's
        // go straight to its entry.
        pairs.forEachRow([&](std::size_t i, std::span<const Index> later) {
            // The inputs as restrict pointers and the kernel as a local copy: j's sums are
            // stores of doubles, which the compiler must otherwise assume may change the
            // kernel's constants or the spans, and reload them for every pair.
            const Vec* __restrict x = position.data();
            const Real* __restrict fv = f.data();
            const Real* __restrict vol = volume.data();
            Mat* __restrict mat = matrix.data();
            Vec* __restrict rh = rhs.data();
            const WendlandC2 W = kernel;
            const Real cut2 = support2;
            const Vec xi = x[i];
            const Real fi = fv[i], Vi = vol[i];
            Mat A = Mat::Zero();
            Vec b = Vec::Zero();
            for (Index jj : later) {
                const auto j = static_cast<std::size_t>(jj);
                const Vec rij = xi - x[j];
                const Real r2 = rij.squaredNorm();
                if (r2 >= cut2) continue;
                addGradientPair(rij, W.dWdrOverR(std::sqrt(r2)), fv[j] - fi, Vi, vol[j], A, b,
                                mat[j], rh[j]);
            }
            mat[i] += A;
            rh[i] += b;
        });
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            gradient[i] = renormalise(matrix[i], rhs[i], minEigenvalue);
    }
}

} // namespace floe
