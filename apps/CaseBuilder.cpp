#include "apps/CaseBuilder.hpp"

#include "core/Error.hpp"
#include "fluid/Eos.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace floe::app {

namespace {
constexpr Real kInf = std::numeric_limits<Real>::max();

Box readBox(const CaseConfig& c, const CaseValue& v, const std::string& key) {
    const auto xs = c.reals(v, key, 2 * kDim);
    Box b;
    for (int d = 0; d < kDim; ++d) {
        b.lo[d] = xs[d];
        b.hi[d] = xs[kDim + d];
        if (!(b.hi[d] > b.lo[d]))
            CaseConfig::fail(v, key,
                             "the upper corner must exceed the lower corner on every axis "
                             "(expected x0 y0 x1 y1 with x1 > x0, y1 > y0)");
    }
    return b;
}

std::string boxString(const Box& b) {
    std::ostringstream s;
    for (int d = 0; d < kDim; ++d)
        s << (d ? " x " : "") << "[" << b.lo[d] << ", " << b.hi[d] << "]";
    return s.str();
}

void checkWholeCells(const Box& b, Real dx, const std::string& what,
                     std::vector<std::string>& warnings) {
    for (int d = 0; d < kDim; ++d) {
        const Real cells = (b.hi[d] - b.lo[d]) / dx;
        if (std::abs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells)) {
            std::ostringstream s;
            s << what << ": extent " << b.hi[d] - b.lo[d] << " m along axis " << d
              << " is not a whole number of dx = " << dx << " (it holds " << cells << " cells); "
              << std::lround(cells) << " rows are used, i.e. " << std::round(cells) * dx << " m";
            warnings.push_back(s.str());
        }
    }
}

/// True if the case sets any key of `section` (a [wavemaker] or [sponge] section turns it on).
bool hasSection(const CaseConfig& c, const std::string& section) {
    for (const auto& [key, value] : c.flattened())
        if (key.compare(0, section.size() + 1, section + ".") == 0) return true;
    return false;
}

