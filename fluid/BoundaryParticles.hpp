#pragma once
/// \file BoundaryParticles.hpp
/// A set of boundary (dummy) particles the fluid sees: fixed walls, the wavemaker, or the ice.
/// The fluid needs only their position, velocity, acceleration, volume and pressure (NUMERICS §4:
/// only the volume and pressure of a dummy enter the fluid's equations).

#include "core/Types.hpp"

#include <functional>
#include <string>

namespace floe {

struct BoundaryParticles {
    std::string name;
    Field<Vec> position;
    Field<Vec> velocity;
    Field<Vec> acceleration;
    Field<Real> volume;
    Field<Real> pressure;
    /// With recordForce: the pressure force the fluid exerted on each particle during the last
    /// step's force pass, the exact pair-by-pair reaction of what the fluid received from it
    /// (Z19 (24), NUMERICS §4). Sized by the fluid solver.
    Field<Vec> force;

    /// How the pressure of this set is found each step.
    enum class PressureSource {
        Adami,   ///< extrapolated from the fluid (Adami et al. 2012), by the fluid solver
        External ///< filled by the owner (e.g. an interface scheme) before the fluid step
    };
    PressureSource pressureSource = PressureSource::Adami;

    /// Prescribed motion (wavemaker): called with the new time after each drift; sets position,
    /// velocity and acceleration. Empty for fixed walls and for sets moved by their owner.
    std::function<void(Real t, BoundaryParticles&)> motion;
    /// Set when the owner moves the particles between steps (the ice's dummy layer), so that
    /// the fluid solver checks their displacement against its neighbour-list skin.
    bool moving = false;
    /// Ask the fluid solver to fill `force` in every force pass.
    bool recordForce = false;

    /// Two-sided dummies, for solids thinner than the fluid kernel's reach (2h): empty, or one
    /// outward unit normal per particle (that of its nearest face). A fluid particle i in front
    /// of dummy j, (x_i − x_j)·n_j ≥ 0, sees `pressure[j]`; one behind it sees
    /// `backPressure[j]`. With PressureSource::Adami the solver extrapolates each from the fluid
    /// on its own side, so fluid on one face of a thin plate never sees the other face's
    /// pressure through the plate. The same choice is made pair by pair in `force`.
    Field<Vec> sideNormal;
    Field<Real> backPressure;
    bool twoSided() const { return !sideNormal.empty(); }

    std::size_t size() const { return position.size(); }

    template <class F> void visitFields(F&& f) {
        f("position", position);
        f("velocity", velocity);
        f("acceleration", acceleration);
        f("volume", volume);
        f("pressure", pressure);
    }

    void add(const Vec& x, Real v) {
        position.push_back(x);
        velocity.push_back(Vec::Zero());
        acceleration.push_back(Vec::Zero());
        volume.push_back(v);
        pressure.push_back(0.0);
    }
};

} // namespace floe
