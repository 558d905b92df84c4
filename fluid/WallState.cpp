#include "fluid/WallState.hpp"

#include <stdexcept>

namespace floe {

namespace {
/// The sums of Z19 (23) over one side's fluid.
struct AdamiSums {
    Real sumW = 0.0, sumPW = 0.0;
    Vec sumRhoRW = Vec::Zero();
    void add(Real W, Real p, Real rho, const Vec& rwf) {
        sumW += W;
        sumPW += p * W;
        sumRhoRW += (rho * W) * rwf;
    }
    /// Z19 (23): the dummy's own acceleration enters through (g − a_w).
    Real pressure(const Vec& gMinusA) const {
        return sumW > 0.0 ? (sumPW + gMinusA.dot(sumRhoRW)) / sumW : 0.0;
    }
};
} // namespace

void extrapolateAdamiPressure(const AdamiInputs& in, std::span<Real> dummyPressure,
                              std::span<Real> backPressure) {
    const auto n = static_cast<std::ptrdiff_t>(in.dummyPosition.size());
    const bool sided = !in.dummyNormal.empty();
    if (sided && (in.dummyNormal.size() != in.dummyPosition.size() ||
                  backPressure.size() != in.dummyPosition.size()))
        throw std::invalid_argument("extrapolateAdamiPressure: normals or back pressures have "
                                    "the wrong size");
    const Real support2 = in.kernel.support() * in.kernel.support();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < n; ++w) {
        const Vec xw = in.dummyPosition[w];
        AdamiSums front, back;
        for (Index f : in.dummyToFluid.of(static_cast<std::size_t>(w))) {
            const Vec rwf = xw - in.fluidPosition[f];
            const Real r2 = rwf.squaredNorm();
            if (r2 >= support2) continue; // lists may carry a skin
            const Real W = in.kernel.W(std::sqrt(r2));
            // In front when (x_f − x_w)·n_w ≥ 0, i.e. r_wf·n_w ≤ 0.
            AdamiSums& side = (sided && rwf.dot(in.dummyNormal[w]) > 0.0) ? back : front;
            side.add(W, in.fluidPressure[f], in.fluidDensity[f], rwf);
        }
        const Vec gMinusA = in.gravity - in.dummyAcceleration[w];
        dummyPressure[w] = front.pressure(gMinusA);
        if (sided) backPressure[w] = back.pressure(gMinusA);
    }
}

} // namespace floe
