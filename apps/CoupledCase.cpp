#include "apps/CoupledCase.hpp"

#include "core/Error.hpp"
#include "coupling/SchemeTable.hpp"

#include <sstream>

namespace floe::app {

std::unique_ptr<InterfaceScheme> readScheme(const CaseConfig& c, std::string& name) {
    name = c.text("coupling.scheme", "zhang2019");
    const SchemeEntry* entry = nullptr;
    for (const auto& e : schemeTable())
        if (e.name == name) entry = &e;
    if (!entry)
        c.fail("coupling.scheme",
               "'" + name + "' is not a known interface scheme; allowed: " + schemeNames());
    SchemeConstants values;
    for (const auto& k : entry->constants) {
        const std::string key = "coupling." + k.key;
        if (!c.has(key)) continue;
        std::ostringstream allowed;
        allowed << k.meaning << ", in [" << k.min << ", " << k.max << "]";
        values[k.key] = c.real(key, k.value, k.min, k.max, allowed.str());
    }
    return makeScheme(name, values);
}

void rejectOverlaps(const CaseConfig& c, const FluidSetup& f, const SolidSetup& s) {
    const Real gap = 0.5 * (f.params.dx + s.dx) * (1.0 - 1e-6);
    const Real gap2 = gap * gap;
    Vec lo = Vec::Constant(1e300), hi = Vec::Constant(-1e300);
    for (const Vec& x : s.particles.position) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    auto near = [&](const Vec& y) {
        if (((y.array() < lo.array() - gap).any()) || ((y.array() > hi.array() + gap).any()))
            return false;
        for (const Vec& x : s.particles.position)
            if ((x - y).squaredNorm() < gap2) return true;
        return false;
    };
    for (const BoundaryParticles& b : f.boundaries)
        for (const Vec& y : b.position)
            if (near(y))
                c.fail("solid.plate", "the solid overlaps the wall set '" + b.name +
                                          "' (a wall particle at (" + std::to_string(y[0]) + ", " +
                                          std::to_string(y[kUp]) +
                                          ") lies inside it); leave the solid's rectangles clear "
                                          "of geometry.tank walls and geometry.wall_block");
    if (!f.tank.empty())
        for (std::size_t k = 0; k < s.plates.size(); ++k) {
            const floe::Box& b = s.plates[k];
            if (!f.tank.contains(b.lo, 1e-9) || !f.tank.contains(b.hi, 1e-9)) {
                const auto& lines = c.all("solid.plate");
                CaseConfig::fail(lines[k], "solid.plate",
                                 "the plate is not inside the tank interior (geometry.tank)");
            }
        }
}

std::size_t carveFluid(FluidSetup& f, const SolidSetup& s) {
    const Real reach = 0.5 * f.params.dx * (1.0 - 1e-6);
    FluidParticles& p = f.fluid;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        bool covered = false;
        for (const floe::Box& b : s.plates) {
            const Vec d = (b.lo - p.position[i]).cwiseMax(p.position[i] - b.hi);
            if (d.maxCoeff() < reach) covered = true;
        }
        if (covered) continue;
        if (kept != i) p.visitFields([&](const char*, auto& field) { field[kept] = field[i]; });
        ++kept;
    }
    const std::size_t removed = p.size() - kept;
    p.resize(kept);
    return removed;
}

} // namespace floe::app
