#pragma once
/// Small coupled set-ups for the coupling tests: a fluid block, fixed walls, a solid plate.

#include "coupling/CoupledStepper.hpp"
#include "coupling/SchemeTable.hpp"
#include "fluid/FluidSolver.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <cmath>
#include <memory>

namespace floe::test {

inline Vec vec2(Real x, Real y) {
    Vec v = Vec::Zero();
    v[0] = x;
    v[kUp] = y;
    return v;
}

/// Fluid particles filling [x0, x1] × [y0, y1]; `hydrostatic` sets ρ from p = ρ0 g (y1 − y).
inline FluidParticles fluidBlock(Real x0, Real x1, Real y0, Real y1, Real dx, const TaitEos& eos,
                                 Real g, Real densityFactor = 1.0) {
    FluidParticles f;
    const int nx = static_cast<int>(std::lround((x1 - x0) / dx));
    const int ny = static_cast<int>(std::lround((y1 - y0) / dx));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const Vec x = vec2(x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dx);
            const Real rho = densityFactor * eos.density(eos.rho0() * g * (y1 - x[kUp]));
            f.add(x, rho, eos.rho0() * std::pow(dx, kDim));
        }
    return f;
}

/// Wall particles filling [x0, x1] × [y0, y1] (Adami pressure).
inline BoundaryParticles wallBlock(const char* name, Real x0, Real x1, Real y0, Real y1, Real dx) {
    BoundaryParticles b;
    b.name = name;
    const int nx = static_cast<int>(std::lround((x1 - x0) / dx));
    const int ny = static_cast<int>(std::lround((y1 - y0) / dx));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            b.add(vec2(x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dx), std::pow(dx, kDim));
    return b;
}

inline FluidParameters fluidParams(Real dx, Real g, Real c0 = 20.0) {
    FluidParameters p;
    p.dx = dx;
    p.kappa = 1.5;
    p.soundSpeed = c0;
    p.gravity = vec2(0.0, -g);
    p.alpha = 0.02;
    p.delta = 0.1;
    p.reorderInterval = 0;
    return p;
}

inline SolidParameters solidParams(Real g) {
    SolidParameters p;
    p.gravity = vec2(0.0, -g);
    p.alpha = 0.1;
    return p;
}

inline Vec momentum(const FluidParticles& f) {
    Vec p = Vec::Zero();
    for (std::size_t i = 0; i < f.size(); ++i)
        p += f.mass[i] * f.velocity[i];
    return p;
}

inline Vec momentum(const SolidParticles& s) {
    Vec p = Vec::Zero();
    for (std::size_t i = 0; i < s.size(); ++i)
        p += s.mass[i] * s.velocity[i];
    return p;
}

/// A compressed blob of water (ρ = 1.01 ρ0) pressed against a free block, no gravity, no
/// walls: the only external forces on fluid + solid are the interface's.
struct BlobAgainstBlock {
    TaitEos eos{1000.0, 20.0};
    FluidSolver fluid;
    SolidSolver solid;
    /// `reorder`: the fluid's re-sort interval (0: only at the start); `spin`: the water turning
    /// at that rate [rad/s] about the blob's centre (so that its particles change cells).
    explicit BlobAgainstBlock(int reorder = 0, Real spin = 0.0)
        : fluid(withReorder(reorder),
                spinning(fluidBlock(0.0, 0.1, 0.0, 0.1, 0.01, eos, 0.0, 1.01), spin)),
          solid(PlateBuilder::rectangle(vec2(0.1, 0.02), vec2(0.14, 0.08), 0.005, 1000.0),
                ElasticMaterial(1e6, 0.3, 1000.0), 0.005, solidParams(0.0)) {}
    static FluidParameters withReorder(int reorder) {
        FluidParameters p = fluidParams(0.01, 0.0);
        p.reorderInterval = reorder;
        return p;
    }
    static FluidParticles spinning(FluidParticles f, Real spin) {
        for (std::size_t i = 0; i < f.size(); ++i) {
            const Vec r = f.position[i] - vec2(0.05, 0.05);
            f.velocity[i] = spin * vec2(-r.y(), r.x());
        }
        return f;
    }
};

} // namespace floe::test
