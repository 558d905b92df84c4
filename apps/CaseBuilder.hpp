#pragma once
/// \file CaseBuilder.hpp
/// Turns a case's geometry primitives into particle stores: fluid blocks, a tank of wall
/// layers, solid wall blocks. No case-specific C++: every case is data.

#include "apps/CaseConfig.hpp"
#include "fluid/BoundaryParticles.hpp"
#include "fluid/FluidParameters.hpp"
#include "fluid/FluidParticles.hpp"
#include "fluid/waves/PistonWavemaker.hpp"
#include "fluid/waves/SpongeLayer.hpp"

#include <optional>

#include <vector>

namespace floe::app {

struct Box {
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    bool contains(const Vec& x, Real tol = 0.0) const {
        return ((x.array() >= lo.array() - tol).all() && (x.array() <= hi.array() + tol).all());
    }
    /// No extent (the default box: a case without geometry.tank).
    bool empty() const { return !(hi.array() > lo.array()).all(); }
};

/// What a fluid case needs to start: parameters, the fluid and its boundary sets.
struct FluidSetup {
    FluidParameters params;
    FluidParticles fluid;
    std::vector<BoundaryParticles> boundaries;
    Box tank;  ///< interior of the tank
    Box water; ///< bounding box of the fluid blocks as built (still water)
    /// The piston of the [wavemaker] section (its particles are the "wavemaker" boundary set).
    std::optional<PistonWavemaker> wavemaker;
    Real wavemakerX0 = 0.0; ///< rest position of the piston face [m]
    /// The [sponge] section's Z19 (28) layer, applied by the run loop after every step.
    std::optional<SpongeLayer> sponge;
    std::vector<std::string> warnings;
};

/// Read the [case], [fluid], [geometry], [wavemaker] and [sponge] keys and build the particles.
/// Throws InputError.
FluidSetup buildFluidCase(const CaseConfig& c);

/// Lattice sites of the box [lo, hi] at spacing dx, counted in floating point (no overflow). The
/// builders refuse more than kMaxLatticeSites in one box, so that a spacing typo (dx = 1e-9) is bad
/// input named by its key rather than an allocation that fails (found by tests/fuzz/fuzz_cases.py).
double latticeSites(const Vec& lo, const Vec& hi, Real dx);
inline constexpr double kMaxLatticeSites = 1e8;

/// Lattice points (cell centres) filling [lo, hi] at spacing dx; the count per axis is
/// round(extent/dx), so a box that is not a whole number of cells is reported by the caller.
std::vector<Vec> fillBox(const Box& box, Real dx);

} // namespace floe::app
