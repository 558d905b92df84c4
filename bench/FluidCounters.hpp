#pragma once
/// \file FluidCounters.hpp
/// The counters every fluid benchmark reports: particle-steps per second (items_per_second),
/// particles, threads, the share of the solver's time in each phase, neighbours per particle.

#include "fluid/FluidSolver.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

namespace floe::bench {

/// `before`: the solver's timers when the timed loop started; `steps`: steps timed.
inline void reportFluidCounters(benchmark::State& state, const FluidSolver& solver,
                                const FluidTimers& before, long steps) {
    const FluidTimers& after = solver.timers();
    const double nb = after.neighbours - before.neighbours, bd = after.boundary - before.boundary,
                 fo = after.forces - before.forces, in = after.integrate - before.integrate;
    const double total = nb + bd + fo + in;
    const auto np = static_cast<double>(solver.particles().size());
    state.SetItemsProcessed(static_cast<long>(np) * steps);
    state.counters["particles"] = np;
    state.counters["threads"] = omp_get_max_threads();
    state.counters["neighbour_share"] = nb / total;
    state.counters["boundary_share"] = bd / total;
    state.counters["force_share"] = fo / total;
    state.counters["integrate_share"] = in / total;
    state.counters["neighbours_per_particle"] =
        static_cast<double>(solver.fluidNeighbourEntries()) / np;
}

} // namespace floe::bench
