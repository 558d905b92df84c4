/// Solid step throughput on the oscillating plate of Gray, Monaghan & Swift (2001)
/// (cases/oscillating_plate geometry: 0.06 m clamp + 0.2 m free, H = 0.02 m) with a chosen
/// number of particles through the thickness, started in its first mode at V_f = 0.01 and with
/// the default solver parameters (total-Lagrangian SFDI). Reports particle-steps per second.
/// Run: OMP_NUM_THREADS=1 build/release/bench/bench_solid_step --benchmark_counters_tabular=true
///
/// solidGateStep: the elastic gate's plate (cases/elastic_gate: 5 mm x 85 mm rubber, clamped
/// over its top 6 mm, gravity and a hydrostatic load on one face as the coupling would apply)
/// with 3, 8 and 11 particles through the thickness (153, 1088 and 2057 particles; 8 is the
/// gate of the water 1.25 mm run), on 1 and 2 threads set inside the benchmark, with the team
/// forced (ThreadPolicy::Team); solidGateStepAdaptive runs the default policy on 2 threads
/// (team_steps: the fraction of steps it ran on the team). Reports solid particle-steps per
/// second of wall time (items_per_second) and the process CPU time per step;
/// solidGateStepSkin the same with Verlet lists of skin 0, 2, 5 and 10 % of the kernel support
/// (list_builds_per_step: how often they were rebuilt); solidGateStepReference the default
/// against SolidPairs::Reference (the viscosity over the reference pairs, no list);
/// solidFloeStep the floe_flexure plate (1600 particles, 4 layers, h_s = dx_s) as that case
/// runs it, on 1 and 2 threads. `lattice`: the reference pairs' sums over the pair lists (0) or
/// on the plate's lattice (1, the default; SolidSolver::setPlateLattice). Run:
///   build/release/bench/bench_solid_step --benchmark_filter=solidGateStep
///     --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include "solid/ElasticMaterial.hpp"
#include "solid/PlateBuilder.hpp"
#include "solid/SolidSolver.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

using namespace floe;

namespace {

void solidStep(benchmark::State& state) {
    const long layers = state.range(0);
    const Real H = 0.02, L = 0.2, clamp = 0.06, dx = H / static_cast<Real>(layers);
    const ElasticMaterial material(2.0e6, 0.3975, 1000.0);
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = -clamp;
    lo[kUp] = -H / 2;
    hi[0] = L;
    hi[kUp] = H / 2;
    SolidParticles particles = PlateBuilder::rectangle(lo, hi, dx, material.referenceDensity());
    Vec clampHi = hi;
    clampHi[0] = 0.0;
    PlateBuilder::clamp(particles, Box{lo, clampHi});
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (!particles.clamped[i])
            particles.velocity[i][kUp] = grayCantileverVelocity(
                particles.position[i][0], L, 1.875104, 0.01, material.bulkSoundSpeed());
    SolidSolver solver(std::move(particles), material, dx);
    // A few steps so that the plate moves and the first-step set-up is not timed.
    for (int k = 0; k < 20; ++k)
        solver.step(solver.stableTimeStep());
    long steps = 0;
    for (auto _ : state) {
        solver.step(solver.stableTimeStep());
        ++steps;
    }
    const auto np = static_cast<double>(solver.particles().size());
    state.SetItemsProcessed(static_cast<long>(np) * steps);
    state.counters["particles"] = np;
    state.counters["threads"] = omp_get_max_threads();
    state.counters["neighbours_per_particle"] =
        static_cast<double>(solver.neighbours().pairCount()) / np;
}

void gateStep(benchmark::State& state, SolidSolver::ThreadPolicy policy) {
    const long layers = state.range(0);
    const int threadsBefore = omp_get_max_threads();
    omp_set_num_threads(static_cast<int>(state.range(1)));
    const Real width = 0.005, height = 0.085, clampDepth = 0.006;
    const Real dx = width / static_cast<Real>(layers);
    const ElasticMaterial material(12.0e6, 0.4, 1100.0);
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = 0.1;
    hi[0] = 0.1 + width;
    hi[kUp] = height;
    SolidParticles particles = PlateBuilder::rectangle(lo, hi, dx, material.referenceDensity());
    Vec clampLo = lo;
    clampLo[kUp] = height - clampDepth;
    PlateBuilder::clamp(particles, Box{clampLo, hi});
    // The water's pressure on the upstream face, rho g (H - y) over one spacing [N/m].
    const Real waterDepth = 0.14, g = 9.81;
    Field<Vec> load(particles.size(), Vec::Zero());
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.position[i][0] < lo[0] + dx)
            load[i][0] = 1000.0 * g * (waterDepth - particles.position[i][kUp]) * dx;
    SolidParameters parameters;
    parameters.alpha = 0.1;
    parameters.gravity[kUp] = -g;
    parameters.neighbourSkin = 0.01 * static_cast<Real>(state.range(2));
    parameters.pairs = state.range(3) != 0 ? SolidPairs::Reference : SolidPairs::Current;
    SolidSolver solver(std::move(particles), material, dx, parameters);
    solver.setThreadPolicy(policy);
    solver.setPlateLattice(state.range(4) != 0);
    const Real dt = solver.stableTimeStep();
    for (int k = 0; k < 20; ++k)
        solver.step(dt, load);
    long steps = 0, teamSteps = 0;
    const long long buildsBefore = solver.listBuilds();
    for (auto _ : state) {
        solver.step(dt, load);
        ++steps;
        if (solver.lastTeamSize() > 1) ++teamSteps;
    }
    const auto np = static_cast<double>(solver.particles().size());
    state.SetItemsProcessed(static_cast<long>(np) * steps);
    state.counters["particles"] = np;
    state.counters["threads"] = static_cast<double>(state.range(1));
    state.counters["team_steps"] = static_cast<double>(teamSteps) / static_cast<double>(steps);
    state.counters["lattice"] = solver.usesPlateLattice() ? 1.0 : 0.0;
    state.counters["list_builds_per_step"] =
        static_cast<double>(solver.listBuilds() - buildsBefore) / static_cast<double>(steps);
    omp_set_num_threads(threadsBefore); // the other benchmarks take theirs from OMP_NUM_THREADS
}

