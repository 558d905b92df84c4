#include "apps/CaseSchema.hpp"

#include "coupling/SchemeTable.hpp"

#include <sstream>

namespace floe::app {

const std::vector<KeySpec>& caseSchema() {
    static const std::vector<KeySpec> keys = {
        {"case.title", false, "free text shown in reports"},
        {"case.mode", false,
         "what is simulated: fluid (default) | solid (an elastic solid alone: [solid], [initial]) "
         "| coupled (water and an elastic solid joined by [coupling])"},
        {"case.dx", false, "particle spacing [m] (> 0): the one resolution knob"},
        {"case.t_end", false, "simulated end time [s] (> 0)"},
        {"case.kappa", false, "smoothing length ratio h/dx (default 1.3, in [1, 2.5])"},
        {"fluid.rho0", false, "reference density [kg/m^3] (default 1000)"},
        {"fluid.gravity", false, "gravity vector [m/s^2], one number per axis (default 0 -9.81)"},
        {"fluid.u_max", false, "reference speed [m/s] for the sound speed c_f = factor * u_max"},
        {"fluid.sound_speed_factor", false, "c_f / u_max (default 10, Z19 (5))"},
        {"fluid.gamma", false, "Tait exponent (default 7)"},
        {"fluid.delta", false, "delta-SPH diffusion coefficient (default 0.1; Z19 uses 0.01)"},
        {"fluid.alpha", false, "artificial viscosity alpha (default 0.02)"},
        {"fluid.xsph", false, "XSPH epsilon in [0, 1] (default 0)"},
        {"fluid.cfl", false, "time-step factor C_f of Z19 (21) in (0, 2] (default 0.2)"},
        {"fluid.hydrostatic", false,
         "start blocks in hydrostatic equilibrium: true|false (default true)"},
        {"fluid.reorder_interval", false,
         "steps between re-sorting particles by cell (default 25)"},
        {"fluid.pair_loops", false,
         "full (default: each fluid pair evaluated from both sides) or half (once, added to "
         "both; the sums in another order, so results differ in the last bits)"},
        {"fluid.delta_gradient", false,
         "where the delta-term's density gradient is evaluated: end_of_step (default, with the "
         "continuity rate) or mid_step (summed by the mid-step force pass: one pair pass fewer "
         "per step, the term lags half a step; needs fluid.pair_loops = half)"},
        {"solid.rho0", false, "solid reference density [kg/m^3] (> 0, default 1000)"},
        {"solid.E", false, "Young's modulus [Pa] (> 0; required in solid mode)"},
        {"solid.nu", false, "Poisson ratio in (-1, 0.5) (required in solid mode)"},
        {"solid.plane", false,
         "2-D idealisation of the third direction: strain (default; epsilon_zz = 0, sigma_zz "
         "tracked: a body long in z) | stress (sigma_zz = 0: a thin plate with free side faces; "
         "in-plane moduli E/(1 - nu^2), the sound speed and time step with them; "
         "docs/NUMERICS.md, Solid)"},
        {"solid.dx", false, "solid particle spacing [m] (default case.dx)"},
        {"solid.kappa", false, "solid smoothing length ratio h/dx in [1, 3] (default 1.3)"},
        {"solid.alpha", false, "solid artificial viscosity alpha >= 0 (default 1)"},
        {"solid.cfl", false,
         "solid time-step factor C_s of Z19 (20), dt_s = C_s h_s / c_s, in (0, 1] (default 0.3)"},
        {"solid.neighbour_skin", false,
         "skin of the solid's neighbour lists, a fraction of the kernel support in [0, 1] "
         "(default 0: rebuilt every step; > 0: Verlet lists in index order, rebuilt when a "
         "particle has moved half the skin; results do not depend on its value)"},
        {"solid.pairs", false,
         "pairs of the solid's viscosity and the source of its density, "
         "solid.momentum_form = total_lagrangian only: current (default: lists of the current "
         "configuration, density by continuity) | reference (the reference pairs at the current "
         "positions, density m / (V0 det F): no neighbour search in the sub-steps)"},
        {"solid.threads", false,
         "how each solid step picks its threads (results are the same to the bit): adaptive "
         "(default: one thread or the run's team, whichever has been stepping faster, timed now "
         "and then) | team (the team from 512 particles) | one"},
        {"solid.gravity", false,
         "body acceleration of the solid [m/s^2], one number per axis (default 0 0)"},
        {"solid.artificial_stress", false,
         "artificial stress epsilon in [0, 1] (default 0; Z19 uses 0.3)"},
        {"solid.artificial_stress_exponent", false,
         "artificial stress exponent n, an integer in [1, 16] (default 4, as Z19)"},
        {"solid.momentum_form", false,
         "stress divergence: total_lagrangian (default) | z19 (Z19 (17), updated Lagrangian) | "
         "sfdi_adjoint"},
        {"solid.law", false,
         "constitutive law: hooke_jaumann (default; Z19's Hooke's law with the Jaumann rate) | "
         "saint_venant_kirchhoff (S = lambda tr(E) I + 2G E from F, SPHinXsys's gate law; needs "
         "solid.momentum_form = total_lagrangian)"},
        {"solid.velocity_gradient", false,
         "velocity gradient: sfdi (default, Z19 (19)) | kernel (plain SPH, Gray et al. 2001) | "
         "kernel_corrected; kernel* need solid.momentum_form = z19"},
        {"solid.plate", true,
         "rectangle of solid x0 y0 x1 y1 [m], a whole number of solid.dx each way (repeatable, no "
         "overlaps); touching plates form one body, plates apart are separate floes (at least "
         "2h_s apart); in coupled mode the water a plate covers is left out"},
        {"mooring.line", true,
         "XA YA XB YB STIFFNESS [REST_LENGTH]: a slack mooring line (Z19 (32), tension only) "
         "from the solid's material point (XA, YA) to a fixed anchor (XB, YB) inside the tank; "
         "stiffness in N/m per metre of span (>= 0), rest length in m (default: the initial "
         "distance) (repeatable; solid and coupled modes)"},
        {"load.point", true,
         "X Y FX FY [RAMP_TIME]: a line load [N per metre of span] on the solid's material point "
         "nearest (X, Y) (within one solid spacing), ramped on smoothly over RAMP_TIME s "
         "(default 0) (repeatable; solid and coupled modes)"},
        {"solid.clamp", true,
         "region x0 y0 x1 y1 [m] whose solid particles are held fixed; must hold at least one "
         "(repeatable)"},
        {"initial.profile", false,
         "initial solid velocity: none (default) | gray_cantilever (first cantilever mode, Gray et "
         "al. 2001)"},
        {"initial.vf", false,
         "gray_cantilever: tip speed V_f c_s as the fraction V_f (default 0.01)"},
        {"initial.clamp_x", false,
         "gray_cantilever: x of the clamp edge [m], from which the mode shape is measured"},
        {"initial.length", false, "gray_cantilever: free length L [m] (> 0)"},
        {"geometry.tank", false, "tank interior x0 y0 x1 y1 [m]; walls are built outside it"},
        {"geometry.tank_walls", false,
         "sides of the tank with walls: any of left right bottom top (default left right bottom)"},
        {"geometry.wall_layers", false,
         "layers of wall particles (default: enough to fill the kernel support)"},
        {"geometry.fluid_block", true, "rectangle of water x0 y0 x1 y1 [m] (repeatable)"},
        {"geometry.wall_block", true,
         "solid rectangle of wall particles x0 y0 x1 y1 [m] (repeatable)"},
        {"probes.probe", true,
         "NAME TYPE ARGS. Fluid: pressure X Y | front X0 Y0 [BAND] | max_speed | elevation X "
         "(free-surface elevation above the still water at x = X: highest point where the fluid "
         "fraction sum V_j W crosses 0.5) (repeatable). Solid mode: tip_dx X Y | tip_dy X Y "
         "(displacement of the material point (X, Y): mean of the particles whose initial position "
         "is nearest it, ties included) | von_mises_max | energy (kinetic + elastic + gravity, "
         "J/m). Floe probes (solid and coupled modes): surge [X Y] | heave [X Y] (displacement of "
         "the body's mass centroid, m) | pitch [X Y] (best-fit rigid rotation, rad, "
         "counter-clockwise) | flexure X [Y] (vertical displacement of the mid-thickness point at "
         "initial x = X minus the body's best-fit rigid motion, m) | mooring_tension I (N/m, line "
         "I of mooring.line); the body is the one nearest the point, else the first plate's"},
        {"probes.interval", false, "time between probe samples [s] (default t_end/2000)"},
        {"wavemaker.period", false,
         "piston wave period T [s] (> 0); the section turns the piston on, replacing the tank's "
         "left wall"},
        {"wavemaker.height", false,
         "target wave height H [m] (> 0, below the Miche limit); stroke S0 = H/Q, Z19 (27)"},
        {"wavemaker.ramp_periods", false,
         "smooth start-up ramp over this many periods (default 2; 0 = abrupt, as Z19)"},
        {"wavemaker.madsen", false,
         "add Madsen's (1971) second-order paddle correction: true|false (default false)"},
        {"wavemaker.x0", false,
         "rest position of the piston face [m] (default the tank's left edge)"},
        {"wavemaker.layers", false,
         "columns of piston dummy particles (default: as geometry.wall_layers)"},
        {"sponge.start", false,
         "start x_s of the Z19 (28) sponge layer [m]; the section turns the sponge on"},
        {"sponge.length", false, "sponge length l_s [m] (> 0; x_s + l_s inside the tank)"},
        {"sponge.ca", false, "sponge strength c_a in (0, 1] (default 0.1, Z19)"},
        {"sponge.na", false, "sponge profile exponent n_a > 0 (default 6, Z19)"},
        {"sponge.left_length", false,
         "length l_L [m] of a second, mirrored layer at the tank's left end (tanks without a "
         "wavemaker, e.g. a floe on still water; default none)"},
        {"sponge.dt_ref", false,
         "> 0: apply mu^(dt/dt_ref), a time-step-independent sponge (default 0: Z19 as written)"},
        {"output.dir", false,
         "output folder (created; relative paths are relative to the working directory)"},
        {"output.snapshot_interval", false,
         "time between particle snapshots [s] (default t_end/20)"},
        {"output.plots", false,
         "plots made after the run: any of dam_break_front snapshot probes wave_gauges "
         "tip_vs_analytic tip_vs_reference gate_tip (default none)"},
        {"dam_break.a", false, "dam-break column width a [m], for the front plot"},
        {"reference.tip", false,
         "reference tip series (time, Ux, Uy CSV), relative to the case file, for the "
         "tip_vs_reference plot"},
        {"reference.front", false, "reference front data (T, Z/a), relative to the case file"},
        {"reference.series", true,
         "coupled mode: LABEL PROBE FILE, one reference solution's series for one tip probe: "
         "LABEL names the reference (lower-case letters, digits, '_'; e.g. "
         "experiment, yang2012_sphfem) and the Er_d entries er_d_horizontal_LABEL / "
         "er_d_vertical_LABEL of run.json and comparison.csv; PROBE a tip_dx (horizontal) or "
         "tip_dy (vertical) probe of the case; FILE 'time value' per line, relative to the case "
         "file, its first value subtracted when sampled within 5 ms of t = 0. A label has at most "
         "one series per axis. Every probe/reference pair gets its Er_d (NUMERICS 7)"},
        {"reference.primary", false,
         "coupled mode: the label of the reference the case is validated against, listed first "
         "in what run and compare print (default: the first reference.series label)"},
        {"coupling.acceleration_relaxation", false,
         "coupled mode: relaxation factor w in (0, 1] of the solid acceleration the fluid sees in "
         "the Adami pressure of the ice layer, a* <- w a + (1 - w) a* (default 0.2; 1 = Z19 as "
         "written, which is unstable for light thin solids; see coupling/CoupledStepper.hpp)"},
        {"coupling.cfl", false,
         "coupled mode: added-mass step factor C_c in [0, 1]: the coupled step is also kept to "
         "C_c sqrt(m_s/(rho_f h_f)) h_f/(c_f + v_max), m_s the lightest plate's density times "
         "thickness, below which the staggered coupling of a light solid stays stable (it was "
         "seen to diverge from C_c = 0.26-0.33; docs/PERFORMANCE.md). 0 (default): the fluid's "
         "step alone. With it, fluid.cfl can be raised up to the fluid's own limit"},
        {"coupling.interface_stiffness", false,
         "coupled mode: factor beta in [0, 100] of the interface springs, the water's stiffness "
         "against the ice's departure from the path its dummy layer was given, felt in the "
         "solid sub-steps a step before the water answers it. They lift the staggered "
         "coupling's added-mass limit (see coupling.cfl) so that fluid.cfl can go to 0.6-0.8; "
         "not momentum-exact (run.json: interface_spring_impulse_relative). 0 (default): off; "
         "20 recommended (docs/PERFORMANCE.md)"},
        {"coupling.spring_reaction", false,
         "coupled mode, with coupling.interface_stiffness: true hands the springs' impulse on "
         "each solid particle back to the water around it at the end of each step (in the "
         "kernel shares the springs were weighted by), so the interface stays momentum-exact "
         "per step (measured good at coupling.interface_stiffness = 15; docs/PERFORMANCE.md); "
         "false (default): the springs act on the solid only"},
        {"coupling.two_sided_dummies", false,
         "coupled mode: true gives each ice dummy a front and a back pressure, each from the "
         "fluid on its own side, so fluid on one face of a solid thinner than the fluid kernel's "
         "reach (2h) does not see the other face's pressure (2-D convex lattice bodies; "
         "docs/NUMERICS.md, Thin solids; default true). false: one pressure per dummy, as in "
         "Z19"},
        {"coupling.scheme", false,
         "coupled mode: the fluid-solid interface scheme (default zhang2019); one of the names "
         "`floesph keys` lists under coupling.scheme"},
    };
    static const std::vector<KeySpec> all = [] {
        std::vector<KeySpec> k = keys;
        std::string names;
        for (const auto& e : schemeTable())
            names += (names.empty() ? "" : " | ") + e.name + " (" + e.citation + ")";
        for (auto& spec : k)
            if (spec.name == "coupling.scheme") spec.help += ": " + names;
        for (const auto& e : schemeTable())
            for (const auto& c : e.constants) {
                std::ostringstream help;
                help << "scheme " << e.name << ": " << c.meaning << " (default " << c.value
                     << ", in [" << c.min << ", " << c.max << "])";
                k.push_back({"coupling." + c.key, false, help.str()});
            }
        return k;
    }();
    return all;
}

const KeySpec* findKey(const std::string& name) {
    for (const KeySpec& k : caseSchema())
        if (k.name == name) return &k;
    return nullptr;
}

std::string keysOfSection(const std::string& section) {
    std::string out;
    for (const KeySpec& k : caseSchema())
        if (k.name.compare(0, section.size() + 1, section + ".") == 0)
            out += (out.empty() ? "" : ", ") + k.name;
    return out;
}

} // namespace floe::app
