#include "apps/SolidCase.hpp"

#include "apps/CaseBuilder.hpp"

#include "core/Error.hpp"
#include "solid/PlateBuilder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace floe::app {

namespace {

/// A number with no range check of its own: the caller checks it and names the rule.
Real anyReal(const CaseConfig& c, const std::string& key, Real fallback) {
    return c.real(key, fallback, -1e300, 1e300, "a number");
}

ElasticMaterial readMaterial(const CaseConfig& c) {
    // The same rules as ElasticMaterial's constructor, checked here so that the message names
    // the key and its line instead of the constructor's generic text.
    const Real rho0 = anyReal(c, "solid.rho0", 1000.0);
    if (!(rho0 > 0.0)) c.fail("solid.rho0", "the density must be positive [kg/m^3]");
    if (!c.has("solid.E")) c.fail("solid.E", "missing: Young's modulus [Pa] of the solid");
    const Real E = anyReal(c, "solid.E", 0.0);
    if (!(E > 0.0)) c.fail("solid.E", "Young's modulus must be positive [Pa]");
    if (!c.has("solid.nu")) c.fail("solid.nu", "missing: Poisson ratio of the solid");
    const Real nu = anyReal(c, "solid.nu", 0.0);
    if (!(nu > -1.0 && nu < 0.5))
        c.fail("solid.nu", "the Poisson ratio must lie in (-1, 0.5) (0.5 is incompressible, "
                           "which a weakly compressible solid cannot represent)");
    const std::string plane = c.text("solid.plane", "strain");
    if (plane != "strain" && plane != "stress")
        c.fail("solid.plane", "unknown plane state; allowed: strain (epsilon_zz = 0, the "
                              "default) | stress (sigma_zz = 0)");
    return ElasticMaterial(E, nu, rho0,
                           plane == "stress" ? PlaneState::Stress : PlaneState::Strain);
}

SolidParameters readParameters(const CaseConfig& c) {
    SolidParameters p;
    p.kappa = c.real("solid.kappa", p.kappa, 1.0, 3.0, "a ratio h/dx in [1, 3]");
    p.alpha = c.real("solid.alpha", p.alpha, 0.0, 1e3, "a non-negative viscosity coefficient");
    // Z19 (20)'s 0.3 by default; docs/PERFORMANCE.md ("Solid step factor") has the measured
    // stability limits of the plate, above which a case may choose its own
    p.dtFactor = c.real("solid.cfl", p.dtFactor, 1e-6, 1.0, "a factor in (0, 1]");
    p.neighbourSkin = c.real("solid.neighbour_skin", p.neighbourSkin, 0.0, 1.0,
                             "a fraction of the kernel support in [0, 1]");
    p.artificialStressEpsilon = c.real("solid.artificial_stress", p.artificialStressEpsilon, 0.0,
                                       1.0, "an artificial-stress epsilon in [0, 1]");
    p.artificialStressExponent =
        c.integer("solid.artificial_stress_exponent", p.artificialStressExponent, 1, 16);
    const std::string form = c.text("solid.momentum_form", "total_lagrangian");
    if (form == "total_lagrangian")
        p.momentumForm = MomentumForm::TotalLagrangian;
    else if (form == "z19")
        p.momentumForm = MomentumForm::Z19;
    else if (form == "sfdi_adjoint")
        p.momentumForm = MomentumForm::SfdiAdjoint;
    else
        c.fail("solid.momentum_form", "unknown form; allowed: total_lagrangian z19 sfdi_adjoint");
    const std::string law = c.text("solid.law", "hooke_jaumann");
    if (law == "hooke_jaumann")
        p.law = ConstitutiveLaw::HookeJaumann;
    else if (law == "saint_venant_kirchhoff")
        p.law = ConstitutiveLaw::SaintVenantKirchhoff;
    else
        c.fail("solid.law", "unknown law; allowed: hooke_jaumann (Z19, the default) | "
                            "saint_venant_kirchhoff");
    if (p.law == ConstitutiveLaw::SaintVenantKirchhoff &&
        p.momentumForm != MomentumForm::TotalLagrangian)
        c.fail("solid.law", "saint_venant_kirchhoff needs solid.momentum_form = total_lagrangian "
                            "(the only form that carries the deformation gradient F)");
    const std::string gradient = c.text("solid.velocity_gradient", "sfdi");
    if (gradient == "sfdi")
        p.velocityGradient = VelocityGradient::Sfdi;
    else if (gradient == "kernel")
        p.velocityGradient = VelocityGradient::Kernel;
    else if (gradient == "kernel_corrected")
        p.velocityGradient = VelocityGradient::KernelCorrected;
    else
        c.fail("solid.velocity_gradient",
               "unknown gradient; allowed: sfdi kernel kernel_corrected");
    if (p.velocityGradient != VelocityGradient::Sfdi && p.momentumForm != MomentumForm::Z19)
        c.fail("solid.velocity_gradient",
               "needs solid.momentum_form = z19 (total_lagrangian and sfdi_adjoint are the adjoint "
               "of the SFDI gradient)");
    const std::string pairs = c.text("solid.pairs", "current");
    if (pairs == "current")
        p.pairs = SolidPairs::Current;
    else if (pairs == "reference")
        p.pairs = SolidPairs::Reference;
    else
        c.fail("solid.pairs", "unknown choice; allowed: current reference");
    if (p.pairs == SolidPairs::Reference && p.momentumForm != MomentumForm::TotalLagrangian)
        c.fail("solid.pairs", "reference needs solid.momentum_form = total_lagrangian (the only "
                              "form that has reference pairs)");
    p.gravity = c.vec("solid.gravity", Vec::Zero());
    p.validate(); // every member is range-checked above; this guards the remaining defaults
    return p;
}

floe::Box readBox(const CaseConfig& c, const CaseValue& v, const std::string& key) {
    const auto xs = c.reals(v, key, 2 * kDim);
    floe::Box b{Vec::Zero(), Vec::Zero()};
    for (int d = 0; d < kDim; ++d) {
        b.lo[d] = xs[static_cast<std::size_t>(d)];
        b.hi[d] = xs[static_cast<std::size_t>(kDim + d)];
        if (!(b.hi[d] > b.lo[d]))
            CaseConfig::fail(v, key, "expected x0 y0 x1 y1 with x1 > x0 and y1 > y0");
    }
    return b;
}

bool overlaps(const floe::Box& a, const floe::Box& b) {
    return (a.lo.array() < b.hi.array()).all() && (b.lo.array() < a.hi.array()).all();
}

/// Distance between two boxes (0 when they touch or overlap).
Real boxGap(const floe::Box& a, const floe::Box& b) {
    const Vec gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(Vec::Zero());
    return gap.norm();
}

} // namespace

