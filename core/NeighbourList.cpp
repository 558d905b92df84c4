#include "core/NeighbourList.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>

namespace floe {

template <class Accept>
void NeighbourList::buildImpl(std::span<const Vec> targets, std::span<const Vec> sources,
                              const CellGrid& grid, Real radius, Accept accept) {
    const std::size_t n = targets.size();
    offsets_.resize(n + 1);
    offsets_[0] = 0;
    // Small sets are built by one thread: starting a team costs more than it saves.
    const int nt = n < 2048 ? 1 : omp_get_max_threads();
    if (static_cast<int>(threadBuffers_.size()) < nt) threadBuffers_.resize(nt);
    threadBegin_.assign(static_cast<std::size_t>(nt) + 1, 0);
    const Real r2max = radius * radius;

    // Each thread takes one contiguous block of targets, appends its pairs to its own buffer
    // (capacity kept between builds), and stores per-target counts in offsets_[i + 1]; a prefix
    // sum and one copy per thread then give the CSR arrays.
#pragma omp parallel num_threads(nt)
    {
        const int t = omp_get_thread_num();
        const int nth = omp_get_num_threads();
        const std::size_t begin = n * t / nth, end = n * (t + 1) / nth;
        // Every candidate is written and the count advances only for the accepted ones (no
        // branch to mispredict: about half the candidates fail the distance test, at random),
        // so the buffer keeps room for one target's worth of candidates (at most all the
        // sources) beyond what is used; it grows rarely, and never once the lists have settled.
        Field<Index>& buf = threadBuffers_[t];
        const std::size_t room = sources.size();
        std::size_t used = 0;
        for (std::size_t i = begin; i < end; ++i) {
            if (buf.size() < used + room) buf.resize(2 * (used + room));
            Index* out = buf.data();
            const Vec xi = targets[i];
            const std::size_t before = used;
            // Candidates come in cell order, and in index order within a cell, so each list's
            // order (hence every summation order) is the same whatever the thread count.
            grid.forEachCandidate(xi, [&](Index j) {
                out[used] = j;
                used += static_cast<std::size_t>(accept(i, j)) &
                        static_cast<std::size_t>((xi - sources[j]).squaredNorm() < r2max);
            });
            offsets_[i + 1] = used - before;
        }
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t i = 0; i < n; ++i)
                offsets_[i + 1] += offsets_[i];
            neighbours_.resize(offsets_[n]);
        }
        if (used > 0)
            std::memcpy(neighbours_.data() + offsets_[begin], buf.data(), used * sizeof(Index));
    }
}

void NeighbourList::buildSelf(std::span<const Vec> points, const CellGrid& grid, Real radius) {
    buildImpl(points, points, grid, radius,
              [](std::size_t i, Index j) { return static_cast<std::size_t>(j) != i; });
}

void NeighbourList::buildLater(std::span<const Vec> points, const CellGrid& grid, Real radius) {
    buildImpl(points, points, grid, radius,
              [](std::size_t i, Index j) { return static_cast<std::size_t>(j) > i; });
}

void NeighbourList::buildCross(std::span<const Vec> targets, std::span<const Vec> sources,
                               const CellGrid& sourceGrid, Real radius) {
    buildImpl(targets, sources, sourceGrid, radius, [](std::size_t, Index) { return true; });
}

void NeighbourList::transposeOf(const NeighbourList& other, std::size_t sourceCount) {
    offsets_.assign(sourceCount + 1, 0);
    for (Index j : other.neighbours_)
        ++offsets_[static_cast<std::size_t>(j) + 1];
    for (std::size_t s = 0; s < sourceCount; ++s)
        offsets_[s + 1] += offsets_[s];
    neighbours_.resize(offsets_[sourceCount]);
    threadBegin_.assign(offsets_.begin(), offsets_.end() - 1); // cursors
    for (std::size_t i = 0; i < other.size(); ++i)
        for (Index j : other.of(i))
            neighbours_[threadBegin_[j]++] = static_cast<Index>(i);
}

} // namespace floe
