#include "apps/TipError.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace floe::app {

Series readSeries(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot open the reference series");
    Series s;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream row(line);
        Real t = 0.0, v = 0.0;
        if (!(row >> t)) continue; // blank line
        std::string extra;
        if (!(row >> v) || (row >> extra) || !std::isfinite(t) || !std::isfinite(v))
            throw InputError(file.string() + ":" + std::to_string(n) +
                             ": expected two numbers (time value)");
        if (!s.t.empty() && !(t > s.t.back()))
            throw InputError(file.string() + ":" + std::to_string(n) +
                             ": times must increase from row to row");
        s.t.push_back(t);
        s.value.push_back(v);
    }
    if (s.t.empty()) throw InputError(file.string() + ": the reference series is empty");
    return s;
}

Real interpolate(const Series& s, Real t) {
    if (t <= s.t.front()) return s.value.front();
    if (t >= s.t.back()) return s.value.back();
    const auto it = std::upper_bound(s.t.begin(), s.t.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - s.t.begin());
    const Real a = (t - s.t[k - 1]) / (s.t[k] - s.t[k - 1]);
    return (1.0 - a) * s.value[k - 1] + a * s.value[k];
}

Real referenceOffset(const Series& reference) {
    if (reference.t.empty()) return 0.0;
    return std::abs(reference.t.front()) < 5e-3 ? reference.value.front() : 0.0;
}

Real relativeError(const Series& simulation, const Series& reference, Real tMax) {
    return measureError(simulation, reference, tMax).value;
}

ErrorMeasure measureError(const Series& simulation, const Series& reference, Real tMax) {
    ErrorMeasure m;
    if (simulation.t.empty() || reference.t.empty()) return m;
    const Real offset = referenceOffset(reference);
    Real num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < reference.t.size(); ++k) {
        const Real t = reference.t[k];
        if (t < 0.0 || t > tMax || t < simulation.t.front() || t > simulation.t.back()) continue;
        const Real d0 = reference.value[k] - offset;
        const Real d = interpolate(simulation, t);
        num += (d - d0) * (d - d0);
        den += d0 * d0;
        ++m.samples;
    }
    if (m.samples > 0 && den > 0.0) m.value = std::sqrt(num) / std::sqrt(den);
    return m;
}

} // namespace floe::app
