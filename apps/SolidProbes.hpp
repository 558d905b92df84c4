#pragma once
/// \file SolidProbes.hpp
/// Probes of a solid-only run (case.mode = solid), parsed from the same `probes.probe` key as
/// the fluid probes:
///  - tip_dx X Y, tip_dy X Y: the x or y displacement of the solid at the material point (X, Y)
///    of the initial configuration. It is the mean displacement of the particles whose initial
///    position is nearest (X, Y), ties included (within 1e-6 dx): a point on the mid-plane of a
///    plate with an even number of layers averages the two rows that straddle it, so the probe
///    reads the mid-plane and not one surface-side row.
///  - von_mises_max: the largest von Mises stress of the solid [Pa].
///  - energy: kinetic + elastic + gravity potential energy of the solid [J per metre of span
///    in 2-D], for the energy-drift checks of the validation.
/// Floe probes (NUMERICS §6), of one body each:
///  - surge [X Y], heave [X Y]: horizontal / vertical displacement of the body's mass centroid
///    from its initial position [m];
///  - pitch [X Y]: rotation of the body's best-fit rigid motion [rad], counter-clockwise
///    positive (solid/BodyMotion.hpp);
///  - flexure X [Y]: vertical displacement of the mid-thickness material point at initial
///    x = X (the particles nearest (X, mid-thickness), ties averaged) minus what the body's
///    best-fit rigid motion gives that point [m];
///  - mooring_tension I: tension of mooring line I (1 = first mooring.line of the case) [N/m].
/// Which body: the one whose initial bounding box is nearest the probe's point (X, Y); for
/// `flexure X` without Y, the one nearest in x; with no point, the first body (the one of the
/// first solid.plate). Ties go to the earlier body.

#include "apps/CaseConfig.hpp"
#include "solid/MooringLine.hpp"
#include "solid/SolidBody.hpp"
#include "solid/SolidSolver.hpp"

#include <span>

#include <string>
#include <vector>

namespace floe::app {

struct SolidProbeSpec {
    enum class Kind { TipDx, TipDy, VonMisesMax, Energy, Surge, Heave, Pitch, Flexure, Tension };
    std::string name;
    Kind kind = Kind::TipDy;
    Vec point = Vec::Zero();
    Field<Index> particles; ///< the particles averaged (tip and flexure probes)
    std::size_t body = 0;   ///< floe probes: index into the bodies
    std::size_t line = 0;   ///< mooring_tension: index of the line (0-based)
};

class SolidProbes {
  public:
    /// Parse every probes.probe line against the particles' initial positions. A tip probe
    /// more than one spacing `dx` from every particle is an error (a typo in the point would
    /// otherwise silently probe the nearest corner). Fluid probe types are rejected. Throws
    /// InputError.
    /// `skipFluidTypes` (coupled mode): lines of fluid probe types are left to Probes.
    /// `bodies`: the solid's bodies (empty: all particles are one body); `moorings`: how many
    /// mooring lines the case has.
    static SolidProbes fromCase(const CaseConfig& c, const SolidParticles& particles, Real dx,
                                bool skipFluidTypes = false, const SolidBodies& bodies = {},
                                std::size_t moorings = 0);

    const std::vector<SolidProbeSpec>& specs() const { return specs_; }
    std::vector<std::string> names() const;
    /// Sample every probe into `out` (resized to the probe count).
    /// `moorings`: the case's lines, for mooring_tension.
    void sample(const SolidSolver& solver, std::vector<Real>& out,
                std::span<const MooringLine* const> moorings = {}) const;
    const SolidBodies& bodies() const { return bodies_; }

  private:
    std::vector<SolidProbeSpec> specs_;
    SolidBodies bodies_;
};

} // namespace floe::app