/// The piston wavemaker, Z19 (26)–(27): `layers` columns of dummy particles behind the face
/// x0, from the floor to the tank's top, moved rigidly by X(t) along x. The fluid sees them as
/// Adami dummies whose pressure uses the piston's own acceleration A(t) (NUMERICS §4), so the
/// paddle pushes with the right inertial pressure. The floor under the piston is the tank's
/// bottom wall, which must reach under the fully retracted piston.
BoundaryParticles buildWavemaker(const CaseConfig& c, FluidSetup& s, int wallLayers, bool leftWall,
                                 bool bottomWall) {
    const Real dx = s.params.dx;
    PistonWavemakerParams wp;
    wp.period = c.requiredReal("wavemaker.period", 1e-9, 1e6, "a positive period in seconds");
    wp.height = c.requiredReal("wavemaker.height", 1e-9, 1e3, "a positive wave height in metres");
    wp.rampPeriods = c.real("wavemaker.ramp_periods", 2.0, 0.0, 1e3,
                            "a number of periods >= 0 (0 = abrupt start)");
    wp.madsen = c.boolean("wavemaker.madsen", false);
    wp.gravity = -s.params.gravity[kUp];
    if (!(wp.gravity > 0.0))
        c.fail("wavemaker.period", "a wavemaker needs gravity pointing down (fluid.gravity)");
    const Real x0 = c.real("wavemaker.x0", s.tank.lo[0], s.tank.lo[0], s.tank.hi[0],
                           "a position inside the tank interior (geometry.tank)");
    const int layers = c.integer("wavemaker.layers", wallLayers, 1, 20);
    // Water depth: the top of the water (as built) above the tank floor.
    wp.depth = s.water.hi[kUp] - s.tank.lo[kUp];
    if (s.water.lo[0] < x0 - 1e-9 * dx)
        c.fail("wavemaker.x0", "the water starts at x = " + std::to_string(s.water.lo[0]) +
                                   " m, behind the piston face; fluid blocks must start at or "
                                   "after wavemaker.x0");
    if (leftWall && x0 - layers * dx < s.tank.lo[0] + 1e-9 * dx)
        c.fail("geometry.tank_walls", "the piston (wavemaker.x0 = " + std::to_string(x0) + " m, " +
                                          std::to_string(layers) +
                                          " layers) overlaps the left wall: drop 'left', the "
                                          "wavemaker replaces it");
    try {
        s.wavemaker.emplace(wp);
    } catch (const InputError& e) {
        // PistonWavemaker names the key first; add where it came from.
        const std::string what = e.what();
        const std::string key = what.substr(0, what.find_first_of(" :"));
        if (key == "wavemaker.depth")
            c.fail("geometry.fluid_block", "the water depth for the wavemaker: " + what);
        c.fail(c.has(key) ? key : "wavemaker.height", what);
    }
    s.wavemakerX0 = x0;
    const PistonWavemaker& piston = *s.wavemaker;
    const Real maxRetraction = 0.5 * piston.stroke() + std::abs(piston.secondOrderAmplitude());
    const Real floorEnd = s.tank.lo[0] - wallLayers * dx;
    if (!bottomWall)
        s.warnings.push_back("wavemaker without a bottom wall (geometry.tank_walls)");
    else if (floorEnd > x0 - maxRetraction - layers * dx + 1e-9)
        s.warnings.push_back(
            "the bottom wall ends at x = " + std::to_string(floorEnd) +
            " m but the retracted piston's back reaches x = " +
            std::to_string(x0 - maxRetraction - layers * dx) +
            " m: move the tank's left edge (geometry.tank) left of wavemaker.x0 so that the floor "
            "reaches under the retracted piston");

    BoundaryParticles set;
    set.name = "wavemaker";
    Box column = s.tank;
    column.lo[0] = x0 - layers * dx;
    column.hi[0] = x0;
    const Real dV = std::pow(dx, kDim);
    for (const Vec& x : fillBox(column, dx))
        set.add(x, dV);
    const Field<Vec> rest = set.position;
    set.motion = [piston, rest](Real t, BoundaryParticles& b) {
        const Real X = piston.displacement(t), U = piston.velocity(t), A = piston.acceleration(t);
        for (std::size_t i = 0; i < b.size(); ++i) {
            b.position[i] = rest[i];
            b.position[i][0] += X;
            b.velocity[i] = Vec::Zero();
            b.velocity[i][0] = U;
            b.acceleration[i] = Vec::Zero();
            b.acceleration[i][0] = A;
        }
    };
    return set;
}

/// The Z19 (28) sponge; it must lie inside the tank, downstream of the piston.
SpongeLayer readSponge(const CaseConfig& c, const FluidSetup& s) {
    SpongeParams sp;
    const Real xMin = s.wavemaker ? s.wavemakerX0 : s.tank.lo[0];
    sp.start = c.requiredReal("sponge.start", -kInf, kInf, "a position in metres");
    if (!(sp.start > xMin && sp.start < s.tank.hi[0]))
        c.fail("sponge.start", "the sponge must start inside the tank, in (" +
                                   std::to_string(xMin) + ", " + std::to_string(s.tank.hi[0]) +
                                   ") m (after the wavemaker, before the right end)");
    sp.length = c.requiredReal("sponge.length", 1e-9, kInf, "a positive length in metres");
    if (sp.start + sp.length > s.tank.hi[0] + 1e-9 * s.params.dx)
        c.fail("sponge.length", "the sponge ends at x = " + std::to_string(sp.start + sp.length) +
                                    " m, beyond the tank's right end x = " +
                                    std::to_string(s.tank.hi[0]) + " m (geometry.tank)");
    sp.ca = c.real("sponge.ca", 0.1, 1e-12, 1.0, "a factor in (0, 1]");
    sp.na = c.real("sponge.na", 6.0, 1e-12, 1e3, "an exponent > 0");
    sp.dtRef = c.real("sponge.dt_ref", 0.0, 0.0, 1e6, "a time >= 0 in seconds (0: Z19's form)");
    if (c.has("sponge.left_length")) {
        if (s.wavemaker)
            c.fail("sponge.left_length", "a left layer would damp the wavemaker's waves; it is "
                                         "for tanks without a wavemaker");
        sp.leftEnd = s.tank.lo[0];
        sp.leftLength =
            c.requiredReal("sponge.left_length", 1e-9, kInf, "a positive length in metres");
        if (sp.leftEnd + sp.leftLength > sp.start)
            c.fail("sponge.left_length",
                   "the left layer ends at x = " + std::to_string(sp.leftEnd + sp.leftLength) +
                       " m, past sponge.start = " + std::to_string(sp.start) +
                       " m: the layers overlap");
    }
    return SpongeLayer(sp);
}
} // namespace

