#include "coupling/InterfaceGeometry.hpp"

#include "core/CellGrid.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace floe {

InterfaceGeometry::InterfaceGeometry(std::span<const Vec> reference, Real dx,
                                     std::span<const SolidBody> bodies)
    : dx_(dx) {
    if constexpr (kDim != 2) {
        throw InputError("interface geometry (Antoci 2007, He 2017 schemes): 2-D only");
    } else {
        if (!(dx > 0.0)) throw InputError("interface geometry: the solid spacing must be positive");
        const std::size_t n = reference.size();
        surfaceOf_.assign(n, 0);
        depth_.assign(n, 0);
        oppositeOf_.assign(n, 0);
        const SolidBody all{"solid", 0, n};
        if (bodies.empty()) bodies = std::span<const SolidBody>(&all, 1);
        std::size_t covered = 0;
        for (const SolidBody& b : bodies) {
            if (b.end > n || b.begin >= b.end)
                throw InputError("interface geometry: body '" + b.name +
                                 "' is not a particle range of the solid");
            covered += b.size();
        }
        if (covered != n)
            throw InputError("interface geometry: the bodies do not cover the solid's particles");
        for (const SolidBody& b : bodies)
            addBody(reference, b);
        segment_.push_back(static_cast<Index>(loop_.size()));
    }
}

void InterfaceGeometry::addBody(std::span<const Vec> reference, const SolidBody& body) {
    const Field<Index> loop = surfaceLoop(reference, body);
    const std::size_t k0 = loop_.size();
    segment_.push_back(static_cast<Index>(k0));
    loop_.insert(loop_.end(), loop.begin(), loop.end());
    normal_.resize(loop_.size());
    length_.resize(loop_.size());
    updateSegment(reference, segment_.size() - 1, loop_.size());
    assignSurface(reference, body, k0);
}

Field<Index> InterfaceGeometry::surfaceLoop(std::span<const Vec> reference,
                                            const SolidBody& body) const {
    const Real dx = dx_;
    const std::span<const Vec> own = reference.subspan(body.begin, body.size());
    CellGrid grid;
    grid.build(own, 1.5 * dx);
    const Real tol2 = 0.0625 * dx * dx; // a lattice neighbour is within dx/4 of its site
    auto hasParticleAt = [&](const Vec& x) {
        bool found = false;
        grid.forEachCandidate(x, [&](Index j) {
            if ((own[static_cast<std::size_t>(j)] - x).squaredNorm() < tol2) found = true;
        });
        return found;
    };
    Vec centroid = Vec::Zero();
    for (const Vec& x : own)
        centroid += x;
    centroid /= static_cast<Real>(own.size());
    // A surface particle lacks a lattice neighbour along some axis.
    Field<Index> loop; // global particle indices of this body's surface
    for (std::size_t i = body.begin; i < body.end; ++i) {
        bool surface = false;
        for (int d = 0; d < kDim && !surface; ++d)
            for (Real s : {-1.0, 1.0}) {
                Vec y = reference[i];
                y[d] += s * dx;
                if (!hasParticleAt(y)) surface = true;
            }
        if (surface) loop.push_back(static_cast<Index>(i));
    }
    const std::string who = "interface geometry: body '" + body.name + "'";
    if (loop.size() < 3) throw InputError(who + " has fewer than three surface particles");
    auto angle = [&](Index i) {
        const Vec r = reference[static_cast<std::size_t>(i)] - centroid;
        return std::atan2(r[1], r[0]);
    };
    std::sort(loop.begin(), loop.end(), [&](Index a, Index b) { return angle(a) < angle(b); });
    // A convex lattice body's surface is a loop of steps of dx (or dx√2 at corners).
    const std::size_t m = loop.size();
    for (std::size_t k = 0; k < m; ++k) {
        const Real step = (reference[static_cast<std::size_t>(loop[(k + 1) % m])] -
                           reference[static_cast<std::size_t>(loop[k])])
                              .norm();
        if (step > 1.5 * dx)
            throw InputError(who +
                             ": the surface is not a simple loop of lattice steps (a gap "
                             "of " +
                             std::to_string(step / dx) +
                             " spacings); Antoci 2007, He 2017 and two-sided dummies need a "
                             "convex body");
    }
    return loop;
}

void InterfaceGeometry::assignSurface(std::span<const Vec> reference, const SolidBody& body,
                                      std::size_t k0) {
    const Real dx = dx_;
    const std::size_t m = loop_.size() - k0;
    auto d2To = [&](std::size_t i, std::size_t k) {
        return (reference[i] - reference[static_cast<std::size_t>(loop_[k0 + k])]).squaredNorm();
    };
    // Each particle's nearest surface particle of its body, and its depth in lattice layers.
    for (std::size_t i = body.begin; i < body.end; ++i) {
        Real best = std::numeric_limits<Real>::max();
        for (std::size_t k = 0; k < m; ++k) {
            const Real d2 = d2To(i, k);
            if (d2 < best) {
                best = d2;
                surfaceOf_[i] = static_cast<Index>(k0 + k);
            }
        }
        depth_[i] = static_cast<Index>(std::lround(std::sqrt(best) / dx));
    }
    // The nearest surface particle on the other side (its normal against the nearest one's).
    for (std::size_t i = body.begin; i < body.end; ++i) {
        const Vec& ni = normal_[static_cast<std::size_t>(surfaceOf_[i])];
        oppositeOf_[i] = surfaceOf_[i];
        Real best = std::numeric_limits<Real>::max();
        for (std::size_t k = 0; k < m; ++k) {
            if (normal_[k0 + k].dot(ni) >= 0.0) continue; // same side
            const Real d2 = d2To(i, k);
            if (d2 < best) {
                best = d2;
                oppositeOf_[i] = static_cast<Index>(k0 + k);
            }
        }
    }
}

void InterfaceGeometry::updateSegment(std::span<const Vec> position, std::size_t segment,
                                      std::size_t end) {
    if constexpr (kDim == 2) {
        const auto k0 = static_cast<std::size_t>(segment_[segment]);
        const std::size_t m = end - k0;
        for (std::size_t j = 0; j < m; ++j) {
            const Vec& prev = position[static_cast<std::size_t>(loop_[k0 + (j + m - 1) % m])];
            const Vec& here = position[static_cast<std::size_t>(loop_[k0 + j])];
            const Vec& next = position[static_cast<std::size_t>(loop_[k0 + (j + 1) % m])];
            const Vec t = next - prev;
            // Counter-clockwise loop: the outward normal is the tangent turned clockwise.
            Vec nrm;
            nrm << t[1], -t[0];
            normal_[k0 + j] = nrm / nrm.norm();
            length_[k0 + j] = 0.5 * ((here - prev).norm() + (next - here).norm());
        }
    } else {
        (void)position;
        (void)segment;
        (void)end;
    }
}

void InterfaceGeometry::update(std::span<const Vec> position) {
    for (std::size_t b = 0; b + 1 < segment_.size(); ++b)
        updateSegment(position, b, static_cast<std::size_t>(segment_[b + 1]));
}

} // namespace floe
