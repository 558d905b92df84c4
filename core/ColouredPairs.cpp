#include "core/ColouredPairs.hpp"

#include <stdexcept>

namespace floe {

void ColouredPairs::build(const CellGrid& grid, std::span<const Vec> points, Real radius) {
    if (grid.order().size() != points.size())
        throw std::invalid_argument("ColouredPairs: the grid is of another set of points");
    later_.buildLater(points, grid, radius);
    order_.assign(grid.order().begin(), grid.order().end());
    cellStart_.assign(grid.cellStart().begin(), grid.cellStart().end());
    // Non-empty cells by colour (counting sort, increasing cell index within a colour).
    const IVec dims = grid.dims();
    const std::size_t cellCount = grid.cellCount();
    auto colourOf = [&](std::size_t cell) {
        int colour = 0, weight = 1;
        std::size_t rest = cell;
        for (int d = 0; d < kDim; ++d) {
            const auto extent = static_cast<std::size_t>(dims[d]);
            colour += weight * static_cast<int>((rest % extent) % 3);
            rest /= extent;
            weight *= 3;
        }
        return colour;
    };
    colourStart_.assign(kColours + 1, 0);
    for (std::size_t c = 0; c < cellCount; ++c)
        if (cellStart_[c + 1] > cellStart_[c]) ++colourStart_[colourOf(c) + 1];
    for (int k = 0; k < kColours; ++k)
        colourStart_[k + 1] += colourStart_[k];
    cells_.resize(static_cast<std::size_t>(colourStart_[kColours]));
    cursor_.assign(colourStart_.begin(), colourStart_.end() - 1);
    for (std::size_t c = 0; c < cellCount; ++c)
        if (cellStart_[c + 1] > cellStart_[c])
            cells_[cursor_[colourOf(c)]++] = static_cast<Index>(c);
    // The work before each cell in that order, to share a colour's cells out evenly.
    workBefore_.resize(cells_.size() + 1);
    workBefore_[0] = 0;
    for (std::size_t k = 0; k < cells_.size(); ++k) {
        std::size_t work = 0;
        for (Index i : pointsOf(cells_[k]))
            work += 1 + laterOf(static_cast<std::size_t>(i)).size();
        workBefore_[k + 1] = workBefore_[k] + work;
    }
}

} // namespace floe
