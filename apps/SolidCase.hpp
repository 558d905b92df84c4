#pragma once
/// \file SolidCase.hpp
/// The solid of a case: [solid] plates (grouped into bodies) and clamps, optionally started in
/// the first cantilever mode ([initial]); and the solid's snapshot view.

#include "apps/CaseConfig.hpp"
#include "apps/io/SnapshotWriter.hpp"
#include "solid/ElasticMaterial.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidBody.hpp"
#include "solid/SolidParameters.hpp"
#include "solid/SolidParticles.hpp"
#include "solid/SolidSolver.hpp"

#include <filesystem>
#include <optional>

namespace floe::app {

/// The Gray, Monaghan & Swift (2001) start of [initial] profile = gray_cantilever.
struct GrayCantilever {
    Real vf = 0.01;    ///< V_f: tip speed / c_s
    Real clampX = 0.0; ///< x of the clamp edge, from which the mode shape is measured [m]
    Real length = 0.0; ///< free length L [m]
    static constexpr Real kL = 1.875104; ///< first root of cos kL cosh kL = −1
};

/// What a solid case needs to start; everything checked against the case file.
struct SolidSetup {
    ElasticMaterial material{1.0, 0.0, 1.0};
    SolidParameters params;
    /// solid.threads: how each step chooses one thread or the team (results the same).
    SolidSolver::ThreadPolicy threads = SolidSolver::ThreadPolicy::Adaptive;
    SolidParticles particles;
    Real dx = 0.0;
    std::size_t clamped = 0;
    /// The solid.plate rectangles, in case order.
    std::vector<floe::Box> plates;
    /// Plates that touch form one body; bodies are particle ranges in the order of their first
    /// plate (solid/SolidBody.hpp).
    SolidBodies bodies;
    std::optional<GrayCantilever> gray;
};

/// Scratch buffers for the derived fields of a solid snapshot.
struct SolidViewBuffers {
    Field<Vec> displacement;
    Field<Real> sxx, syy, sxy, szz, vonMises, clamped;
};

/// The solid as written to the snapshots: stress components, von Mises, displacement, velocity.
io::ParticleSetView solidView(const SolidParticles& p, SolidViewBuffers& b);

/// Throw InputError (naming the key's line) for a key that only the other mode uses: fluid,
/// geometry, wavemaker, sponge keys in a solid case; solid and initial keys in a fluid case.
void rejectKeysOfOtherMode(const CaseConfig& c, bool solid);

/// Read the [solid] and [initial] keys and build the particles (with initial velocities).
/// Plates whose rectangles touch (share part of an edge) are one body; plates apart are
/// separate bodies, and must be at least the solid kernel's reach 2h_s apart (closer, the
/// total-Lagrangian reference neighbours would bond them). Throws InputError naming the file,
/// line and key.
SolidSetup buildSolidCase(const CaseConfig& c);

/// Plate theory for the Gray cantilever: ω² = E H² k⁴ / (12 ρ (1 − ν²)), k = kL/L, with H the
/// thickness of the solid as built (its initial extent in y). Needs s.gray.
Real plateOmega(const SolidSetup& s);

} // namespace floe::app
