#include "coupling/schemes/FluidSampling.hpp"

#include <cmath>

namespace floe {

void sampleFluid(std::span<const Vec> points, const FluidParticles& fluid, const TaitEos& eos,
                 const WendlandC2& kernel, CellGrid& grid, std::span<FluidSample> out,
                 std::span<const Vec> frontOf) {
    const bool sided = !frontOf.empty();
    for (auto& s : out)
        s = FluidSample{};
    if (points.empty()) return;
    const Real support = kernel.support();
    const Real support2 = support * support;
    grid.build(points, support);
    // One pass over the fluid, scattering into the (few) points near each particle: the points
    // are the solid's surface, so most fluid particles find no candidate cell.
    for (std::size_t b = 0; b < fluid.size(); ++b) {
        const Vec xb = fluid.position[b];
        const Real rho = fluid.density[b];
        bool any = false;
        Real p = 0.0, V = 0.0;
        grid.forEachCandidate(xb, [&](Index k) {
            const Vec r = points[static_cast<std::size_t>(k)] - xb;
            const Real r2 = r.squaredNorm();
            if (r2 >= support2) return;
            if (sided && r.dot(frontOf[static_cast<std::size_t>(k)]) > 0.0) return; // behind
            if (!any) {
                p = eos.pressure(rho);
                V = fluid.mass[b] / rho;
                any = true;
            }
            const Real W = kernel.W(std::sqrt(r2));
            FluidSample& s = out[static_cast<std::size_t>(k)];
            s.sumW += W;
            s.sumVpW += V * p * W;
            s.sumPW += p * W;
            s.sumRhoRW += (rho * W) * r;
        });
    }
}

} // namespace floe
