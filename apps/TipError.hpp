#pragma once
/// \file TipError.hpp
/// The displacement error measure of NUMERICS §7 (Z19 §4.1):
///   Er_d = √Σ(d − d0)² / √Σ d0²  over the reference samples with 0 ≤ t ≤ t_max,
/// d the simulation linearly interpolated to the reference times, d0 the reference less its
/// zero offset (referenceOffset: the first value when it is sampled at rest, t < 5 ms).

#include "core/Types.hpp"

#include <filesystem>
#include <limits>
#include <vector>

namespace floe::app {

struct Series {
    std::vector<Real> t;
    std::vector<Real> value;
};

/// Two whitespace-separated columns (time, value) per line; '#' starts a comment. Throws
/// InputError naming the file and line of a malformed row, or an empty/unsorted series.
Series readSeries(const std::filesystem::path& file);

/// What is subtracted from a reference before comparing: its first value when that is sampled
/// within 5 ms of t = 0, else 0. The digitised gate curves start near t = 0 at a small
/// non-zero value that is an offset of the digitisation (the experiment's first sample is at
/// 2.4 ms, 0.3 mm); a curve whose first sample comes later carries a real displacement there
/// (Yang et al. 2012's dx curve starts at 0.014 s at 1.3 mm) and is compared as it is.
/// post/tip_error.py (--offset auto) applies the same rule.
Real referenceOffset(const Series& reference);

/// Er_d of `simulation` against `reference` (less referenceOffset) over [0, tMax]; reference
/// samples outside the simulated time range are left out. NaN if no sample remains.
Real relativeError(const Series& simulation, const Series& reference, Real tMax);

/// relativeError and the number of reference samples it compared.
struct ErrorMeasure {
    Real value = std::numeric_limits<Real>::quiet_NaN();
    int samples = 0;
};
ErrorMeasure measureError(const Series& simulation, const Series& reference, Real tMax);

/// Linear interpolation of `s` at t (clamped to the ends).
Real interpolate(const Series& s, Real t);

} // namespace floe::app
