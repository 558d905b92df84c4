#pragma once
/// \file RenormalisedGradient.hpp
/// Renormalised SPH gradient, Z19 (14)–(15) (Randles & Libersky 1996; Antuono et al. 2010):
///   ⟨∇f⟩_i^L = L_i Σ_j (f_j − f_i) ∇_i W_ij V_j,  L_i = A_i^{-1},
///   A_i^{αβ} = Σ_j V_j ∂_α W_ij (r_j − r_i)^β.
/// Exact for linear fields wherever L_i is applied.

#include "core/ColouredPairs.hpp"
#include "core/Kernel.hpp"
#include "core/NeighbourList.hpp"
#include "core/Types.hpp"

#include <span>

namespace floe {

/// L_i b_i from the sums A_i and b_i = Σ_j (f_j − f_i) ∇_i W_ij V_j, or b_i where the smallest
/// eigenvalue of A_i is below `minEigenvalue` (for passes that sum A and b themselves).
Vec renormalise(const Mat& A, const Vec& b, Real minEigenvalue);

/// One pair's terms of A and b added to both points, for passes that visit each pair once:
/// r rᵀ is the same from both sides and (f_j − f_i) r_ij = (f_i − f_j) r_ji. `fji` = f_j − f_i,
/// `Fij` = ∂W/∂r / r at the pair's distance, `rij` = x_i − x_j.
inline void addGradientPair(const Vec& rij, Real Fij, Real fji, Real Vi, Real Vj, Mat& Ai, Vec& bi,
                            Mat& Aj, Vec& bj) {
    const Mat rr = rij * rij.transpose();
    Ai.noalias() -= (Vj * Fij) * rr; // ∇_i W ⊗ r_ji = −F r_ij r_ijᵀ
    Aj.noalias() -= (Vi * Fij) * rr;
    const Vec df = (fji * Fij) * rij;
    bi += Vj * df;
    bj += Vi * df;
}

/// Gradient of `f` at every point; `volume[j]` = V_j = m_j/ρ_j. Where the smallest eigenvalue of
/// the symmetric A_i is below `minEigenvalue` (nearly empty or one-sided support), L_i = I.
void renormalisedGradient(std::span<const Vec> position, std::span<const Real> f,
                          std::span<const Real> volume, const NeighbourList& list,
                          const WendlandC2& kernel, Real minEigenvalue, std::span<Vec> gradient);

/// The same gradient with each pair evaluated once and added to both points (`pairs` of the
/// same list); `matrix` and `rhs` are scratch of one entry per point. The sums come in the
/// schedule's order, so the result differs from the above in the last bits only; it is the
/// same for any thread count.
void renormalisedGradient(std::span<const Vec> position, std::span<const Real> f,
                          std::span<const Real> volume, const ColouredPairs& pairs,
                          const WendlandC2& kernel, Real minEigenvalue, std::span<Mat> matrix,
                          std::span<Vec> rhs, std::span<Vec> gradient);

} // namespace floe
