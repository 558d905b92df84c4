#include "apps/CaseLoads.hpp"

#include "solid/PointLoad.hpp"

#include <cmath>
#include <sstream>

namespace floe::app {

namespace {

/// Between `least` and `most` finite numbers.
std::vector<Real> numbers(const CaseConfig& c, const CaseValue& v, const std::string& key,
                          std::size_t least, std::size_t most, const std::string& usage) {
    const std::vector<Real> xs = c.reals(v, key, 0);
    if (xs.size() < least || xs.size() > most)
        CaseConfig::fail(
            v, key, "expected " + usage + " (" + std::to_string(xs.size()) + " numbers given)");
    for (Real x : xs)
        if (!std::isfinite(x)) CaseConfig::fail(v, key, "every value must be finite; " + usage);
    return xs;
}

std::string point(const Vec& x) {
    std::ostringstream s;
    s << "(" << x[0] << ", " << x[kUp] << ")";
    return s.str();
}

/// The particles of the material point X (within one spacing), or bad input naming the line.
Field<Index> onTheSolid(const CaseValue& v, const std::string& key, const std::string& what,
                        const SolidParticles& solid, const Vec& X, Real dx) {
    Field<Index> at = nearestMaterialPoint(solid, X, dx, dx);
    if (at.empty())
        CaseConfig::fail(v, key,
                         what + " " + point(X) +
                             " is not on the solid: no solid particle within one spacing (" +
                             std::to_string(dx) + " m) of it");
    return at;
}

} // namespace

CaseLoads readCaseLoads(const CaseConfig& c, const SolidParticles& solid, Real dx,
                        const std::optional<Box>& tank) {
    CaseLoads out;
    const std::string mooringUsage = "XA YA XB YB STIFFNESS [REST_LENGTH]";
    for (const CaseValue& v : c.all("mooring.line")) {
        const auto xs = numbers(c, v, "mooring.line", 5, 6, mooringUsage);
        Vec a, b;
        a << xs[0], xs[1];
        b << xs[2], xs[3];
        const Real k = xs[4];
        if (!(k >= 0.0))
            CaseConfig::fail(v, "mooring.line",
                             "the stiffness must be >= 0 [N/m per metre of span]; " + mooringUsage);
        Field<Index> at = onTheSolid(v, "mooring.line", "the attachment point", solid, a, dx);
        if (tank && !tank->contains(b, 1e-9))
            CaseConfig::fail(v, "mooring.line",
                             "the anchor " + point(b) + " lies outside the tank interior (" +
                                 point(tank->lo) + " to " + point(tank->hi) + ", geometry.tank)");
        Vec a0 = Vec::Zero();
        for (Index i : at)
            a0 += solid.initialPosition[static_cast<std::size_t>(i)];
        a0 /= static_cast<Real>(at.size());
        const Real rest = xs.size() > 5 ? xs[5] : (b - a0).norm();
        if (!(rest >= 0.0))
            CaseConfig::fail(v, "mooring.line",
                             "the rest length must be >= 0 [m]; " + mooringUsage);
        auto line = std::make_unique<MooringLine>(std::move(at), b, k, rest);
        out.moorings.push_back(line.get());
        out.loads.add(std::move(line));
    }
    const std::string loadUsage = "X Y FX FY [RAMP_TIME]";
    for (const CaseValue& v : c.all("load.point")) {
        const auto xs = numbers(c, v, "load.point", 4, 5, loadUsage);
        Vec x, f;
        x << xs[0], xs[1];
        f << xs[2], xs[3];
        const Real ramp = xs.size() > 4 ? xs[4] : 0.0;
        if (!(ramp >= 0.0))
            CaseConfig::fail(v, "load.point", "the ramp time must be >= 0 [s]; " + loadUsage);
        Field<Index> at = onTheSolid(v, "load.point", "the point", solid, x, dx);
        out.loads.add(std::make_unique<PointLoad>(std::move(at), f, ramp));
    }
    return out;
}

} // namespace floe::app
