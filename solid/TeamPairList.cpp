#include "solid/TeamPairList.hpp"

#include <omp.h>

#include <algorithm>

namespace floe {

void TeamPairList::prepare(int threads, std::size_t points) {
    if (static_cast<int>(threadPairs_.size()) < threads)
        threadPairs_.resize(static_cast<std::size_t>(threads));
    start_.resize(points);
    lists_.resize(points);
}

void TeamPairList::buildSelf(std::span<const Vec> points, const CellGrid& grid, Real radius,
                             bool byIndex) {
    const std::size_t n = points.size();
    const Real r2max = radius * radius;
    Field<Index>& buf = threadPairs_[static_cast<std::size_t>(omp_get_thread_num())].pairs;
    // Every candidate is written and the count advances only for the accepted ones (no branch
    // to mispredict), so the buffer keeps room for one point's worth of candidates, n, beyond
    // what is used; it grows rarely, and never once the lists' total has settled.
    std::size_t used = 0;
    // schedule(static) gives each thread one contiguous block [first, last).
    std::size_t first = n, last = n;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
        if (first == n) first = i;
        last = i + 1;
        if (buf.size() < used + n) buf.resize(2 * (used + n));
        Index* out = buf.data();
        const Vec xi = points[i];
        start_[i] = used;
        // Candidates come in cell order, and in index order within a cell: each list is in
        // the order NeighbourList gives it.
        grid.forEachCandidate(xi, [&](Index j) {
            out[used] = j;
            used += static_cast<std::size_t>((xi - points[j]).squaredNorm() < r2max) &
                    static_cast<std::size_t>(static_cast<std::size_t>(j) != i);
        });
        if (byIndex) std::sort(out + start_[i], out + used);
    }
    // The buffer has stopped growing: the lists can point into it.
    for (std::size_t i = first; i < last; ++i) {
        const std::size_t end = i + 1 < last ? start_[i + 1] : used;
        lists_[i] = std::span<const Index>(buf.data() + start_[i], end - start_[i]);
    }
}

std::size_t TeamPairList::pairCount() const {
    std::size_t count = 0;
    for (const auto& list : lists_)
        count += list.size();
    return count;
}

} // namespace floe
