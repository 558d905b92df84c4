#pragma once
/// \file InterfaceGeometry.hpp
/// The solid's surface as the interface schemes that need it see it (Antoci 2007, He 2017):
/// which particles form the outer layer, in what order around the body, the outward normal and
/// the length of surface each stands for, and for every particle the surface particle above it
/// and how many layers deep it lies. Found once on the initial (lattice) configuration; normals
/// and lengths follow the current positions.
///
/// 2-D only, and for convex bodies built on a square lattice (plates, floes): a particle is on
/// the surface when one of its four lattice neighbours is missing, and the surface is ordered
/// by the angle around the centroid, which is the order along the boundary of a convex body.
/// Several bodies (independent floes) each get their own loop; loop() holds them one after the
/// other, and every per-particle answer (surfaceOf, oppositeOf) stays within the particle's own
/// body. Because the normals are recomputed from the current positions of each body's own
/// loop, they follow the body as it translates, rotates (any angle) and bends.

#include "core/Types.hpp"
#include "solid/SolidBody.hpp"

#include <span>

namespace floe {

class InterfaceGeometry {
  public:
    InterfaceGeometry() = default;
    /// `reference`: initial positions on a square lattice of spacing `dx`; `bodies`: the
    /// particle ranges of the separate bodies (empty: all particles are one body). Throws
    /// InputError in 3-D, for a body with fewer than three surface particles, or when a body's
    /// ordered surface is not a simple loop of lattice steps (a non-convex body).
    InterfaceGeometry(std::span<const Vec> reference, Real dx,
                      std::span<const SolidBody> bodies = {});

    /// Recompute normals and lengths at the current positions (same particle order).
    void update(std::span<const Vec> position);

    /// Solid particle indices of the surface, counter-clockwise, body after body.
    const Field<Index>& loop() const { return loop_; }
    /// Outward unit normal at loop()[k]: the tangent x_{k+1} − x_{k−1} turned clockwise.
    const Field<Vec>& normal() const { return normal_; }
    /// Δr_k = ½|x_k − x_{k−1}| + ½|x_{k+1} − x_k| (He 2017).
    const Field<Real>& length() const { return length_; }
    /// For every solid particle: the loop position k of the nearest surface particle.
    const Field<Index>& surfaceOf() const { return surfaceOf_; }
    /// For every solid particle: its depth a in layers below that surface particle (0 on it).
    const Field<Index>& depth() const { return depth_; }
    /// For every solid particle: the loop position of the nearest surface particle on the far
    /// side, i.e. whose (reference) normal points against that of surfaceOf(): across a plate,
    /// the particle on the other face of the same row. Two-sided dummies take the pressure
    /// seen from behind from it (Antoci 2007's interface pressure).
    const Field<Index>& oppositeOf() const { return oppositeOf_; }
    Real spacing() const { return dx_; }
    /// Loop positions [bodyLoopStart()[b], bodyLoopStart()[b + 1]) belong to body b (one entry
    /// more than there are bodies).
    const Field<Index>& bodyLoopStart() const { return segment_; }
    bool empty() const { return loop_.empty(); }

  private:
    void addBody(std::span<const Vec> reference, const SolidBody& body);
    /// The body's surface particles (global indices) in order around its centroid; InputError
    /// unless they form a loop of lattice steps (a convex lattice body).
    Field<Index> surfaceLoop(std::span<const Vec> reference, const SolidBody& body) const;
    /// surfaceOf_, depth_ and oppositeOf_ of the body's particles, its loop from loop_[k0].
    void assignSurface(std::span<const Vec> reference, const SolidBody& body, std::size_t k0);
    /// Normals and lengths of loop segment `segment`, loop positions [segment_[segment], end).
    void updateSegment(std::span<const Vec> position, std::size_t segment, std::size_t end);
    Real dx_ = 0.0;
    Field<Index> segment_;
    Field<Index> loop_;
    Field<Vec> normal_;
    Field<Real> length_;
    Field<Index> surfaceOf_;
    Field<Index> depth_;
    Field<Index> oppositeOf_;
};

} // namespace floe