// The floe_flexure plate (cases/floe_flexure: 1.0 m x 10 mm, rho 500, E = 500 MPa, nu = 0.3,
// 2.5 mm spacing = 4 layers, h_s = 1.0 dx_s, alpha = 1, reference pairs, step factor 0.55),
// floating free under gravity and the still water's pressure on its bottom face (rho_w g x
// draft over one spacing, N/m): the solid's share of the shipped floe case without the water.
void solidFloeStep(benchmark::State& state) {
    const int threadsBefore = omp_get_max_threads();
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const Real length = 1.0, thickness = 0.010, dx = 0.0025, g = 9.81;
    const ElasticMaterial material(500.0e6, 0.3, 500.0);
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = 1.0;
    hi[0] = 1.0 + length;
    lo[kUp] = 0.245;
    hi[kUp] = 0.245 + thickness;
    SolidParticles particles = PlateBuilder::rectangle(lo, hi, dx, material.referenceDensity());
    Field<Vec> load(particles.size(), Vec::Zero());
    const Real draft = thickness * material.referenceDensity() / 1000.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.position[i][kUp] < lo[kUp] + dx) load[i][kUp] = 1000.0 * g * draft * dx;
    SolidParameters parameters;
    parameters.kappa = 1.0;
    parameters.dtFactor = 0.55;
    parameters.gravity[kUp] = -g;
    parameters.pairs = SolidPairs::Reference;
    SolidSolver solver(std::move(particles), material, dx, parameters);
    solver.setThreadPolicy(SolidSolver::ThreadPolicy::Team);
    solver.setPlateLattice(state.range(1) != 0);
    const Real dt = solver.stableTimeStep();
    for (int k = 0; k < 20; ++k)
        solver.step(dt, load);
    // A coupled fluid step's sub-steps (85 in floe_flexure) one by one, each step() its own
    // parallel region, or in one call of steps(), one region for them all.
    const int batch = static_cast<int>(state.range(2));
    const bool oneRegion = state.range(3) != 0;
    HeldForce held(load);
    long steps = 0;
    for (auto _ : state) {
        if (oneRegion) {
            solver.steps(batch, dt, held);
        } else {
            for (int k = 0; k < batch; ++k)
                solver.step(dt, load);
        }
        steps += batch;
    }
    const auto np = static_cast<double>(solver.particles().size());
    state.SetItemsProcessed(static_cast<long>(np) * steps);
    state.counters["particles"] = np;
    state.counters["threads"] = static_cast<double>(state.range(0));
    state.counters["lattice"] = solver.usesPlateLattice() ? 1.0 : 0.0;
    omp_set_num_threads(threadsBefore);
}

// The team whenever there are enough particles: what one and two threads cost.
void solidGateStep(benchmark::State& state) {
    gateStep(state, SolidSolver::ThreadPolicy::Team);
}
// The default policy, which runs on one thread while the team is slower (a busy machine).
void solidGateStepAdaptive(benchmark::State& state) {
    gateStep(state, SolidSolver::ThreadPolicy::Adaptive);
}

} // namespace

BENCHMARK(solidGateStepAdaptive)
    ->ArgsProduct({{8, 11}, {2}, {0}, {0}, {1}})
    ->ArgNames({"layers", "threads", "skin_percent", "reference_pairs", "lattice"})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

BENCHMARK(solidGateStep)
    ->ArgsProduct({{3, 8, 11}, {1, 2}, {0}, {0}, {1}})
    ->ArgNames({"layers", "threads", "skin_percent", "reference_pairs", "lattice"})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime() // the CPU column: both threads' CPU time, which load inflates less
    ->UseRealTime();

// Verlet lists (SolidParameters::neighbourSkin, percent of the kernel support) against the
// rebuild at every step (skin 0).
BENCHMARK(solidGateStep)
    ->Name("solidGateStepSkin")
    ->ArgsProduct({{8}, {1, 2}, {0, 2, 5, 10}, {0}, {1}})
    ->ArgNames({"layers", "threads", "skin_percent", "reference_pairs", "lattice"})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The current-configuration lists (rebuilt every step) against the reference pairs, these
// summed over the pair lists (lattice:0) and on the plate's lattice (lattice:1, the default).
BENCHMARK(solidGateStep)
    ->Name("solidGateStepReference")
    ->ArgsProduct({{8}, {1, 2}, {0}, {0, 1}, {0, 1}})
    ->ArgNames({"layers", "threads", "skin_percent", "reference_pairs", "lattice"})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

BENCHMARK(solidFloeStep)
    ->ArgsProduct({{1, 2}, {0, 1}, {1}, {0}})
    ->ArgNames({"threads", "lattice", "batch", "one_region"})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// floe_flexure's 85 sub-steps per fluid step, in one region each or one region for all.
BENCHMARK(solidFloeStep)
    ->Name("solidFloeSubSteps")
    ->ArgsProduct({{2}, {1}, {85}, {0, 1}})
    ->ArgNames({"threads", "lattice", "batch", "one_region"})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// 8, 16 and 32 particles through the thickness: 832, 3328 and 13 312 particles.
BENCHMARK(solidStep)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

BENCHMARK_MAIN();
