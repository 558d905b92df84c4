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

const char* const kUsage =
    "expected NAME TYPE ARGS with TYPE one of (solid mode): tip_dx X Y | tip_dy X Y | "
    "von_mises_max | energy | surge [X Y] | heave [X Y] | pitch [X Y] | flexure X [Y] | "
    "mooring_tension I";

/// What parsing a probe line reads besides the line: the particles, their spacing, the bodies
/// with their initial bounding boxes, and how many mooring lines the case has.
struct ProbeContext {
    const CaseConfig& c;
    const SolidParticles& particles;
    Real dx;
    const SolidBodies& bodies;
    std::size_t moorings;
    std::vector<Vec> lo, hi; ///< each body's initial bounding box

    /// The body nearest x (xOnly: by the x coordinate alone), ties to the earlier body.
    std::size_t nearestBody(const Vec& x, bool xOnly) const {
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
    }

    /// The particles of [begin, end) nearest `point` (all those within round-off of the
    /// nearest); InputError naming the line when the nearest is more than one spacing away.
    std::vector<Index> nearestParticles(const ProbeLine& pl, const Vec& point, std::size_t begin,
                                        std::size_t end, const std::string& tooFar) const {
        Real dmin = std::numeric_limits<Real>::max();
        for (std::size_t i = begin; i < end; ++i)
            dmin = std::min(dmin, (particles.initialPosition[i] - point).norm());
        if (!(dmin <= dx)) CaseConfig::fail(pl.line, "probes.probe", tooFar);
        std::vector<Index> out;
        for (std::size_t i = begin; i < end; ++i)
            if ((particles.initialPosition[i] - point).norm() <= dmin + 1e-6 * dx)
                out.push_back(static_cast<Index>(i));
        return out;
    }

    std::vector<Real> reals(const ProbeLine& pl, std::size_t count) const {
        return c.reals(pl.args, "probes.probe (" + pl.name + ")", count);
    }
};

/// tip_dx X Y / tip_dy X Y: the particles nearest the point.
void parseTip(const ProbeContext& ctx, const ProbeLine& pl, SolidProbeSpec& p) {
    const auto xs = ctx.reals(pl, kDim);
    p.kind = pl.type == "tip_dx" ? SolidProbeSpec::Kind::TipDx : SolidProbeSpec::Kind::TipDy;
    for (int d = 0; d < kDim; ++d)
        p.point[d] = xs[d];
    p.particles =
        ctx.nearestParticles(pl, p.point, 0, ctx.particles.size(),
                             "probe '" + pl.name + "': no solid particle within one spacing (" +
                                 std::to_string(ctx.dx) + " m) of the point");
}

/// surge / heave / pitch [X Y]: the body's rigid motion; the point picks the body.
void parseBodyMotion(const ProbeContext& ctx, const ProbeLine& pl, SolidProbeSpec& p) {
    p.kind = pl.type == "surge"   ? SolidProbeSpec::Kind::Surge
             : pl.type == "heave" ? SolidProbeSpec::Kind::Heave
                                  : SolidProbeSpec::Kind::Pitch;
    const auto xs = ctx.reals(pl, 0);
    if (xs.size() != 0 && xs.size() != static_cast<std::size_t>(kDim))
        CaseConfig::fail(pl.line, "probes.probe",
                         "probe '" + pl.name + "': " + pl.type +
                             " takes no argument or a point X Y (picks the body)");
    if (!xs.empty()) {
        p.point << xs[0], xs[1];
        p.body = ctx.nearestBody(p.point, false);
    }
}

