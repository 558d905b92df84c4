#pragma once
/// \file TeamPairList.hpp
/// The solid's neighbour list, built by the threads of the caller's OpenMP parallel region.
/// Same lists, in the same order, as core NeighbourList::buildSelf on the same grid (so every
/// sum over them is unchanged); what differs is who builds them: NeighbourList opens its own
/// parallel region and builds on one thread below 2048 points, which at the solid's few hundred
/// to few thousand particles made the rebuild the serial part of every step. Here the build is
/// one more work-sharing phase of the solver's step, whatever the particle count.

#include "core/CellGrid.hpp"
#include "core/Types.hpp"

#include <span>
#include <vector>

namespace floe {

class TeamPairList {
  public:
    /// Outside any parallel region, before buildSelf(): make room for `threads` builders and
    /// `points` points (allocates only when either grows).
    void prepare(int threads, std::size_t points);

    /// Pairs within `radius` among `points` (i ≠ j), as NeighbourList::buildSelf. `grid` must
    /// have been built on `points` with a cell size ≥ radius. Every thread of the enclosing
    /// parallel region must call it (or one thread outside any region); it ends with a barrier,
    /// so the list is complete for all threads on return.
    void buildSelf(std::span<const Vec> points, const CellGrid& grid, Real radius);

    std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
    std::size_t pairCount() const { return offsets_.empty() ? 0 : offsets_.back(); }
    std::span<const Index> of(std::size_t i) const {
        return {neighbours_.data() + offsets_[i], neighbours_.data() + offsets_[i + 1]};
    }
    const Field<std::size_t>& offsets() const { return offsets_; }
    const Field<Index>& neighbours() const { return neighbours_; }

  private:
    // One cache line each: the threads grow their buffers at the same time, and vector headers
    // packed side by side would bounce one line between the cores on every append.
    struct alignas(64) ThreadPairs {
        Field<Index> pairs;
    };

    Field<std::size_t> offsets_;
    Field<Index> neighbours_;
    std::vector<ThreadPairs> threadPairs_; ///< kept between builds: no allocation once grown
};

} // namespace floe