io::ParticleSetView solidView(const SolidParticles& p, SolidViewBuffers& b) {
    const std::size_t n = p.size();
    b.displacement.resize(n);
    b.sxx.resize(n);
    b.syy.resize(n);
    b.sxy.resize(n);
    b.szz.resize(n);
    b.vonMises.resize(n);
    b.clamped.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        b.displacement[i] = p.displacement(i);
        b.sxx[i] = p.stress[i](0, 0);
        b.syy[i] = p.stress[i](kUp, kUp);
        b.sxy[i] = p.stress[i](0, kUp);
        // in 3-D σ_zz is a component of `stress`; in 2-D plane strain it is carried apart
        b.szz[i] = kDim == 2 ? p.stressZZ[i] : p.stress[i](kDim - 1, kDim - 1);
        b.vonMises[i] = floe::vonMises(p.stress[i], p.stressZZ[i]);
        b.clamped[i] = p.clamped[i];
    }
    io::ParticleSetView v;
    v.name = "solid";
    v.position = p.position;
    v.scalars = {{"sxx", b.sxx},
                 {"syy", b.syy},
                 {"sxy", b.sxy},
                 {"szz", b.szz},
                 {"von_mises", b.vonMises},
                 {"density", p.density},
                 {"clamped", b.clamped}};
    v.vectors = {{"displacement", b.displacement}, {"velocity", p.velocity}};
    return v;
}

