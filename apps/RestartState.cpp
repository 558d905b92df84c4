#include "apps/RestartState.hpp"

#include "core/Error.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

namespace floe::app {

namespace {

// Values per entry and their conversion to and from doubles, per field type.
template <class T> constexpr std::size_t width() {
    if constexpr (std::is_same_v<T, Vec>)
        return kDim;
    else if constexpr (std::is_same_v<T, Mat>)
        return kDim * kDim;
    else
        return 1;
}

template <class T>
void put(std::vector<io::RestartArray>& out, std::string name, const Field<T>& f) {
    io::RestartArray a{std::move(name), {}};
    a.values.reserve(f.size() * width<T>());
    for (const T& x : f) {
        if constexpr (std::is_same_v<T, Vec> || std::is_same_v<T, Mat>)
            a.values.insert(a.values.end(), x.data(), x.data() + width<T>());
        else
            a.values.push_back(static_cast<double>(x));
    }
    out.push_back(std::move(a));
}

void putValues(std::vector<io::RestartArray>& out, std::string name, std::vector<double> v) {
    out.push_back(io::RestartArray{std::move(name), std::move(v)});
}

std::vector<double> values(const io::SnapshotReader& r, const std::string& name,
                           std::size_t expected) {
    std::vector<double> v = r.restartArray(name);
    if (v.size() != expected)
        throw InputError(r.file().string() + ": restart array '" + name + "' has " +
                         std::to_string(v.size()) + " values, this case needs " +
                         std::to_string(expected) +
                         "; resume with the case file and overrides of the run that wrote it");
    return v;
}

/// Fill `f` (already of the case's size) from the array `name`.
template <class T> void get(const io::SnapshotReader& r, const std::string& name, Field<T>& f) {
    const std::vector<double> v = values(r, name, f.size() * width<T>());
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double* x = v.data() + i * width<T>();
        if constexpr (std::is_same_v<T, Vec> || std::is_same_v<T, Mat>)
            std::copy(x, x + width<T>(), f[i].data());
        else
            f[i] = static_cast<T>(*x);
    }
}

} // namespace

void putDriver(std::vector<io::RestartArray>& out, const DriverState& d) {
    putValues(out, "format", {kRestartFormat});
    putValues(out, "clock",
              {d.clockOrigin, d.time, d.compensation, static_cast<double>(d.outputIndex)});
    putValues(out, "probe_next", {d.nextProbe});
}

DriverState getDriver(const io::SnapshotReader& r) {
    const std::vector<double> format = values(r, "format", 1);
    if (format[0] != kRestartFormat)
        throw InputError(r.file().string() + ": restart format " + std::to_string(format[0]) +
                         ", this floesph reads " + std::to_string(kRestartFormat));
    const std::vector<double> c = values(r, "clock", 4);
    DriverState d;
    d.clockOrigin = c[0];
    d.time = c[1];
    d.compensation = c[2];
    d.outputIndex = static_cast<long long>(c[3]);
    d.nextProbe = values(r, "probe_next", 1)[0];
    return d;
}

void putFluid(std::vector<io::RestartArray>& out, const FluidSolverState& s) {
    FluidParticles p = s.particles; // visitFields is not const
    p.visitFields(
        [&](const char* name, const auto& f) { put(out, std::string("fluid_") + name, f); });
    put(out, "fluid_id", s.ids);
    put(out, "fluid_built_position", s.builtPosition);
    putValues(out, "fluid_clock",
              {s.time, static_cast<double>(s.steps), s.maxSpeed, s.maxAcceleration});
    for (std::size_t k = 0; k < s.boundaryPosition.size(); ++k) {
        const std::string b = "boundary" + std::to_string(k) + "_";
        put(out, b + "position", s.boundaryPosition[k]);
        put(out, b + "velocity", s.boundaryVelocity[k]);
        put(out, b + "acceleration", s.boundaryAcceleration[k]);
        put(out, b + "built_position", s.boundaryBuiltPosition[k]);
        put(out, b + "pressure", s.boundaryPressure[k]);
    }
}