double latticeSites(const Vec& lo, const Vec& hi, Real dx) {
    double sites = 1.0;
    for (int d = 0; d < kDim; ++d)
        sites *= std::max(1.0, static_cast<double>((hi[d] - lo[d]) / dx));
    return sites;
}

std::vector<Vec> fillBox(const Box& box, Real dx) {
    IVec n;
    for (int d = 0; d < kDim; ++d)
        n[d] = std::max(0, static_cast<int>(std::lround((box.hi[d] - box.lo[d]) / dx)));
    std::vector<Vec> pts;
    std::size_t total = 1;
    for (int d = 0; d < kDim; ++d)
        total *= static_cast<std::size_t>(n[d]);
    pts.reserve(total);
    IVec k = IVec::Zero();
    for (std::size_t m = 0; m < total; ++m) {
        std::size_t rest = m;
        for (int d = 0; d < kDim; ++d) {
            k[d] = static_cast<int>(rest % static_cast<std::size_t>(n[d]));
            rest /= static_cast<std::size_t>(n[d]);
        }
        Vec x;
        for (int d = 0; d < kDim; ++d)
            x[d] = box.lo[d] + (k[d] + 0.5) * dx;
        pts.push_back(x);
    }
    return pts;
}

namespace {
void checkSiteCount(const CaseConfig& c, const Box& b, Real dx, const std::string& what) {
    const double sites = latticeSites(b.lo, b.hi, dx);
    if (!(sites <= kMaxLatticeSites)) {
        std::ostringstream m;
        m << "a spacing of " << dx << " m gives about " << sites << " particle sites in " << what
          << "; at most " << kMaxLatticeSites << " are allowed";
        c.fail("case.dx", m.str());
    }
}

/// [case] and [fluid]: the fluid's parameters (the watchdog domain is set later, from the tank).
FluidParameters readFluidParameters(const CaseConfig& c) {
    FluidParameters p;
    p.dx = c.requiredReal("case.dx", 1e-9, 1e3, "a positive length in metres");
    if (p.dx <= 0.0) c.fail("case.dx", "must be positive");
    p.kappa = c.real("case.kappa", 1.3, 1.0, 2.5, "a ratio h/dx in [1, 2.5]");
    p.rho0 = c.real("fluid.rho0", 1000.0, 1e-6, 1e6, "a positive density in kg/m^3");
    Vec g = Vec::Zero();
    g[kUp] = -9.81;
    p.gravity = c.vec("fluid.gravity", g);
    const Real uMax = c.requiredReal("fluid.u_max", 1e-9, 1e6, "a positive speed in m/s");
    const Real factor =
        c.real("fluid.sound_speed_factor", 10.0, 1.0, 1000.0, "a number in [1, 1000]");
    p.soundSpeed = factor * uMax;
    p.gamma = c.real("fluid.gamma", 7.0, 1.0, 10.0, "an exponent in [1, 10]");
    p.delta = c.real("fluid.delta", 0.1, 0.0, 1.0, "a coefficient in [0, 1]");
    p.alpha = c.real("fluid.alpha", 0.02, 0.0, 1.0, "a coefficient in [0, 1]");
    p.xsph = c.real("fluid.xsph", 0.0, 0.0, 1.0, "a coefficient in [0, 1]");
    p.cfl = c.real("fluid.cfl", 0.2, 1e-6, 2.0, "a factor in (0, 2]");
    p.reorderInterval = c.integer("fluid.reorder_interval", 25, 0, 1000000);
    const std::string pairLoops = c.text("fluid.pair_loops", "full");
    if (pairLoops != "full" && pairLoops != "half")
        c.fail("fluid.pair_loops", "unknown value '" + pairLoops + "'; allowed: full half");
    p.halfPairs = pairLoops == "half";
    const std::string gradient = c.text("fluid.delta_gradient", "end_of_step");
    if (gradient != "end_of_step" && gradient != "mid_step")
        c.fail("fluid.delta_gradient",
               "unknown value '" + gradient + "'; allowed: end_of_step mid_step");
    p.midStepDensityGradient = gradient == "mid_step";
    if (p.midStepDensityGradient && !p.halfPairs)
        c.fail("fluid.delta_gradient", "mid_step needs fluid.pair_loops = half");
    return p;
}

/// Which sides of the tank have walls (geometry.tank_walls).
struct TankSides {
    bool left = false, right = false, bottom = false, top = false;
};

TankSides readTankSides(const CaseConfig& c) {
    TankSides t;
    std::istringstream sides(c.text("geometry.tank_walls", "left right bottom"));
    for (std::string w; sides >> w;) {
        if (w == "left")
            t.left = true;
        else if (w == "right")
            t.right = true;
        else if (w == "bottom")
            t.bottom = true;
        else if (w == "top")
            t.top = true;
        else
            c.fail("geometry.tank_walls",
                   "unknown side '" + w + "'; allowed: left right bottom top");
    }
    return t;
}

/// The tank's wall particles: `layers` layers outside the interior on the chosen sides.
BoundaryParticles buildTankWalls(const CaseConfig& c, const Box& tank, const TankSides& sides,
                                 int layers, Real dx) {
    Box outer = tank;
    const Real t = layers * dx;
    outer.lo.array() -= t;
    outer.hi.array() += t;
    BoundaryParticles walls;
    walls.name = "walls";
    const Real dV = std::pow(dx, kDim);
    for (const Vec& x : fillBox(outer, dx)) {
        if (tank.contains(x)) continue;
        const bool onSide =
            (sides.left && x[0] < tank.lo[0]) || (sides.right && x[0] > tank.hi[0]) ||
            (sides.bottom && x[kUp] < tank.lo[kUp]) || (sides.top && x[kUp] > tank.hi[kUp]);
        // without a top wall, the side walls end at the tank's top
        if (onSide && (sides.top || x[kUp] < tank.hi[kUp])) walls.add(x, dV);
    }
    if (walls.size() == 0) c.fail("geometry.tank_walls", "no wall particles were made");
    return walls;
}

/// Solid wall blocks (obstacles, the rigid wall above a gate's clamp), added to s.boundaries;
/// returns their boxes.
std::vector<Box> buildWallBlocks(const CaseConfig& c, Real dx, FluidSetup& s) {
    std::vector<Box> wallBlocks;
    const Real dV = std::pow(dx, kDim);
    for (const CaseValue& v : c.all("geometry.wall_block")) {
        const Box b = readBox(c, v, "geometry.wall_block");
        checkWholeCells(b, dx, v.where + ": geometry.wall_block", s.warnings);
        checkSiteCount(c, b, dx, v.where + ": geometry.wall_block");
        wallBlocks.push_back(b);
        BoundaryParticles blk;
        blk.name = "wall_block_" + std::to_string(wallBlocks.size());
        for (const Vec& x : fillBox(b, dx))
            blk.add(x, dV);
        s.boundaries.push_back(std::move(blk));
    }
    return wallBlocks;
}

/// Water blocks into s.fluid (and their extent into s.water), in hydrostatic equilibrium below
/// their own top if asked (fluid.hydrostatic). Each must lie in the tank, when there is one,
/// and clear of every wall block.
void buildWaterBlocks(const CaseConfig& c, const FluidParameters& p, bool haveTank,
                      const std::vector<Box>& wallBlocks, FluidSetup& s) {
    const bool hydrostatic = c.boolean("fluid.hydrostatic", true);
    const TaitEos eos(p.rho0, p.soundSpeed, p.gamma);
    const Real dV = std::pow(p.dx, kDim);
    const auto& blocks = c.all("geometry.fluid_block");
    s.water.lo = Vec::Constant(kInf);
    s.water.hi = Vec::Constant(-kInf);
    if (blocks.empty())
        throw InputError(c.file().string() + ": no geometry.fluid_block given (a fluid case needs "
                                             "at least one rectangle of water x0 y0 x1 y1)");
    for (const CaseValue& v : blocks) {
        const Box b = readBox(c, v, "geometry.fluid_block");
        if (haveTank && !s.tank.contains(b.lo, 1e-9 * p.dx))
            CaseConfig::fail(v, "geometry.fluid_block",
                             "the block " + boxString(b) + " lies outside the tank interior " +
                                 boxString(s.tank) + " (geometry.tank)");
        if (haveTank && !s.tank.contains(b.hi, 1e-9 * p.dx))
            CaseConfig::fail(v, "geometry.fluid_block",
                             "the block " + boxString(b) + " extends outside the tank interior " +
                                 boxString(s.tank) + " (geometry.tank)");
        for (const Box& w : wallBlocks) {
            bool overlap = true;
            for (int d = 0; d < kDim; ++d)
                overlap = overlap && b.lo[d] < w.hi[d] - 1e-9 && w.lo[d] < b.hi[d] - 1e-9;
            if (overlap)
                CaseConfig::fail(v, "geometry.fluid_block",
                                 "the block overlaps the wall block " + boxString(w));
        }
        checkWholeCells(b, p.dx, v.where + ": geometry.fluid_block", s.warnings);
        checkSiteCount(c, b, p.dx, v.where + ": geometry.fluid_block");
        const Real top = b.lo[kUp] + std::round((b.hi[kUp] - b.lo[kUp]) / p.dx) * p.dx;
        Box built = b;
        for (int d = 0; d < kDim; ++d)
            built.hi[d] = b.lo[d] + std::round((b.hi[d] - b.lo[d]) / p.dx) * p.dx;
        s.water.lo = s.water.lo.cwiseMin(built.lo);
        s.water.hi = s.water.hi.cwiseMax(built.hi);
        for (const Vec& x : fillBox(b, p.dx)) {
            const Real depth = top - x[kUp];
            const Real rho = hydrostatic ? eos.density(-p.rho0 * p.gravity[kUp] * depth) : p.rho0;
            s.fluid.add(x, rho, rho * dV); // V = dx^d initially, whatever the density
        }
    }
}

/// The watchdog's domain: the tank with its walls and generous head room for splashes, or
/// everywhere without a tank.
void setWatchdogDomain(FluidParameters& p, const Box* tank, int layers) {
    if (tank == nullptr) {
        p.domainMin = Vec::Constant(-kInf);
        p.domainMax = Vec::Constant(kInf);
        return;
    }
    const Real t = layers * p.dx;
    const Real height = tank->hi[kUp] - tank->lo[kUp];
    p.domainMin = tank->lo.array() - t;
    p.domainMax = tank->hi.array() + t;
    p.domainMax[kUp] = tank->hi[kUp] + 2.0 * height + t;
}
} // namespace

