#pragma once
/// \file CaseLoads.hpp
/// The [mooring] and [load] keys of a case, turned into the solid's external loads
/// (solid/ExternalLoad.hpp):
///   mooring.line = XA YA XB YB STIFFNESS [REST_LENGTH]   (repeatable; Z19 (32))
///     attachment at the material point (XA, YA) of the solid's initial configuration, anchor
///     (XB, YB) fixed in space, stiffness [N/m per metre of span], rest length [m] (default:
///     the initial distance, so the line starts just slack);
///   load.point = X Y FX FY [RAMP_TIME]                  (repeatable)
///     a line load [N per metre of span] on the material point nearest (X, Y), ramped on over
///     RAMP_TIME [s] (default 0: at once).
/// A point is "on the solid" when a particle's initial position lies within one solid spacing
/// of it (as for the tip probes), so a typo does not silently load a corner.

#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "solid/ExternalLoad.hpp"
#include "solid/MooringLine.hpp"

#include <optional>
#include <vector>

namespace floe::app {

struct CaseLoads {
    ExternalLoads loads;
    /// The mooring lines in case order (owned by `loads`).
    std::vector<const MooringLine*> moorings;
};

/// Read mooring.line and load.point. `tank`: the tank interior in coupled mode, inside which
/// every anchor must lie (none in solid mode). Throws InputError naming the key's line.
CaseLoads readCaseLoads(const CaseConfig& c, const SolidParticles& solid, Real dx,
                        const std::optional<Box>& tank);

} // namespace floe::app