Real plateOmega(const SolidSetup& s) {
    Real ylo = 1e300, yhi = -1e300;
    for (const Vec& x : s.particles.initialPosition) {
        ylo = std::min(ylo, x[kUp]);
        yhi = std::max(yhi, x[kUp]);
    }
    const Real H = yhi - ylo + s.dx;
    const Real k = GrayCantilever::kL / s.gray->length;
    const ElasticMaterial& m = s.material;
    // Plate theory, E/(1 − ν²) in plane strain and E in plane stress (ElasticMaterial::
    // bendingModulus), written out so that the plane-strain value keeps its rounding.
    const Real poisson =
        m.plane() == PlaneState::Strain ? 1.0 - std::pow(m.poissonRatio(), 2) : 1.0;
    return std::sqrt(m.youngsModulus() * H * H * std::pow(k, 4) /
                     (12.0 * m.referenceDensity() * poisson));
}

void rejectKeysOfOtherMode(const CaseConfig& c, bool solid) {
    // A key the run would ignore is a mistake in the case (a fluid block in a solid case does
    // not make a coupled run), so it is reported like an unknown key.
    // reference.series and reference.primary compare a coupled run's tip with others: in
    // both lists, so they are reported in either single mode.
    static const std::vector<std::string> fluidOnly = {
        "fluid.",    "geometry.",       "wavemaker.",       "sponge.",          "dam_break.",
        "coupling.", "reference.front", "reference.series", "reference.primary"};
    static const std::vector<std::string> solidOnly = {
        "solid.",   "initial.", "reference.tip",    "coupling.",
        "mooring.", "load.",    "reference.series", "reference.primary"};
    for (const auto& [key, value] : c.flattened())
        for (const std::string& prefix : solid ? fluidOnly : solidOnly)
            if (key.rfind(prefix, 0) == 0)
                c.fail(key, std::string("not used in ") + (solid ? "solid" : "fluid") +
                                " mode (case.mode = " + (solid ? "solid" : "fluid") + ")");
}

namespace {

/// solid.plate rectangles, checked: not overlapping an earlier one, not too many sites.
std::vector<floe::Box> readPlates(const CaseConfig& c, Real dx) {
    const auto& plates = c.all("solid.plate");
    if (plates.empty()) c.fail("solid.plate", "a solid case needs at least one plate x0 y0 x1 y1");
    std::vector<floe::Box> boxes;
    for (const CaseValue& v : plates) {
        const floe::Box b = readBox(c, v, "solid.plate");
        for (const floe::Box& other : boxes)
            if (overlaps(b, other)) CaseConfig::fail(v, "solid.plate", "overlaps an earlier plate");
        boxes.push_back(b);
        const double sites = latticeSites(b.lo, b.hi, dx);
        if (!(sites <= kMaxLatticeSites)) {
            std::ostringstream m;
            m << (c.has("solid.dx") ? "solid.dx" : "case.dx") << " = " << dx << " m gives about "
              << sites << " particle sites in this plate; at most " << kMaxLatticeSites
              << " are allowed";
            CaseConfig::fail(v, "solid.plate", m.str());
        }
    }
    return boxes;
}

/// For each plate, the first plate of the group of plates touching it (one body each); plates
/// apart by less than the kernel's reach `reach` without touching are an error.
std::vector<std::size_t>
groupTouchingPlates(const CaseConfig& c, const std::vector<floe::Box>& boxes, Real dx, Real reach) {
    const auto& plates = c.all("solid.plate");
    std::vector<std::size_t> group(boxes.size());
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        group[k] = k;
        for (std::size_t j = 0; j < k; ++j) {
            const Real gap = boxGap(boxes[j], boxes[k]);
            if (gap < 0.5 * dx) {
                const std::size_t from = group[k], to = group[j];
                for (std::size_t& g : group)
                    if (g == from) g = to;
            } else if (gap < reach) {
                CaseConfig::fail(
                    plates[k], "solid.plate",
                    "lies " + std::to_string(gap) + " m from the plate " + std::to_string(j + 1) +
                        ", closer than the solid kernel's reach 2h_s = " + std::to_string(reach) +
                        " m: the two would be bonded as one solid; let them touch "
                        "(one body) or leave at least 2h_s between them");
            }
        }
    }
    return group;
}

