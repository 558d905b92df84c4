#pragma once
/// \file NeighbourList.hpp
/// Compact (CSR) neighbour lists: for every point i of a "target" set, the indices j of the
/// points of a "source" set within a radius. A self list excludes i itself and holds both (i,j)
/// and (j,i), so per-particle loops run in parallel without atomics.

#include "core/CellGrid.hpp"
#include "core/Types.hpp"

#include <span>
#include <vector>

namespace floe {

class NeighbourList {
  public:
    /// Pairs within `radius` among `points` (i ≠ j). `grid` must have been built on `points`
    /// with a cell size ≥ radius.
    void buildSelf(std::span<const Vec> points, const CellGrid& grid, Real radius);
    /// buildSelf's list with only the neighbours j > i of each i (each pair once, as
    /// ColouredPairs takes them): the same entries in the same order, for half the distance
    /// checks and half the memory.
    void buildLater(std::span<const Vec> points, const CellGrid& grid, Real radius);
    /// For each target point, the source points (grid built on `sources`) within `radius`.
    void buildCross(std::span<const Vec> targets, std::span<const Vec> sources,
                    const CellGrid& sourceGrid, Real radius);
    /// The transpose: for each source point, the target points that list it.
    void transposeOf(const NeighbourList& other, std::size_t sourceCount);

    std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
    std::size_t pairCount() const { return offsets_.empty() ? 0 : offsets_.back(); }
    std::span<const Index> of(std::size_t i) const {
        return {neighbours_.data() + offsets_[i], neighbours_.data() + offsets_[i + 1]};
    }
    const Field<std::size_t>& offsets() const { return offsets_; }
    const Field<Index>& neighbours() const { return neighbours_; }

  private:
    template <class Accept>
    void buildImpl(std::span<const Vec> targets, std::span<const Vec> sources, const CellGrid& grid,
                   Real radius, Accept accept);

    Field<std::size_t> offsets_;
    Field<Index> neighbours_;
    std::vector<Field<Index>> threadBuffers_; ///< reused between builds
    Field<std::size_t> threadBegin_;
};

} // namespace floe
