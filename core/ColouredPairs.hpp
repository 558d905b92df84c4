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

#include <span>

namespace floe {

class ColouredPairs {
  public:
    /// From a self list and the grid it was built on (cell size ≥ the list radius). Reuses its
    /// buffers.
    void build(const CellGrid& grid, const NeighbourList& self);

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
    std::span<const Index> laterOf(std::size_t i) const {
        return {later_.data() + laterStart_[i], later_.data() + laterStart_[i + 1]};
    }
    std::size_t pairCount() const { return later_.size(); }

    /// Calls row(i, laterOf(i)) for every particle i, the rows of one colour's cells shared out
    /// cell by cell among the team inside a parallel region (one barrier per colour), on one
    /// thread outside it; either way every particle receives its pairs in the same order. A row
    /// may sum i's terms locally and add them to i once at its end: that order is fixed too.
    template <class Row> void forEachRow(Row&& row) const {
        for (int c = 0; c < kColours; ++c) {
            const auto cells = cellsOf(c);
            const auto nc = static_cast<std::ptrdiff_t>(cells.size());
#pragma omp for schedule(static)
            for (std::ptrdiff_t k = 0; k < nc; ++k)
                for (Index i : pointsOf(cells[k]))
                    row(static_cast<std::size_t>(i), laterOf(static_cast<std::size_t>(i)));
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
    Field<Index> cells_;
    Field<Index> colourStart_, cursor_;
    Field<Index> order_, cellStart_;
    Field<Index> later_;
    Field<std::size_t> laterStart_;
};

} // namespace floe
