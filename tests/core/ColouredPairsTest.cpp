#include "core/ColouredPairs.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <random>
#include <set>
#include <span>
#include <utility>
#include <vector>

using namespace floe;

namespace {
struct Cloud {
    Field<Vec> x;
    CellGrid grid;
    NeighbourList list;
    ColouredPairs pairs;
};

// A jittered lattice with a hole and a few loose points, so that cells hold 0 to many points.
Cloud makeCloud(Real radius) {
    Cloud c;
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> jitter(-0.3, 0.3);
    const Real dx = 0.01;
    for (int j = 0; j < 23; ++j)
        for (int i = 0; i < 31; ++i) {
            if (i > 10 && i < 16 && j > 5 && j < 12) continue;
            Vec p = Vec::Zero();
            p[0] = (i + jitter(rng)) * dx;
            p[kUp] = (j + jitter(rng)) * dx;
            c.x.push_back(p);
        }
    for (int k = 0; k < 5; ++k) {
        Vec p = Vec::Constant(0.5 + 0.05 * k);
        c.x.push_back(p);
    }
    c.grid.build(c.x, radius);
    c.list.buildSelf(c.x, c.grid, radius); // the reference the pairs are checked against
    c.pairs.build(c.grid, c.x, radius);
    return c;
}
} // namespace

TEST(ColouredPairs, HoldsEveryPairOfTheListOnce) {
    const Cloud c = makeCloud(0.026);
    std::set<std::pair<Index, Index>> fromList, fromPairs;
    for (std::size_t i = 0; i < c.list.size(); ++i)
        for (Index j : c.list.of(i))
            fromList.insert({std::min<Index>(static_cast<Index>(i), j),
                             std::max<Index>(static_cast<Index>(i), j)});
    std::size_t calls = 0;
    c.pairs.forEachPair([&](std::size_t i, std::size_t j) {
        EXPECT_LT(i, j);
        fromPairs.insert({static_cast<Index>(i), static_cast<Index>(j)});
        ++calls;
    });
    EXPECT_EQ(calls, fromList.size()); // no pair twice
    EXPECT_EQ(fromPairs, fromList);
    EXPECT_EQ(c.pairs.pairCount(), fromList.size());
    EXPECT_GT(calls, 1000u);
    // Each row in the self list's order, which the half loops' sums follow.
    for (std::size_t i = 0; i < c.list.size(); ++i) {
        std::vector<Index> later;
        for (Index j : c.list.of(i))
            if (static_cast<std::size_t>(j) > i) later.push_back(j);
        const auto row = c.pairs.laterOf(i);
        EXPECT_EQ(std::vector<Index>(row.begin(), row.end()), later) << "row " << i;
    }
}

TEST(ColouredPairs, CellsOfOneColourWriteToDisjointPoints) {
    const Cloud c = makeCloud(0.026);
    std::size_t cellsSeen = 0;
    for (int colour = 0; colour < ColouredPairs::kColours; ++colour) {
        std::vector<int> writer(c.x.size(), -1);
        for (Index cell : c.pairs.cellsOf(colour)) {
            ++cellsSeen;
            for (Index i : c.pairs.pointsOf(cell)) {
                std::vector<Index> touched{i};
                for (Index j : c.pairs.laterOf(static_cast<std::size_t>(i)))
                    touched.push_back(j);
                for (Index k : touched) {
                    EXPECT_TRUE(writer[k] == -1 || writer[k] == cell)
                        << "point " << k << " written by cells " << writer[k] << " and " << cell
                        << " of colour " << colour;
                    writer[k] = cell;
                }
            }
        }
    }
    std::size_t nonEmpty = 0;
    for (std::size_t cell = 0; cell < c.grid.cellCount(); ++cell)
        nonEmpty += c.grid.cellStart()[cell + 1] > c.grid.cellStart()[cell];
    EXPECT_EQ(cellsSeen, nonEmpty);
}

TEST(ColouredPairs, EachPointSeesItsPairsInTheSameOrderForAnyTeam) {
    const Cloud c = makeCloud(0.026);
    // Per point, the sequence of partners as the pairs reach it.
    auto sequence = [&](int threads) {
        std::vector<std::vector<Index>> seen(c.x.size());
#pragma omp parallel num_threads(threads)
        c.pairs.forEachPair([&](std::size_t i, std::size_t j) {
            seen[i].push_back(static_cast<Index>(j));
            seen[j].push_back(static_cast<Index>(i));
        });
        return seen;
    };
    const auto one = sequence(1);
    EXPECT_EQ(sequence(2), one);
    EXPECT_EQ(sequence(3), one);
}

TEST(ColouredPairs, RejectsAGridOfAnotherSet) {
    Cloud c = makeCloud(0.026);
    CellGrid other;
    Field<Vec> few(3, Vec::Zero());
    other.build(few, 0.026);
    ColouredPairs p;
    EXPECT_THROW(p.build(other, c.x, 0.026), std::invalid_argument);
}

TEST(ColouredPairs, SharesEachColourOutByWorkNotByCells) {
    // A tank: dense water in the lower half of the grid, a sparse spray above it. Split by cell
    // count, the member that gets the upper cells would idle at every colour's barrier.
    Cloud c;
    const Real dx = 0.01;
    for (int j = 0; j < 40; ++j)
        for (int i = 0; i < 60; ++i) {
            if (j >= 20 && (i % 7 != 0 || j % 5 != 0)) continue;
            Vec p = Vec::Zero();
            p[0] = (i + 0.1 * (j % 3)) * dx;
            p[kUp] = j * dx;
            c.x.push_back(p);
        }
    c.grid.build(c.x, 0.026);
    c.list.buildSelf(c.x, c.grid, 0.026);
    c.pairs.build(c.grid, c.x, 0.026);
    const int kTeam = 2;
    std::vector<std::vector<std::size_t>> work(ColouredPairs::kColours,
                                               std::vector<std::size_t>(kTeam, 0));
    // Each member's work per colour (pairs + points, as the split counts it); a row's colour is
    // its cell's.
    std::vector<int> colourOfPoint(c.x.size(), -1);
    for (int colour = 0; colour < ColouredPairs::kColours; ++colour)
        for (Index cell : c.pairs.cellsOf(colour))
            for (Index i : c.pairs.pointsOf(cell))
                colourOfPoint[i] = colour;
    int team = 0;
#pragma omp parallel num_threads(kTeam)
    {
#pragma omp single
        team = omp_get_num_threads();
        const int me = omp_get_thread_num();
        c.pairs.forEachRow([&](std::size_t i, std::span<const Index> later) {
            work[colourOfPoint[i]][me] += 1 + later.size();
        });
    }
    ASSERT_EQ(team, kTeam);
    std::size_t total = 0;
    for (int colour = 0; colour < ColouredPairs::kColours; ++colour) {
        std::size_t largestCell = 0;
        for (Index cell : c.pairs.cellsOf(colour)) {
            std::size_t w = 0;
            for (Index i : c.pairs.pointsOf(cell))
                w += 1 + c.pairs.laterOf(static_cast<std::size_t>(i)).size();
            largestCell = std::max(largestCell, w);
        }
        const std::size_t a = work[colour][0], b = work[colour][1];
        total += a + b;
        EXPECT_LE(a > b ? a - b : b - a, largestCell)
            << "colour " << colour << ": " << a << " against " << b;
    }
    EXPECT_EQ(total, c.x.size() + c.pairs.pairCount());
}
