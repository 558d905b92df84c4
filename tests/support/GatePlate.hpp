#pragma once
/// \file GatePlate.hpp
/// The elastic gate's plate (cases/elastic_gate: 5 mm × 85 mm at x = 0.1 m, E = 12 MPa,
/// ν = 0.4, ρ = 1100 kg/m³, clamped over its top 6 mm) with 8 particles through the thickness:
/// 1088 particles, enough for the solid's step to run on a team (SolidSolver.cpp,
/// kParallelMin). Shared by the solid tests that need a plate of that size.

#include "solid/ElasticMaterial.hpp"
#include "solid/PlateBuilder.hpp"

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
};

} // namespace floe::test