/// The particles of every body, a body's plates one after another (s.particles, s.bodies).
void buildBodies(const CaseConfig& c, const std::vector<std::size_t>& group, SolidSetup& s) {
    const auto& plates = c.all("solid.plate");
    const std::vector<floe::Box>& boxes = s.plates;
    SolidParticles& all = s.particles;
    for (std::size_t root = 0; root < boxes.size(); ++root) {
        if (group[root] != root) continue;
        SolidBody body;
        body.name = "body_" + std::to_string(s.bodies.size() + 1);
        body.begin = all.size();
        for (std::size_t k = root; k < boxes.size(); ++k) {
            if (group[k] != root) continue;
            SolidParticles one;
            try {
                one = PlateBuilder::rectangle(boxes[k].lo, boxes[k].hi, s.dx,
                                              s.material.referenceDensity());
            } catch (const InputError& e) {
                CaseConfig::fail(plates[k], "solid.plate", e.what());
            }
            all.append(one);
        }
        body.end = all.size();
        s.bodies.push_back(body);
    }
}

void applyClamps(const CaseConfig& c, SolidSetup& s) {
    for (const CaseValue& v : c.all("solid.clamp")) {
        const floe::Box b = readBox(c, v, "solid.clamp");
        try {
            s.clamped += PlateBuilder::clamp(s.particles, b);
        } catch (const InputError&) {
            CaseConfig::fail(v, "solid.clamp", "the region holds no solid particle");
        }
    }
}

/// [initial]: none, or Gray's first-mode velocity of a cantilever (gray_cantilever).
void applyInitialProfile(const CaseConfig& c, SolidSetup& s) {
    const std::string profile = c.text("initial.profile", "none");
    if (profile == "gray_cantilever") {
        GrayCantilever g;
        g.vf = c.real("initial.vf", g.vf, -1.0, 1.0, "a tip speed / sound speed in [-1, 1]");
        if (!c.has("initial.clamp_x"))
            c.fail("initial.clamp_x", "missing: x of the clamp edge [m] (gray_cantilever)");
        g.clampX = anyReal(c, "initial.clamp_x", 0.0);
        if (!c.has("initial.length"))
            c.fail("initial.length", "missing: the free length L [m] (gray_cantilever)");
        g.length = c.requiredReal("initial.length", 1e-9, 1e6, "a positive length in metres");
        const Real cs = s.material.bulkSoundSpeed();
        SolidParticles& all = s.particles;
        for (std::size_t i = 0; i < all.size(); ++i)
            all.velocity[i][kUp] = grayCantileverVelocity(all.position[i][0] - g.clampX, g.length,
                                                          GrayCantilever::kL, g.vf, cs);
        s.gray = g;
    } else if (profile == "none") {
        for (const char* key : {"initial.vf", "initial.clamp_x", "initial.length"})
            if (c.has(key)) c.fail(key, "only used with initial.profile = gray_cantilever");
    } else {
        c.fail("initial.profile", "unknown profile; allowed: none gray_cantilever");
    }
}

} // namespace

SolidSetup buildSolidCase(const CaseConfig& c) {
    SolidSetup s;
    s.material = readMaterial(c);
    s.params = readParameters(c);
    const std::string threads = c.text("solid.threads", "adaptive");
    if (threads == "adaptive")
        s.threads = SolidSolver::ThreadPolicy::Adaptive;
    else if (threads == "team")
        s.threads = SolidSolver::ThreadPolicy::Team;
    else if (threads == "one")
        s.threads = SolidSolver::ThreadPolicy::One;
    else
        c.fail("solid.threads", "unknown choice; allowed: adaptive team one");
    s.dx = c.has("solid.dx") ? c.requiredReal("solid.dx", 1e-9, 1e3, "a positive spacing in metres")
                             : c.requiredReal("case.dx", 1e-9, 1e3, "a positive spacing in metres");
    s.plates = readPlates(c, s.dx);
    // Touching plates are one body; a gap narrower than the kernel's reach would bond two.
    const Real reach = 2.0 * s.params.kappa * s.dx;
    buildBodies(c, groupTouchingPlates(c, s.plates, s.dx, reach), s);
    applyClamps(c, s);
    applyInitialProfile(c, s);
    return s;
}

} // namespace floe::app
