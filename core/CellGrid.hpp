#pragma once
/// \file CellGrid.hpp
/// Uniform cell grid over a point set, sorted by cell (counting sort) so that the points of one
/// cell are a contiguous range of `order()`. Cell size ≥ the search radius, so a query visits
/// the 3^d cells around a point.

#include "core/Types.hpp"

#include <span>

namespace floe {

class CellGrid {
  public:
    /// Sort `points` into cells of edge `cellSize`. Reuses its buffers: after the first build of
    /// a given size it allocates nothing.
    void build(std::span<const Vec> points, Real cellSize);

    Real cellSize() const { return cellSize_; }
    std::size_t cellCount() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }
    /// Point indices in cell order.
    const Field<Index>& order() const { return order_; }
    /// Linear cell index of every point (valid after build).
    const Field<Index>& cellOf() const { return cellOf_; }
    /// Cells along each axis; linear index = x + dims_x (y + dims_y z).
    const IVec& dims() const { return dims_; }
    /// Start of each cell's range in order() (size cellCount() + 1).
    const Field<Index>& cellStart() const { return cellStart_; }

    /// Call f(j) for every point j of the grid in the 3^d cells around x (a superset of the
    /// points within cellSize of x).
    template <class F> void forEachCandidate(const Vec& x, F&& f) const {
        if (order_.empty()) return;
        IVec c = cellCoord(x);
        IVec lo, hi;
        for (int d = 0; d < kDim; ++d) {
            lo[d] = std::max(c[d] - 1, 0);
            hi[d] = std::min(c[d] + 1, dims_[d] - 1);
            if (lo[d] > hi[d]) return; // x is more than a cell outside the grid
        }
        if constexpr (kDim == 2) {
            for (int cy = lo[1]; cy <= hi[1]; ++cy) {
                // cells of one row are consecutive: one contiguous range per row
                const std::size_t first = static_cast<std::size_t>(cy) * dims_[0] + lo[0];
                const std::size_t last = static_cast<std::size_t>(cy) * dims_[0] + hi[0];
                for (Index k = cellStart_[first]; k < cellStart_[last + 1]; ++k)
                    f(order_[k]);
            }
        } else {
            for (int cz = lo[2]; cz <= hi[2]; ++cz)
                for (int cy = lo[1]; cy <= hi[1]; ++cy) {
                    const std::size_t row =
                        (static_cast<std::size_t>(cz) * dims_[1] + cy) * dims_[0];
                    for (Index k = cellStart_[row + lo[0]]; k < cellStart_[row + hi[0] + 1]; ++k)
                        f(order_[k]);
                }
        }
    }

  private:
    IVec cellCoord(const Vec& x) const {
        IVec c;
        for (int d = 0; d < kDim; ++d) {
            const Real s = (x[d] - origin_[d]) * invCell_;
            // clamp far-away queries to just outside the grid so that they find nothing
            c[d] = s < -2.0 ? -2
                            : (s > dims_[d] + 1.0 ? dims_[d] + 1 : static_cast<int>(std::floor(s)));
        }
        return c;
    }

    Real cellSize_ = 0.0;
    Real invCell_ = 0.0;
    Vec origin_ = Vec::Zero();
    IVec dims_ = IVec::Zero();
    Field<Index> cellStart_; ///< size cellCount + 1
    Field<Index> order_;
    Field<Index> cellOf_;
};

} // namespace floe
