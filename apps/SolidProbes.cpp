#include "apps/SolidProbes.hpp"

#include "apps/ProbeLine.hpp"
#include "core/Error.hpp"
#include "solid/BodyMotion.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace floe::app {

namespace {

/// Distance from x to the box [lo, hi] (0 inside).
Real boxDistance(const Vec& x, const Vec& lo, const Vec& hi) {
    return (lo - x).cwiseMax(x - hi).cwiseMax(Vec::Zero()).norm();
}

} // namespace

SolidProbes SolidProbes::fromCase(const CaseConfig& c, const SolidParticles& particles, Real dx,
                                  bool skipFluidTypes, const SolidBodies& bodies,
                                  std::size_t moorings) {
    SolidProbes probes;
    probes.bodies_ = bodies;
    if (probes.bodies_.empty()) probes.bodies_.push_back(SolidBody{"body_1", 0, particles.size()});
    std::vector<Vec> lo(probes.bodies_.size()), hi(probes.bodies_.size());
    for (std::size_t b = 0; b < probes.bodies_.size(); ++b)
        initialBounds(particles, probes.bodies_[b], lo[b], hi[b]);
    // The body nearest x (axes: which coordinates count), ties to the earlier body.
    auto nearestBody = [&](const Vec& x, bool xOnly) {
        std::size_t best = 0;
        Real dbest = std::numeric_limits<Real>::max();
        for (std::size_t b = 0; b < lo.size(); ++b) {
            Vec l = lo[b], h = hi[b], y = x;
            if (xOnly) l[kUp] = h[kUp] = y[kUp] = 0.0;
            const Real d = boxDistance(y, l, h);
            if (d < dbest) {
                dbest = d;
                best = b;
            }
        }
        return best;
    };
    const std::string usage =
        "expected NAME TYPE ARGS with TYPE one of (solid mode): tip_dx X Y | tip_dy X Y | "
        "von_mises_max | energy | surge [X Y] | heave [X Y] | pitch [X Y] | flexure X [Y] | "
        "mooring_tension I";
    for (const ProbeLine& pl : probeLines(c, usage)) {
        const CaseValue& v = pl.line;
        const std::string& name = pl.name;
        const std::string& type = pl.type;
        const std::string& rest = pl.args.text;
        const CaseValue& args = pl.args;
        if (skipFluidTypes && !isSolidProbeType(type)) continue;
        SolidProbeSpec p;
        p.name = name;
        if (type == "tip_dx" || type == "tip_dy") {
            const auto xs = c.reals(args, "probes.probe (" + name + ")", kDim);
            p.kind = type == "tip_dx" ? SolidProbeSpec::Kind::TipDx : SolidProbeSpec::Kind::TipDy;
            for (int d = 0; d < kDim; ++d)
                p.point[d] = xs[d];
            Real dmin = std::numeric_limits<Real>::max();
            for (const Vec& x0 : particles.initialPosition)
                dmin = std::min(dmin, (x0 - p.point).norm());
            if (!(dmin <= dx))
                CaseConfig::fail(v, "probes.probe",
                                 "probe '" + name + "': no solid particle within one spacing (" +
                                     std::to_string(dx) + " m) of the point");
            for (std::size_t i = 0; i < particles.size(); ++i)
                if ((particles.initialPosition[i] - p.point).norm() <= dmin + 1e-6 * dx)
                    p.particles.push_back(static_cast<Index>(i));
        } else if (type == "surge" || type == "heave" || type == "pitch") {
            p.kind = type == "surge"   ? SolidProbeSpec::Kind::Surge
                     : type == "heave" ? SolidProbeSpec::Kind::Heave
                                       : SolidProbeSpec::Kind::Pitch;
            const auto xs = c.reals(args, "probes.probe (" + name + ")", 0);
            if (xs.size() != 0 && xs.size() != static_cast<std::size_t>(kDim))
                CaseConfig::fail(v, "probes.probe",
                                 "probe '" + name + "': " + type +
                                     " takes no argument or a point X Y (picks the body)");
            if (!xs.empty()) {
                p.point << xs[0], xs[1];
                p.body = nearestBody(p.point, false);
            }
        } else if (type == "flexure") {
            p.kind = SolidProbeSpec::Kind::Flexure;
            const auto xs = c.reals(args, "probes.probe (" + name + ")", 0);
            if (xs.empty() || xs.size() > 2)
                CaseConfig::fail(v, "probes.probe",
                                 "probe '" + name +
                                     "': flexure takes X [Y] (initial x of the "
                                     "mid-thickness point; Y picks the body)");
            p.point << xs[0], xs.size() > 1 ? xs[1] : 0.0;
            p.body = nearestBody(p.point, xs.size() == 1);
            const SolidBody& body = probes.bodies_[p.body];
            const Vec mid(p.point[0], 0.5 * (lo[p.body][kUp] + hi[p.body][kUp]));
            Real dmin = std::numeric_limits<Real>::max();
            for (std::size_t i = body.begin; i < body.end; ++i)
                dmin = std::min(dmin, (particles.initialPosition[i] - mid).norm());
            if (!(dmin <= dx))
                CaseConfig::fail(v, "probes.probe",
                                 "probe '" + name + "': x = " + std::to_string(p.point[0]) +
                                     " is not within one spacing of " + body.name +
                                     " (initial x from " + std::to_string(lo[p.body][0]) + " to " +
                                     std::to_string(hi[p.body][0]) + ")");
            for (std::size_t i = body.begin; i < body.end; ++i)
                if ((particles.initialPosition[i] - mid).norm() <= dmin + 1e-6 * dx)
                    p.particles.push_back(static_cast<Index>(i));
        } else if (type == "mooring_tension") {
            p.kind = SolidProbeSpec::Kind::Tension;
            const auto xs = c.reals(args, "probes.probe (" + name + ")", 1);
            const Real k = xs[0];
            if (!(k >= 1.0 && k <= static_cast<Real>(moorings) && k == std::floor(k)))
                CaseConfig::fail(v, "probes.probe",
                                 "probe '" + name +
                                     "': mooring_tension takes the line's number, "
                                     "1 to " +
                                     std::to_string(moorings) + " (mooring.line in case order)");
            p.line = static_cast<std::size_t>(k) - 1;
        } else if (type == "von_mises_max" || type == "energy") {
            p.kind =
                type == "energy" ? SolidProbeSpec::Kind::Energy : SolidProbeSpec::Kind::VonMisesMax;
            std::istringstream extra(rest);
            std::string tok;
            if (extra >> tok) CaseConfig::fail(v, "probes.probe", type + " takes no arguments");
        } else if (type == "pressure" || type == "front" || type == "max_speed" ||
                   type == "elevation") {
            CaseConfig::fail(v, "probes.probe",
                             "'" + type + "' is a fluid probe; a solid case has " + usage);
        } else {
            CaseConfig::fail(v, "probes.probe", "unknown probe type '" + type + "'; " + usage);
        }
        probes.specs_.push_back(std::move(p));
    }
    return probes;
}

