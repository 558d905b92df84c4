#pragma once
/// \file GatePlate.hpp
/// The elastic gate's plate (cases/elastic_gate: 5 mm × 85 mm at x = 0.1 m, E = 12 MPa,
/// ν = 0.4, ρ = 1100 kg/m³, clamped over its top 6 mm) with 8 particles through the thickness:
/// 1088 particles, enough for the solid's step to run on a team (SolidSolver.cpp,
/// kParallelMin). Shared by the solid tests that need a plate of that size.

#include "solid/ElasticMaterial.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <utility>

namespace floe::test {

struct GatePlate {
    static constexpr Real width = 0.005, height = 0.085, x0 = 0.1, clampDepth = 0.006;
    static constexpr Real dx = width / 8;
    static ElasticMaterial material() { return ElasticMaterial(12.0e6, 0.4, 1100.0); }
    /// The plate's particles at rest on the lattice, the clamp set.
    static SolidParticles particles() {
        Vec lo = Vec::Zero(), hi = Vec::Zero();
        lo[0] = x0;
        hi[0] = x0 + width;
        hi[kUp] = height;
        SolidParticles p = PlateBuilder::rectangle(lo, hi, dx, material().referenceDensity());
        Vec clampLo = lo;
        clampLo[kUp] = height - clampDepth;
        PlateBuilder::clamp(p, Box{clampLo, hi});
        return p;
    }
    /// The plate swaying at up to `sway` m/s at the bottom, its halves below and above
    /// y = 40 mm squeezed together at `squeeze` m/s each, with gravity: a solver with the pairs
    /// `pairs` and the viscosity `alpha`.
    static SolidSolver swaying(SolidPairs pairs, Real sway, Real squeeze, Real alpha = 0.1) {
        SolidParticles p = particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.clamped[i]) continue;
            p.velocity[i][0] = sway * (1.0 - p.position[i][kUp] / height);
            p.velocity[i][kUp] = p.position[i][kUp] < 0.04 ? squeeze : -squeeze;
        }
        SolidParameters parameters;
        parameters.alpha = alpha;
        parameters.gravity[kUp] = -9.81;
        parameters.pairs = pairs;
        return SolidSolver(std::move(p), material(), dx, parameters);
    }
    /// `steps` steps at the solver's stable step with a force of 1e-3 (i mod 7) N on particle i.
    static void stepUnderLoad(SolidSolver& solver, int steps) {
        Field<Vec> force(solver.particles().size(), Vec::Zero());
        for (std::size_t i = 0; i < force.size(); ++i)
            force[i][0] = 1.0e-3 * static_cast<Real>(i % 7);
        const Real dt = solver.stableTimeStep();
        for (int k = 0; k < steps; ++k)
            solver.step(dt, force);
    }
};

} // namespace floe::test