void getFluid(const io::SnapshotReader& r, FluidSolverState& s) {
    s.particles.visitFields(
        [&](const char* name, auto& f) { get(r, std::string("fluid_") + name, f); });
    get(r, "fluid_id", s.ids);
    // A solver not yet initialised has built no lists: the sizes are the particles'.
    s.builtPosition.resize(s.particles.size());
    get(r, "fluid_built_position", s.builtPosition);
    const std::vector<double> c = values(r, "fluid_clock", 4);
    s.time = c[0];
    s.steps = static_cast<long long>(c[1]);
    s.maxSpeed = c[2];
    s.maxAcceleration = c[3];
    for (std::size_t k = 0; k < s.boundaryPosition.size(); ++k) {
        const std::string b = "boundary" + std::to_string(k) + "_";
        get(r, b + "position", s.boundaryPosition[k]);
        get(r, b + "velocity", s.boundaryVelocity[k]);
        get(r, b + "acceleration", s.boundaryAcceleration[k]);
        s.boundaryBuiltPosition[k].resize(s.boundaryPosition[k].size());
        get(r, b + "built_position", s.boundaryBuiltPosition[k]);
        get(r, b + "pressure", s.boundaryPressure[k]);
    }
}

void putSolid(std::vector<io::RestartArray>& out, const SolidSolverState& s) {
    s.particles.visitFields(
        [&](std::string_view name, const auto& f) { put(out, "solid_" + std::string(name), f); });
    put(out, "solid_internal_acceleration", s.internalAcceleration);
    putValues(out, "solid_clock", {s.time, static_cast<double>(s.steps), s.ratesValid ? 1.0 : 0.0});
}

void getSolid(const io::SnapshotReader& r, SolidSolverState& s) {
    s.particles.visitFields(
        [&](std::string_view name, auto& f) { get(r, "solid_" + std::string(name), f); });
    s.internalAcceleration.resize(s.particles.size());
    get(r, "solid_internal_acceleration", s.internalAcceleration);
    const std::vector<double> c = values(r, "solid_clock", 3);
    s.time = c[0];
    s.steps = static_cast<long long>(c[1]);
    s.ratesValid = c[2] != 0.0;
}

void putCoupling(std::vector<io::RestartArray>& out, const CoupledStepper::Carried& c,
                 const CouplingSums& s) {
    put(out, "coupling_mean_velocity", c.meanVelocity);
    put(out, "coupling_mean_acceleration", c.meanAcceleration);
    putValues(out, "coupling_sums", {s.work, s.workExternal, s.imbalance, s.impulse});
    std::vector<double> last(s.lastLoad.data(), s.lastLoad.data() + kDim);
    last.push_back(static_cast<double>(s.lastSubSteps));
    putValues(out, "coupling_last", std::move(last));
    putValues(out, "tip_dx_t", s.tipDx.t);
    putValues(out, "tip_dx", s.tipDx.value);
    putValues(out, "tip_dy_t", s.tipDy.t);
    putValues(out, "tip_dy", s.tipDy.value);
    std::vector<double> columns;
    for (const auto& [column, series] : s.references) {
        columns.push_back(static_cast<double>(column));
        putValues(out, "reference" + std::to_string(column) + "_t", series.t);
        putValues(out, "reference" + std::to_string(column), series.value);
    }
    putValues(out, "reference_columns", std::move(columns));
}

void getCoupling(const io::SnapshotReader& r, CoupledStepper::Carried& c, CouplingSums& s) {
    get(r, "coupling_mean_velocity", c.meanVelocity);
    get(r, "coupling_mean_acceleration", c.meanAcceleration);
    const std::vector<double> v = values(r, "coupling_sums", 4);
    s.work = v[0];
    s.workExternal = v[1];
    s.imbalance = v[2];
    s.impulse = v[3];
    const std::vector<double> last = values(r, "coupling_last", kDim + 1);
    for (int d = 0; d < kDim; ++d)
        s.lastLoad[d] = last[static_cast<std::size_t>(d)];
    s.lastSubSteps = static_cast<int>(last[kDim]);
    s.tipDx.t = r.restartArray("tip_dx_t");
    s.tipDx.value = values(r, "tip_dx", s.tipDx.t.size());
    s.tipDy.t = r.restartArray("tip_dy_t");
    s.tipDy.value = values(r, "tip_dy", s.tipDy.t.size());
    // `s.references` holds the case's columns: each must be in the snapshot.
    for (auto& [column, series] : s.references) {
        const std::string name = "reference" + std::to_string(column);
        series.t = r.restartArray(name + "_t");
        series.value = values(r, name, series.t.size());
    }
}

} // namespace floe::app
