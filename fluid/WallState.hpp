#pragma once
/// \file WallState.hpp
/// Adami, Hu & Adams (2012) pressure extrapolation onto dummy particles, Z19 (22)–(23):
///   p_w = [Σ_f p_f W_wf + (g − a_w)·Σ_f ρ_f r_wf W_wf] / Σ_f W_wf,  r_wf = r_w − r_f.
/// Written against plain spans so that walls, the wavemaker and the ice's dummy layer (in the
/// coupling) all use the same code.

#include "core/Kernel.hpp"
#include "core/NeighbourList.hpp"
#include "core/Types.hpp"

#include <span>

namespace floe {

/// Inputs of the extrapolation for one dummy set.
struct AdamiInputs {
    std::span<const Vec> dummyPosition;
    std::span<const Vec> dummyAcceleration;
    std::span<const Vec> fluidPosition;
    std::span<const Real> fluidPressure;
    std::span<const Real> fluidDensity;
    const NeighbourList& dummyToFluid; ///< for each dummy, its fluid neighbours
    const WendlandC2& kernel;
    Vec gravity;
    /// Empty, or one outward normal per dummy (BoundaryParticles::sideNormal): then the fluid in
    /// front, (x_f − x_w)·n_w ≥ 0, gives the pressure and the fluid behind the back pressure.
    std::span<const Vec> dummyNormal = {};
};

/// Pressure of every dummy particle; zero where no fluid is near. With normals, also the
/// pressure seen from behind (`backPressure`, same size), each from its own side's fluid only.
void extrapolateAdamiPressure(const AdamiInputs& in, std::span<Real> dummyPressure,
                              std::span<Real> backPressure = {});

} // namespace floe
