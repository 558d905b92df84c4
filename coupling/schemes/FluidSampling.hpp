#pragma once
/// \file FluidSampling.hpp
/// Kernel sums of the fluid at arbitrary points: the interface points of Antoci 2007 and the
/// surface points of He 2017. The fluid is searched with a grid over the points, built here,
/// so that the sums never depend on neighbour lists built before a fluid step (the fluid
/// store may be re-sorted at the end of a step).

#include "core/CellGrid.hpp"
#include "core/Kernel.hpp"
#include "core/Types.hpp"
#include "fluid/Eos.hpp"
#include "fluid/FluidParticles.hpp"

#include <span>

namespace floe {

/// Sums over the fluid particles b within the kernel support of one point x.
struct FluidSample {
    Real sumW = 0.0;            ///< Σ_b W(|x − r_b|)
    Real sumVpW = 0.0;          ///< Σ_b V_b p_b W
    Real sumPW = 0.0;           ///< Σ_b p_b W
    Vec sumRhoRW = Vec::Zero(); ///< Σ_b ρ_b (x − r_b) W
};

/// Fill `out[k]` for every `points[k]`. The fluid pressure is taken from the EOS at the current
/// density (the stored pressure may predate the last density update), V_b = m_b/ρ_b.
/// With `frontOf` (one outward normal per point), only the fluid in front of each point,
/// (r_b − x_k)·n_k ≥ 0, is summed: a point on one face of a solid thinner than the kernel's
/// reach then does not read the fluid on the other face.
void sampleFluid(std::span<const Vec> points, const FluidParticles& fluid, const TaitEos& eos,
                 const WendlandC2& kernel, CellGrid& grid, std::span<FluidSample> out,
                 std::span<const Vec> frontOf = {});

} // namespace floe
