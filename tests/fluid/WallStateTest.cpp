#include "fluid/WallState.hpp"

#include "fluid/Eos.hpp"

#include <gtest/gtest.h>

using namespace floe;

namespace {
/// For each dummy, its fluid neighbours within the kernel's support.
NeighbourList dummyToFluid(const std::vector<Vec>& xw, const std::vector<Vec>& xf,
                           const WendlandC2& kernel) {
    CellGrid grid;
    grid.build(xf, kernel.support());
    NeighbourList wf;
    wf.buildCross(xw, xf, grid, kernel.support());
    return wf;
}
} // namespace

TEST(AdamiExtrapolation, ExactForHydrostaticField) {
    // Fluid above y = 0 in hydrostatic equilibrium p = ρ g (H − y) with the matching Tait
    // density; dummies in three layers below. Z19 (23) must give p_w = ρ g (H − y_w) to the
    // accuracy of ρ's variation (ρ varies by < 0.1 % here, so tolerance 0.2 % of ρ g H).
    const Real dx = 0.01, H = 0.3, g = 9.81;
    const TaitEos eos(1000.0, 10.0 * std::sqrt(g * H));
    std::vector<Vec> xf, xw;
    std::vector<Real> pf, rhof;
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 40; ++i) {
            Vec p = Vec::Zero();
            p[0] = (i + 0.5) * dx;
            p[kUp] = (j + 0.5) * dx;
            xf.push_back(p);
            pf.push_back(1000.0 * g * (H - p[kUp]));
            rhof.push_back(eos.density(pf.back()));
        }
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 40; ++i) {
            Vec p = Vec::Zero();
            p[0] = (i + 0.5) * dx;
            p[kUp] = -(j + 0.5) * dx;
            xw.push_back(p);
        }
    const WendlandC2 kernel(1.3 * dx);
    const NeighbourList wf = dummyToFluid(xw, xf, kernel);
    Vec gravity = Vec::Zero();
    gravity[kUp] = -g;
    std::vector<Vec> aw(xw.size(), Vec::Zero());
    std::vector<Real> pw(xw.size());
    extrapolateAdamiPressure({xw, aw, xf, pf, rhof, wf, kernel, gravity}, pw);
    // Layers deeper than the support see no fluid (and are seen by none): skip them.
    int checked = 0;
    for (std::size_t w = 0; w < xw.size(); ++w) {
        if (wf.of(w).empty()) continue;
        const Real exact = 1000.0 * g * (H - xw[w][kUp]);
        EXPECT_NEAR(pw[w], exact, 2e-3 * 1000.0 * g * H) << "dummy " << w;
        ++checked;
    }
    EXPECT_GE(checked, 80);
    // An accelerating wall (a = −g upward: free fall) feels no hydrostatic gradient term.
    std::vector<Vec> afall(xw.size(), gravity);
    extrapolateAdamiPressure({xw, afall, xf, pf, rhof, wf, kernel, gravity}, pw);
    for (std::size_t w = 0; w < xw.size(); ++w)
        EXPECT_LT(pw[w], 1000.0 * g * H);
}

TEST(AdamiExtrapolation, ZeroWithoutFluidNeighbours) {
    std::vector<Vec> xf(1, Vec::Zero()), xw(1, Vec::Constant(1.0));
    std::vector<Real> pf = {100.0}, rhof = {1000.0}, pw = {42.0};
    std::vector<Vec> aw(1, Vec::Zero());
    const WendlandC2 kernel(0.01);
    CellGrid grid;
    grid.build(xf, kernel.support());
    NeighbourList wf;
    wf.buildCross(xw, xf, grid, kernel.support());
    extrapolateAdamiPressure({xw, aw, xf, pf, rhof, wf, kernel, Vec::Zero()}, pw);
    EXPECT_EQ(pw[0], 0.0);
}

TEST(AdamiExtrapolation, TwoSidedDummiesReadEachSideFromItsOwnFluid) {
    // A plate two dummies thick (x in [−dx, dx]) with still fluid at 1000 Pa on its left and
    // 0 Pa on its right, no gravity; the kernel (2h = 3dx) reaches through the plate. With
    // normals (−x on the left layer, +x on the right) each dummy's front pressure comes from
    // the fluid its face looks at and its back pressure from the other side, exactly here
    // because each side's pressure is uniform. Without normals every dummy mixes the two.
    const Real dx = 0.01, pLeft = 1000.0;
    std::vector<Vec> xf, xw, nw;
    std::vector<Real> pf, rhof;
    for (int j = 0; j < 10; ++j) {
        for (int i = 0; i < 4; ++i)
            for (int side : {-1, 1}) {
                Vec p = Vec::Zero();
                p[0] = side * (dx + (i + 0.5) * dx);
                p[kUp] = (j + 0.5) * dx;
                xf.push_back(p);
                pf.push_back(side < 0 ? pLeft : 0.0);
                rhof.push_back(1000.0);
            }
        for (int side : {-1, 1}) {
            Vec p = Vec::Zero(), n = Vec::Zero();
            p[0] = side * 0.5 * dx;
            p[kUp] = (j + 0.5) * dx;
            n[0] = side;
            xw.push_back(p);
            nw.push_back(n);
        }
    }
    const WendlandC2 kernel(1.5 * dx);
    const NeighbourList wf = dummyToFluid(xw, xf, kernel);
    std::vector<Vec> aw(xw.size(), Vec::Zero());
    std::vector<Real> front(xw.size()), back(xw.size()), mixed(xw.size());
    extrapolateAdamiPressure({xw, aw, xf, pf, rhof, wf, kernel, Vec::Zero(), nw}, front, back);
    extrapolateAdamiPressure({xw, aw, xf, pf, rhof, wf, kernel, Vec::Zero()}, mixed);
    for (std::size_t w = 0; w < xw.size(); ++w) {
        const bool leftLayer = xw[w][0] < 0.0;
        EXPECT_NEAR(front[w], leftLayer ? pLeft : 0.0, 1e-9) << w;
        EXPECT_NEAR(back[w], leftLayer ? 0.0 : pLeft, 1e-9) << w;
        EXPECT_GT(mixed[w], 0.05 * pLeft) << w;
        EXPECT_LT(mixed[w], 0.95 * pLeft) << w;
    }
}
