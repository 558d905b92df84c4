/// Fluid step throughput on the dam break (cases/dam_break/case.ini geometry) at a chosen
/// number of particles. Reports particle-steps per second, the share of time in neighbour
/// search, boundary pressure, force loops and integration, and the bytes per particle of the
/// solver's arrays. Run: build/release/bench/bench_fluid_step --benchmark_counters_tabular=true

#include "apps/CaseBuilder.hpp"
#include "apps/CaseConfig.hpp"
#include "bench/FluidCounters.hpp"
#include "fluid/FluidSolver.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <sstream>
#include <string>

using namespace floe;

namespace {

/// The dam break with a = 0.05715 m at a spacing giving about `n` fluid particles (a × 2a).
app::FluidSetup damBreak(long n, double kappa) {
    const double a = 0.05715;
    const double dx = a / std::round(std::sqrt(static_cast<double>(n) / 2.0));
    std::ostringstream ini;
    ini << "[case]\ndx = " << dx << "\nt_end = 1\nkappa = " << kappa << "\n"
        << "[fluid]\nu_max = 1.4976\n"
        << "[geometry]\ntank = 0 0 " << 15 * a << " " << 4 * a << "\nfluid_block = 0 0 " << a << " "
        << 2 * a << "\n";
    return app::buildFluidCase(app::CaseConfig::fromString(ini.str(), "bench.ini"));
}

void fluidStep(benchmark::State& state) {
    const long n = state.range(0);
    const double kappa = static_cast<double>(state.range(1)) / 10.0;
    const bool half = state.range(2) != 0;
    const bool midStepGradient = state.range(2) == 2;
    app::FluidSetup setup = damBreak(n, kappa);
    setup.params.halfPairs = half;
    setup.params.midStepDensityGradient = midStepGradient;
    FluidSolver solver(setup.params, std::move(setup.fluid));
    for (auto& b : setup.boundaries)
        solver.addBoundary(std::move(b));
    solver.initialise();
    // Let the column start to move so that the neighbour lists are not those of a lattice.
    for (int k = 0; k < 20; ++k)
        solver.step(solver.stableTimeStep());
    const FluidTimers before = solver.timers();
    long steps = 0;
    for (auto _ : state) {
        solver.step(solver.stableTimeStep());
        ++steps;
    }
    bench::reportFluidCounters(state, solver, before, steps);
    const auto np = static_cast<double>(solver.particles().size());
    // Per-particle memory of the fluid store, scratch arrays and the self neighbour list (with
    // fluid.pair_loops = half: the pairs once, j > i, in ColouredPairs' list with its offsets,
    // the grid order and the half passes' scratch: A, b or a, two scalars per particle).
    const double entries = static_cast<double>(solver.fluidNeighbours().pairCount());
    const double storeBytes = 4 * sizeof(Vec) + 4 * sizeof(Real); // x v a ξ, ρ m p Dρ
    const double scratchBytes = 2 * sizeof(Vec) + sizeof(Real) + sizeof(Index); // ∇ρ, v*, ρ½, id
    const double listBytes = entries * sizeof(Index) + (np + 1) * sizeof(std::size_t);
    const double halfBytes =
        half ? sizeof(Index) + sizeof(Mat) + sizeof(Vec) + 2 * sizeof(Real) : 0.0;
    const double midStepBytes = midStepGradient ? sizeof(Vec) : 0.0; // b beside a in one pass
    state.counters["bytes_per_particle"] =
        storeBytes + scratchBytes + listBytes / np + halfBytes + midStepBytes;
    state.counters["half_pairs"] = half ? 1.0 : 0.0;
    state.counters["mid_step_gradient"] = midStepGradient ? 1.0 : 0.0;
}

} // namespace

// N ≈ 25 000, 100 000, 400 000 (1×, 4×, 16×) at h = 1.3 dx, and 100 000 at h = 1.5 dx; the
// last argument 0 = each pair from both sides (the default), 1 = fluid.pair_loops = half,
// 2 = half with fluid.delta_gradient = mid_step.
BENCHMARK(fluidStep)
    ->Args({25000, 13, 0})
    ->Args({25000, 13, 1})
    ->Args({25000, 13, 2})
    ->Args({100000, 13, 0})
    ->Args({100000, 13, 1})
    ->Args({100000, 13, 2})
    ->Args({400000, 13, 0})
    ->Args({400000, 13, 1})
    ->Args({400000, 13, 2})
    ->Args({100000, 15, 0})
    ->Args({100000, 15, 1})
    ->Args({100000, 15, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

BENCHMARK_MAIN();
