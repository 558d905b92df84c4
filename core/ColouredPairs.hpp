#pragma once
/// \file ColouredPairs.hpp
/// Every unordered pair of a self neighbour list once, scheduled so that a pair loop that
/// writes to both particles of a pair runs in parallel without atomics and adds into each
/// particle in one fixed order, whatever the thread count (issue 15, "the fluid: each pair is
/// evaluated twice").
///
/// The pairs (i, j), j > i, are grouped by the cell of i in the grid the list was built on. The
/// list radius is at most the cell size, so j lies in one of the 3^d cells around i's. Cells
/// are coloured by (c_x mod 3, c_y mod 3[, c_z mod 3]): two different cells of one colour are
/// at least three cells apart along some axis, so the particles they write to (their own and
/// their neighbour cells') are disjoint, and the cells of one colour can be processed at once.
/// A particle receives contributions only from the 3^d cells around its own, which all have
/// different colours; the colours are processed in a fixed order and each cell's pairs in list
/// order, so every particle's sum is taken in one order that depends on the positions the list
/// was built at, not on the threads.

#include "core/CellGrid.hpp"
#include "core/NeighbourList.hpp"
#include "core/Types.hpp"

#include <omp.h>

#include <algorithm>
#include <span>

namespace floe {

class ColouredPairs {
  public:
    /// The pairs within `radius` among `points`, on `grid` built over them (cell size ≥
    /// radius): the neighbours j > i of each i in the order a self list holds them
    /// (NeighbourList::buildLater), so the sums are taken in the self list's order. The pairs
    /// are held here only, once; buffers are reused between builds.
    void build(const CellGrid& grid, std::span<const Vec> points, Real radius);

    static constexpr int kColours = kDim == 2 ? 9 : 27;
    /// The non-empty cells of colour k, in increasing cell index.
    std::span<const Index> cellsOf(int colour) const {
        return {cells_.data() + colourStart_[colour], cells_.data() + colourStart_[colour + 1]};
    }
    /// The particles of cell c, in the grid's order.
    std::span<const Index> pointsOf(Index cell) const {
        return {order_.data() + cellStart_[cell], order_.data() + cellStart_[cell + 1]};
    }
    /// The neighbours j > i of particle i, in the self list's order.
    std::span<const Index> laterOf(std::size_t i) const { return later_.of(i); }
    std::size_t pairCount() const { return later_.pairCount(); }
    /// The pairs as a list of later neighbours (for memory and pair counts).
    const NeighbourList& laterList() const { return later_; }

    /// Calls row(i, laterOf(i)) for every particle i. Inside a parallel region the cells of one
    /// colour are shared out among the team in contiguous runs of about equal work (pairs plus
    /// one per particle: a tank's surface and empty rows would leave a split by cell count
    /// unbalanced), with one barrier per colour; outside a region one thread does all. Either
    /// way every particle receives its pairs in the same order (a cell's pairs are never split),
    /// so a row may sum i's terms locally and add them to i once at its end.
    template <class Row> void forEachRow(Row&& row) const {
        const int team = omp_get_num_threads(), me = omp_get_thread_num();
        for (int c = 0; c < kColours; ++c) {
            const Index first = colourStart_[c], last = colourStart_[c + 1];
            for (Index k = splitOf(me, team, first, last), end = splitOf(me + 1, team, first, last);
                 k < end; ++k)
                for (Index i : pointsOf(cells_[k]))
                    row(static_cast<std::size_t>(i), laterOf(static_cast<std::size_t>(i)));
#pragma omp barrier
        }
    }
    /// Calls f(i, j) once for every pair, in forEachRow's order.
    template <class F> void forEachPair(F&& f) const {
        forEachRow([&](std::size_t i, std::span<const Index> later) {
            for (Index j : later)
                f(i, static_cast<std::size_t>(j));
        });
    }

  private:
    /// The first cell (index into cells_) of member `part` of a team of `team` in a colour's
    /// run [first, last): the cell boundary nearest to part/team of the colour's work, so
    /// that each member's share is within one cell's work of an even split.
    Index splitOf(int part, int team, Index first, Index last) const {
        if (part <= 0) return first;
        if (part >= team) return last;
        const std::size_t base = workBefore_[first];
        const std::size_t target = base + (workBefore_[last] - base) *
                                              static_cast<std::size_t>(part) /
                                              static_cast<std::size_t>(team);
        // the first cell boundary at or past the target, or the one before it if nearer
        auto k = static_cast<Index>(
            std::lower_bound(workBefore_.begin() + first, workBefore_.begin() + last, target) -
            workBefore_.begin());
        if (k > first && target - workBefore_[k - 1] < workBefore_[k] - target) --k;
        return k;
    }

    Field<Index> cells_;
    Field<std::size_t> workBefore_; ///< work of cells_[0 .. k) (pairs + points), k ≤ size
    Field<Index> colourStart_, cursor_;
    Field<Index> order_, cellStart_;
    NeighbourList later_; ///< each i's neighbours j > i
};

} // namespace floe
