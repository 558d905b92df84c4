#pragma once
/// \file TipReferences.hpp
/// The reference solutions a coupled case is compared with, and the Er_d (apps/TipError.hpp)
/// of every probe/reference pair. In the case file, repeatable:
///
///   [reference]
///   series = LABEL PROBE FILE
///   primary = LABEL            (optional; default the label of the first series)
///
/// LABEL names one reference solution (the experiment, a published code's result). It names the
/// Er_d entries er_d_horizontal_LABEL / er_d_vertical_LABEL of run.json and comparison.csv, so it
/// is lower-case letters, digits and '_', starting with a letter. PROBE is a tip_dx (horizontal)
/// or tip_dy (vertical) probe of the case; FILE a "time value" series (TipError.hpp,
/// readSeries) relative to the case file. A label has at most one series per axis. The primary
/// reference is the one the case is validated against: it comes first wherever the errors are
/// printed or tabulated; the others follow in the order of their first series.

#include "apps/CaseConfig.hpp"
#include "apps/SolidProbes.hpp"
#include "apps/TipError.hpp"
#include "apps/io/RunReport.hpp"

#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace floe::app {

/// One `reference.series` line, read and checked.
struct TipReference {
    std::string label;
    std::string probe;
    std::string axis;       ///< "horizontal" (a tip_dx probe) or "vertical" (tip_dy)
    std::size_t column = 0; ///< the probe's index among the solid probes
    std::filesystem::path file;
    Series series;
    Real offset = 0.0; ///< subtracted from the series before comparing (referenceOffset)
};

/// Er_d of one reference on each axis; NaN where it has no series or no sample in the run.
struct ReferenceError {
    std::string label;
    bool primary = false;
    Real horizontal = std::numeric_limits<Real>::quiet_NaN();
    Real vertical = std::numeric_limits<Real>::quiet_NaN();
};

class TipReferences {
  public:
    /// Read `reference.series` and `reference.primary` against the case's solid probes. Throws
    /// InputError naming the line, the key and what is allowed: a malformed line or label, a
    /// probe that is not a tip_dx / tip_dy probe of the case, a label given twice for one axis,
    /// a missing or unreadable file (its own line named), an unknown primary label.
    static TipReferences fromCase(const CaseConfig& c, const std::vector<SolidProbeSpec>& probes);

    bool empty() const { return series_.empty(); }
    const std::vector<TipReference>& series() const { return series_; }
    /// Every label, the primary first.
    const std::vector<std::string>& labels() const { return labels_; }

    /// Record the referenced probes at time t (`solidValues` in the solid probes' order).
    void record(Real t, const std::vector<Real>& solidValues);
    /// Whether samples up to time t are recorded already (a resumed run samples the time of
    /// its snapshot again).
    bool recordedUpTo(Real t) const {
        for (const auto& [column, s] : recorded_)
            if (!s.t.empty() && s.t.back() >= t) return true;
        return false;
    }
    /// The samples so far, per probe column, for exact restart (apps/RestartState.hpp).
    const std::map<std::size_t, Series>& recorded() const { return recorded_; }
    /// Continue from the samples of a run of the same case (same columns).
    void restoreRecorded(const std::map<std::size_t, Series>& r) {
        for (auto& [column, s] : recorded_) {
            const auto it = r.find(column);
            if (it != r.end()) s = it->second;
        }
    }
    /// Er_d of every reference over [0, tMax], in labels() order.
    std::vector<ReferenceError> errors(Real tMax) const;
    /// run.json: "reference_primary", er_d_<axis>_<label> for every series, and "references"
    /// (per label and axis: probe, file, offset subtracted, samples compared, er_d).
    void report(io::JsonObject& r, Real tMax) const;

  private:
    std::vector<TipReference> series_;
    std::vector<std::string> labels_;
    std::map<std::size_t, Series> recorded_; ///< probe column → its samples
};

/// One line per reference, "floesph: Er_d over 0-TMAX s against LABEL (primary): horizontal
/// X %, vertical Y %", each ending in a newline; empty when there is none.
std::string errorLines(const std::vector<ReferenceError>& errors, Real tMax);

} // namespace floe::app
