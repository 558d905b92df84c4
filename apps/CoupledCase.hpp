#pragma once
/// \file CoupledCase.hpp
/// What case.mode = coupled adds to a case: the interface scheme ([coupling]) and the checks and
/// edits that join the solid to the water (no solid inside a wall, every plate inside the
/// tank, the water a plate covers left out).

#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "apps/SolidCase.hpp"
#include "coupling/InterfaceScheme.hpp"

#include <memory>
#include <string>

namespace floe::app {

/// The scheme of coupling.scheme with its constants from coupling.<key>, checked against the
/// scheme table's ranges so that the message names the key's line. `name` receives the name.
std::unique_ptr<InterfaceScheme> readScheme(const CaseConfig& c, std::string& name);

/// Throw InputError (naming solid.plate) when a solid particle lies closer than half the two
/// spacings to a wall particle, or a plate is not inside the tank interior.
void rejectOverlaps(const CaseConfig& c, const FluidSetup& f, const SolidSetup& s);

/// Leave out the water the solid's plates cover: every fluid particle closer to a plate's
/// rectangle than half a fluid spacing (so the nearest water lies half a fluid spacing off the
/// rectangle, as next to a wall). A floe need not be cut out of the fluid blocks by hand.
/// Returns how many fluid particles were left out.
std::size_t carveFluid(FluidSetup& f, const SolidSetup& s);

} // namespace floe::app