std::vector<std::string> SolidProbes::names() const {
    std::vector<std::string> n;
    for (const auto& s : specs_)
        n.push_back(s.name);
    return n;
}

void SolidProbes::sample(const SolidSolver& solver, std::vector<Real>& out,
                         std::span<const MooringLine* const> moorings) const {
    out.resize(specs_.size());
    const SolidParticles& p = solver.particles();
    for (std::size_t n = 0; n < specs_.size(); ++n) {
        const SolidProbeSpec& s = specs_[n];
        switch (s.kind) {
        case SolidProbeSpec::Kind::Surge:
        case SolidProbeSpec::Kind::Heave: {
            const RigidFit f = rigidFit(p, bodies_[s.body]);
            const int axis = s.kind == SolidProbeSpec::Kind::Surge ? 0 : kUp;
            out[n] = f.centroid[axis] - f.centroid0[axis];
            break;
        }
        case SolidProbeSpec::Kind::Pitch:
            out[n] = rigidFit(p, bodies_[s.body]).angle;
            break;
        case SolidProbeSpec::Kind::Flexure: {
            const RigidFit f = rigidFit(p, bodies_[s.body]);
            Real sum = 0.0;
            for (Index j : s.particles) {
                const auto i = static_cast<std::size_t>(j);
                sum += p.position[i][kUp] - f.apply(p.initialPosition[i])[kUp];
            }
            out[n] = sum / static_cast<Real>(s.particles.size());
            break;
        }
        case SolidProbeSpec::Kind::Tension:
            out[n] = s.line < moorings.size() ? moorings[s.line]->tension() : 0.0;
            break;
        case SolidProbeSpec::Kind::TipDx:
        case SolidProbeSpec::Kind::TipDy: {
            const int axis = s.kind == SolidProbeSpec::Kind::TipDx ? 0 : kUp;
            Real sum = 0.0;
            for (Index i : s.particles)
                sum += p.displacement(static_cast<std::size_t>(i))[axis];
            out[n] = sum / static_cast<Real>(s.particles.size());
            break;
        }
        case SolidProbeSpec::Kind::VonMisesMax: {
            Real m = 0.0;
            for (std::size_t i = 0; i < p.size(); ++i)
                m = std::max(m, vonMises(p.stress[i], p.stressZZ[i]));
            out[n] = m;
            break;
        }
        case SolidProbeSpec::Kind::Energy:
            out[n] =
                solver.kineticEnergy() + solver.elasticEnergy() + solver.gravityPotentialEnergy();
            break;
        }
    }
}

} // namespace floe::app
