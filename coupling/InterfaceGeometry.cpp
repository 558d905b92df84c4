#include "coupling/InterfaceGeometry.hpp"

#include "core/CellGrid.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace floe {

InterfaceGeometry::InterfaceGeometry(std::span<const Vec> reference, Real dx) : dx_(dx) {
    if constexpr (kDim != 2) {
        throw InputError("interface geometry (Antoci 2007, He 2017 schemes): 2-D only");
    } else {
        const std::size_t n = reference.size();
        if (!(dx > 0.0)) throw InputError("interface geometry: the solid spacing must be positive");
        CellGrid grid;
        grid.build(reference, 1.5 * dx);
        const Real tol2 = 0.0625 * dx * dx; // a lattice neighbour is within dx/4 of its site
        auto hasParticleAt = [&](const Vec& x) {
            bool found = false;
            grid.forEachCandidate(x, [&](Index j) {
                if ((reference[static_cast<std::size_t>(j)] - x).squaredNorm() < tol2) found = true;
            });
            return found;
        };
        Vec centroid = Vec::Zero();
        for (const Vec& x : reference)
            centroid += x;
        centroid /= static_cast<Real>(n);
        for (std::size_t i = 0; i < n; ++i) {
            bool surface = false;
            for (int d = 0; d < kDim && !surface; ++d)
                for (Real s : {-1.0, 1.0}) {
                    Vec y = reference[i];
                    y[d] += s * dx;
                    if (!hasParticleAt(y)) surface = true;
                }
            if (surface) loop_.push_back(static_cast<Index>(i));
        }
        if (loop_.size() < 3)
            throw InputError(
                "interface geometry: the solid has fewer than three surface particles");
        auto angle = [&](Index i) {
            const Vec r = reference[static_cast<std::size_t>(i)] - centroid;
            return std::atan2(r[1], r[0]);
        };
        std::sort(loop_.begin(), loop_.end(),
                  [&](Index a, Index b) { return angle(a) < angle(b); });
        // A convex lattice body's surface is a loop of steps of dx (or dx√2 at corners).
        const std::size_t m = loop_.size();
        for (std::size_t k = 0; k < m; ++k) {
            const Real step = (reference[static_cast<std::size_t>(loop_[(k + 1) % m])] -
                               reference[static_cast<std::size_t>(loop_[k])])
                                  .norm();
            if (step > 1.5 * dx)
                throw InputError("interface geometry: the solid's surface is not a simple loop "
                                 "of lattice steps (a gap of " +
                                 std::to_string(step / dx) +
                                 " spacings); Antoci 2007 and He 2017 need a convex body");
        }
        surfaceOf_.assign(n, 0);
        depth_.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            Real best = std::numeric_limits<Real>::max();
            for (std::size_t k = 0; k < m; ++k) {
                const Real d2 =
                    (reference[i] - reference[static_cast<std::size_t>(loop_[k])]).squaredNorm();
                if (d2 < best) {
                    best = d2;
                    surfaceOf_[i] = static_cast<Index>(k);
                }
            }
            depth_[i] = static_cast<Index>(std::lround(std::sqrt(best) / dx));
        }
        normal_.resize(m);
        length_.resize(m);
        update(reference);
        oppositeOf_.assign(surfaceOf_.begin(), surfaceOf_.end());
        for (std::size_t i = 0; i < n; ++i) {
            const Vec& ni = normal_[static_cast<std::size_t>(surfaceOf_[i])];
            Real best = std::numeric_limits<Real>::max();
            for (std::size_t k = 0; k < m; ++k) {
                if (normal_[k].dot(ni) >= 0.0) continue; // same side
                const Real d2 =
                    (reference[i] - reference[static_cast<std::size_t>(loop_[k])]).squaredNorm();
                if (d2 < best) {
                    best = d2;
                    oppositeOf_[i] = static_cast<Index>(k);
                }
            }
        }
    }
}

void InterfaceGeometry::update(std::span<const Vec> position) {
    if constexpr (kDim == 2) {
        const std::size_t m = loop_.size();
        for (std::size_t k = 0; k < m; ++k) {
            const Vec& prev = position[static_cast<std::size_t>(loop_[(k + m - 1) % m])];
            const Vec& here = position[static_cast<std::size_t>(loop_[k])];
            const Vec& next = position[static_cast<std::size_t>(loop_[(k + 1) % m])];
            const Vec t = next - prev;
            // Counter-clockwise loop: the outward normal is the tangent turned clockwise.
            Vec nrm;
            nrm << t[1], -t[0];
            normal_[k] = nrm / nrm.norm();
            length_[k] = 0.5 * ((here - prev).norm() + (next - here).norm());
        }
    } else {
        (void)position;
    }
}

} // namespace floe