FluidSetup buildFluidCase(const CaseConfig& c) {
    FluidSetup s;
    s.params = readFluidParameters(c);
    FluidParameters& p = s.params;
    const Real h = p.kappa * p.dx;
    const int defaultLayers = static_cast<int>(std::ceil(2.0 * h / p.dx - 1e-9));
    const int layers = c.integer("geometry.wall_layers", defaultLayers, 1, 20);

    const bool haveTank = c.has("geometry.tank");
    TankSides sides;
    if (haveTank) {
        s.tank = readBox(c, c.value("geometry.tank"), "geometry.tank");
        checkWholeCells(s.tank, p.dx, "geometry.tank", s.warnings);
        checkSiteCount(c, s.tank, p.dx, "geometry.tank");
        sides = readTankSides(c);
        s.boundaries.push_back(buildTankWalls(c, s.tank, sides, layers, p.dx));
    }
    const std::vector<Box> wallBlocks = buildWallBlocks(c, p.dx, s);
    buildWaterBlocks(c, p, haveTank, wallBlocks, s);
    if (!haveTank && wallBlocks.empty())
        s.warnings.push_back("no geometry.tank and no geometry.wall_block: the fluid is unbounded");

    if (hasSection(c, "wavemaker")) {
        if (!haveTank)
            c.fail("wavemaker.period",
                   "a wavemaker needs geometry.tank (its floor sets the depth)");
        s.boundaries.push_back(buildWavemaker(c, s, layers, sides.left, sides.bottom));
    }
    if (hasSection(c, "sponge")) {
        if (!haveTank) c.fail("sponge.start", "a sponge layer needs geometry.tank");
        s.sponge.emplace(readSponge(c, s));
    }
    setWatchdogDomain(p, haveTank ? &s.tank : nullptr, layers);
    return s;
}

} // namespace floe::app
