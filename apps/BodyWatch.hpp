#pragma once
/// \file BodyWatch.hpp
/// The run's watchdog over the solid's bodies (floes): a body that leaves the tank, or that
/// tears apart, ends the run as a numerical failure (exit 1) naming the body and the time, with
/// the output written so far kept. "Tears apart": some particle lies farther than a fifth of the
/// body's largest initial extent from where the body's best-fit rigid motion puts it — far
/// beyond any elastic flexure of ice, which is of order the thickness at most, and what a body
/// whose pieces have separated shows at once. Clamped bodies are only watched for leaving.

#include "apps/CaseBuilder.hpp"
#include "solid/SolidBody.hpp"
#include "solid/SolidParticles.hpp"

#include <optional>
#include <vector>

namespace floe::app {

class BodyWatch {
  public:
    BodyWatch() = default;
    /// `tank`: the tank interior (coupled mode), or none; `margin`: how far past the tank
    /// interior a particle may go before the body counts as having left (the wall layers).
    BodyWatch(const SolidParticles& p, const SolidBodies& bodies, std::optional<Box> tank,
              Real margin);
    /// Throws NumericalError if a body has left the tank or torn apart at time t.
    void check(Real t, const SolidParticles& p) const;

  private:
    SolidBodies bodies_;
    std::vector<Real> tearLimit_;
    std::optional<Box> tank_;
    Real margin_ = 0.0;
};

} // namespace floe::app
