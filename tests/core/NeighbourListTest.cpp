#include "core/NeighbourList.hpp"
#include "core/CellGrid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

using namespace floe;

namespace {
std::vector<Vec> randomCloud(std::size_t n, Real extent, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-extent, extent);
    std::vector<Vec> pts(n);
    for (Vec& p : pts)
        for (int d = 0; d < kDim; ++d)
            p[d] = u(rng);
    return pts;
}

std::set<std::pair<Index, Index>> pairsOf(const NeighbourList& list) {
    std::set<std::pair<Index, Index>> s;
    for (std::size_t i = 0; i < list.size(); ++i)
        for (Index j : list.of(i))
            s.emplace(static_cast<Index>(i), j);
    return s;
}
} // namespace

TEST(NeighbourList, SelfEqualsBruteForce) {
    const auto pts = randomCloud(3000, 1.0, 7);
    const Real radius = 0.08;
    CellGrid grid;
    grid.build(pts, radius);
    NeighbourList list;
    list.buildSelf(pts, grid, radius);
    std::set<std::pair<Index, Index>> brute;
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t j = 0; j < pts.size(); ++j)
            if (i != j && (pts[i] - pts[j]).squaredNorm() < radius * radius)
                brute.emplace(static_cast<Index>(i), static_cast<Index>(j));
    EXPECT_GT(brute.size(), 1000u);
    EXPECT_EQ(pairsOf(list), brute);
    EXPECT_EQ(list.pairCount(), brute.size());
}

TEST(NeighbourList, LaterListIsTheSelfListsLaterNeighboursInItsOrder) {
    // ColouredPairs' rows, hence every sum of the half pair loops, follow the list's order:
    // the later list must hold exactly the self list's j > i, in the same order.
    const auto pts = randomCloud(3000, 1.0, 11);
    const Real radius = 0.08;
    CellGrid grid;
    grid.build(pts, radius);
    NeighbourList self, later;
    self.buildSelf(pts, grid, radius);
    later.buildLater(pts, grid, radius);
    ASSERT_EQ(later.size(), self.size());
    EXPECT_EQ(2 * later.pairCount(), self.pairCount());
    for (std::size_t i = 0; i < self.size(); ++i) {
        std::vector<Index> expected;
        for (Index j : self.of(i))
            if (static_cast<std::size_t>(j) > i) expected.push_back(j);
        const auto got = later.of(i);
        ASSERT_EQ(std::vector<Index>(got.begin(), got.end()), expected) << "row " << i;
    }
}

TEST(NeighbourList, CrossAndTransposeEqualBruteForce) {
    const auto a = randomCloud(1500, 1.0, 11);
    const auto b = randomCloud(900, 1.2, 13); // partly outside a's box
    const Real radius = 0.1;
    CellGrid gridB;
    gridB.build(b, radius);
    NeighbourList ab;
    ab.buildCross(a, b, gridB, radius);
    std::set<std::pair<Index, Index>> brute, bruteT;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j)
            if ((a[i] - b[j]).squaredNorm() < radius * radius) {
                brute.emplace(static_cast<Index>(i), static_cast<Index>(j));
                bruteT.emplace(static_cast<Index>(j), static_cast<Index>(i));
            }
    EXPECT_GT(brute.size(), 500u);
    EXPECT_EQ(pairsOf(ab), brute);
    NeighbourList ba;
    ba.transposeOf(ab, b.size());
    EXPECT_EQ(ba.size(), b.size());
    EXPECT_EQ(pairsOf(ba), bruteT);
}

TEST(NeighbourList, RebuildReusesBuffersAndHandlesEmptySets) {
    auto pts = randomCloud(500, 0.5, 3);
    CellGrid grid;
    NeighbourList list;
    grid.build(pts, 0.1);
    list.buildSelf(pts, grid, 0.1);
    const auto first = pairsOf(list);
    grid.build(pts, 0.1);
    list.buildSelf(pts, grid, 0.1);
    EXPECT_EQ(pairsOf(list), first);
    std::vector<Vec> none;
    CellGrid emptyGrid;
    emptyGrid.build(none, 0.1);
    NeighbourList cross;
    cross.buildCross(pts, none, emptyGrid, 0.1);
    EXPECT_EQ(cross.size(), pts.size());
    EXPECT_EQ(cross.pairCount(), 0u);
}

TEST(CellGrid, RefusesRunawayParticles) {
    std::vector<Vec> pts(2, Vec::Zero());
    pts[1][0] = 1.0e9;
    CellGrid grid;
    EXPECT_THROW(grid.build(pts, 0.01), std::runtime_error);
}

TEST(CellGrid, RefusesNaNPositions) {
    // A NaN among finite points: cwiseMin/cwiseMax would hide it from a bounds-only check.
    std::vector<Vec> pts(3, Vec::Zero());
    pts[1][0] = std::numeric_limits<Real>::quiet_NaN();
    pts[2][0] = 1.0;
    CellGrid grid;
    EXPECT_THROW(grid.build(pts, 0.1), std::runtime_error);
}