/// flexure X [Y]: the mid-thickness particles at initial x = X of the body nearest.
void parseFlexure(const ProbeContext& ctx, const ProbeLine& pl, SolidProbeSpec& p) {
    p.kind = SolidProbeSpec::Kind::Flexure;
    const auto xs = ctx.reals(pl, 0);
    if (xs.empty() || xs.size() > 2)
        CaseConfig::fail(pl.line, "probes.probe",
                         "probe '" + pl.name +
                             "': flexure takes X [Y] (initial x of the "
                             "mid-thickness point; Y picks the body)");
    p.point << xs[0], xs.size() > 1 ? xs[1] : 0.0;
    p.body = ctx.nearestBody(p.point, xs.size() == 1);
    const SolidBody& body = ctx.bodies[p.body];
    const Vec& lo = ctx.lo[p.body];
    const Vec& hi = ctx.hi[p.body];
    const Vec mid(p.point[0], 0.5 * (lo[kUp] + hi[kUp]));
    p.particles = ctx.nearestParticles(
        pl, mid, body.begin, body.end,
        "probe '" + pl.name + "': x = " + std::to_string(p.point[0]) +
            " is not within one spacing of " + body.name + " (initial x from " +
            std::to_string(lo[0]) + " to " + std::to_string(hi[0]) + ")");
}

/// mooring_tension I: line I in case order.
void parseTension(const ProbeContext& ctx, const ProbeLine& pl, SolidProbeSpec& p) {
    p.kind = SolidProbeSpec::Kind::Tension;
    const Real k = ctx.reals(pl, 1)[0];
    if (!(k >= 1.0 && k <= static_cast<Real>(ctx.moorings) && k == std::floor(k)))
        CaseConfig::fail(pl.line, "probes.probe",
                         "probe '" + pl.name + "': mooring_tension takes the line's number, 1 to " +
                             std::to_string(ctx.moorings) + " (mooring.line in case order)");
    p.line = static_cast<std::size_t>(k) - 1;
}

/// von_mises_max / energy: of the whole solid, no arguments.
void parseWholeSolid(const ProbeLine& pl, SolidProbeSpec& p) {
    p.kind = pl.type == "energy" ? SolidProbeSpec::Kind::Energy : SolidProbeSpec::Kind::VonMisesMax;
    std::istringstream extra(pl.args.text);
    std::string tok;
    if (extra >> tok) CaseConfig::fail(pl.line, "probes.probe", pl.type + " takes no arguments");
}

} // namespace

SolidProbes SolidProbes::fromCase(const CaseConfig& c, const SolidParticles& particles, Real dx,
                                  bool skipFluidTypes, const SolidBodies& bodies,
                                  std::size_t moorings) {
    SolidProbes probes;
    probes.bodies_ = bodies;
    if (probes.bodies_.empty()) probes.bodies_.push_back(SolidBody{"body_1", 0, particles.size()});
    ProbeContext ctx{c, particles, dx, probes.bodies_, moorings, {}, {}};
    ctx.lo.resize(probes.bodies_.size());
    ctx.hi.resize(probes.bodies_.size());
    for (std::size_t b = 0; b < probes.bodies_.size(); ++b)
        initialBounds(particles, probes.bodies_[b], ctx.lo[b], ctx.hi[b]);
    for (const ProbeLine& pl : probeLines(c, kUsage)) {
        const std::string& type = pl.type;
        if (skipFluidTypes && !isSolidProbeType(type)) continue;
        SolidProbeSpec p;
        p.name = pl.name;
        if (type == "tip_dx" || type == "tip_dy")
            parseTip(ctx, pl, p);
        else if (type == "surge" || type == "heave" || type == "pitch")
            parseBodyMotion(ctx, pl, p);
        else if (type == "flexure")
            parseFlexure(ctx, pl, p);
        else if (type == "mooring_tension")
            parseTension(ctx, pl, p);
        else if (type == "von_mises_max" || type == "energy")
            parseWholeSolid(pl, p);
        else if (type == "pressure" || type == "front" || type == "max_speed" ||
                 type == "elevation")
            CaseConfig::fail(pl.line, "probes.probe",
                             "'" + type + "' is a fluid probe; a solid case has " + kUsage);
        else
            CaseConfig::fail(pl.line, "probes.probe",
                             "unknown probe type '" + type + "'; " + kUsage);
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
