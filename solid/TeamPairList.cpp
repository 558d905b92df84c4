#include "solid/TeamPairList.hpp"

#include <omp.h>

#include <cstring>

namespace floe {

void TeamPairList::prepare(int threads, std::size_t points) {
    if (static_cast<int>(threadPairs_.size()) < threads)
        threadPairs_.resize(static_cast<std::size_t>(threads));
    offsets_.resize(points + 1);
    offsets_[0] = 0;
}

void TeamPairList::buildSelf(std::span<const Vec> points, const CellGrid& grid, Real radius) {
    const std::size_t n = points.size();
    const Real r2max = radius * radius;
    // Each thread takes one contiguous block of points, appends their pairs to its own buffer
    // and stores the per-point counts in offsets_[i + 1]; a prefix sum and one copy per thread
    // then give the CSR arrays (the scheme of NeighbourList::buildSelf).
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nth = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t begin = n * t / nth, end = n * (t + 1) / nth;
    Field<Index>& buf = threadPairs_[t].pairs;
    buf.clear();
    for (std::size_t i = begin; i < end; ++i) {
        const Vec xi = points[i];
        const std::size_t before = buf.size();
        // Candidates come in cell order, and in index order within a cell: each list is in
        // the order NeighbourList gives it.
        grid.forEachCandidate(xi, [&](Index j) {
            if ((xi - points[j]).squaredNorm() < r2max && static_cast<std::size_t>(j) != i)
                buf.push_back(j);
        });
        offsets_[i + 1] = buf.size() - before;
    }
#pragma omp barrier
#pragma omp single
    {
        for (std::size_t i = 0; i < n; ++i)
            offsets_[i + 1] += offsets_[i];
        neighbours_.resize(offsets_[n]);
    }
    if (!buf.empty())
        std::memcpy(neighbours_.data() + offsets_[begin], buf.data(), buf.size() * sizeof(Index));
#pragma omp barrier
}

} // namespace floe
