/// Step throughput of the numerical wave tank as shipped (cases/wave_tank/case.ini: 20 m tank,
/// piston, sponge, κ and α as the case sets them) at a chosen spacing: dx = 0.01 gives the
/// issue's ≈ 100 000 fluid particles. The piston is let run first (0.05 s at 100 000 particles,
/// 2 s at the shipped resolution: the first crest is then 2 m down the tank), so that the piston
/// is moving and the lists have been rebuilt. Reports particle-steps per second
/// (items_per_second) and the share of time in the solver's phases. Run:
///   OMP_NUM_THREADS=2 build/release/bench/bench_wave_tank --benchmark_counters_tabular=true
/// The third argument picks fluid.pair_loops (0 full, the default; 1 half).

#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "bench/FluidCounters.hpp"
#include "fluid/FluidSolver.hpp"

#include <benchmark/benchmark.h>

#include <string>

using namespace floe;

namespace {

void waveTankStep(benchmark::State& state) {
    const double dx = 1.0 / static_cast<double>(state.range(0));       // range: particles per metre
    const double warmup = static_cast<double>(state.range(1)) / 100.0; // seconds simulated first
    const bool half = state.range(2) != 0; // fluid.pair_loops: 0 full, 1 half
    app::FluidSetup setup = app::buildFluidCase(
        app::CaseConfig::load(FLOESPH_SOURCE_DIR "/cases/wave_tank/case.ini",
                              {"--case.dx=" + std::to_string(dx),
                               std::string("--fluid.pair_loops=") + (half ? "half" : "full")}));
    FluidSolver solver(setup.params, std::move(setup.fluid));
    for (auto& b : setup.boundaries)
        solver.addBoundary(std::move(b));
    solver.initialise();
    const SpongeLayer& sponge = *setup.sponge;
    auto step = [&] {
        const Real dt = solver.stableTimeStep();
        solver.step(dt);
        solver.scaleVelocities([&](const Vec& x) { return sponge.stepFactor(x[0], dt); });
    };
    while (solver.time() < warmup)
        step();
    const FluidTimers before = solver.timers();
    long steps = 0;
    for (auto _ : state) {
        step();
        ++steps;
    }
    bench::reportFluidCounters(state, solver, before, steps);
}

} // namespace

// dx = 1/100 m (100 000 fluid particles, the size) after 0.05 s, and the shipped
// dx = 1/40 m (16 000) after 2 s; each with the full and the half pair loops.
BENCHMARK(waveTankStep)
    ->Args({100, 5, 0})
    ->Args({100, 5, 1})
    ->Args({40, 200, 0})
    ->Args({40, 200, 1})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(5.0)
    ->UseRealTime();

BENCHMARK_MAIN();
