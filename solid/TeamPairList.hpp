#pragma once
/// \file TeamPairList.hpp
/// The solid's neighbour list, built by the threads of the caller's OpenMP parallel region.
/// Same lists, in the same order, as core NeighbourList::buildSelf on the same grid (so every
/// sum over them is unchanged); what differs is who builds them and where they live.
/// NeighbourList opens its own parallel region, builds on one thread below 2048 points and
/// gathers the lists into one array behind barriers. Here each thread builds the lists of the
/// points it gets in a schedule(static) loop over all points and keeps them in its own buffer:
/// the solver's later schedule(static) loops over the same points, in the same parallel
/// region, give each thread the same points (OpenMP guarantees it), so each thread reads only
/// the lists it built, and the build needs no barrier at all.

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

    /// Pairs within `radius` among `points` (i ≠ j), as NeighbourList::buildSelf, or, with
    /// `byIndex`, each list sorted by index (an order that does not depend on the grid). `grid`
    /// must have been built on `points` with a cell size ≥ radius. Every thread of the
    /// enclosing parallel region calls it (or one thread outside any region); it ends without
    /// a barrier: on return a thread may read the lists of the points a schedule(static) loop
    /// over all points gives it, and after the next barrier every list.
    void buildSelf(std::span<const Vec> points, const CellGrid& grid, Real radius,
                   bool byIndex = false);

    std::size_t size() const { return lists_.size(); }
    std::span<const Index> of(std::size_t i) const { return lists_[i]; }
    /// Number of (i, j) entries, for diagnostics (sums the list lengths).
    std::size_t pairCount() const;

  private:
    // One cache line each: the threads grow their buffers at the same time, and vector headers
    // packed side by side would bounce one line between the cores on every append.
    struct alignas(64) ThreadPairs {
        Field<Index> pairs;
    };

    std::vector<ThreadPairs> threadPairs_; ///< kept between builds: no allocation once grown
    Field<std::size_t> start_;             ///< where each list starts in its thread's buffer
    Field<std::span<const Index>> lists_;
};

} // namespace floe
