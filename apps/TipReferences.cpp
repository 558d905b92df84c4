#include "apps/TipReferences.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace fs = std::filesystem;

namespace floe::app {

namespace {

const char* kSeries = "reference.series";
const char* kPrimary = "reference.primary";

// The label becomes part of JSON keys and CSV column names, so it is kept to one plain word.
bool validLabel(const std::string& s) {
    if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) return false;
    return std::all_of(s.begin(), s.end(), [](char ch) {
        return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
    });
}

std::string tipProbeNames(const std::vector<SolidProbeSpec>& probes) {
    std::string out;
    for (const auto& p : probes)
        if (p.kind == SolidProbeSpec::Kind::TipDx || p.kind == SolidProbeSpec::Kind::TipDy)
            out += (out.empty() ? "" : ", ") + p.name;
    return out.empty() ? "none" : out;
}

std::string percent(Real v) {
    if (!std::isfinite(v)) return "-";
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << 100.0 * v << " %";
    return s.str();
}

} // namespace

TipReferences TipReferences::fromCase(const CaseConfig& c,
                                      const std::vector<SolidProbeSpec>& probes) {
    TipReferences r;
    for (const CaseValue& v : c.all(kSeries)) {
        std::istringstream in(v.text);
        TipReference ref;
        std::string file;
        in >> ref.label >> ref.probe;
        std::getline(in, file);
        file.erase(0, file.find_first_not_of(" \t"));
        if (ref.probe.empty() || file.empty())
            CaseConfig::fail(v, kSeries,
                             "expected LABEL PROBE FILE, e.g. 'experiment tip_dx "
                             "reference/experiment_tip_dx.txt'");
        if (!validLabel(ref.label))
            CaseConfig::fail(v, kSeries,
                             "label '" + ref.label +
                                 "': allowed are lower-case letters, digits and '_', starting "
                                 "with a letter (it names the columns er_d_horizontal_LABEL and "
                                 "er_d_vertical_LABEL)");
        const auto probe = std::find_if(probes.begin(), probes.end(), [&](const auto& p) {
            return p.name == ref.probe &&
                   (p.kind == SolidProbeSpec::Kind::TipDx || p.kind == SolidProbeSpec::Kind::TipDy);
        });
        if (probe == probes.end())
            CaseConfig::fail(v, kSeries,
                             "no tip_dx or tip_dy probe named '" + ref.probe +
                                 "' in [probes]; the case's tip probes: " + tipProbeNames(probes));
        ref.column = static_cast<std::size_t>(probe - probes.begin());
        ref.axis = probe->kind == SolidProbeSpec::Kind::TipDx ? "horizontal" : "vertical";
        for (std::size_t k = 0; k < r.series_.size(); ++k)
            if (r.series_[k].label == ref.label && r.series_[k].axis == ref.axis)
                CaseConfig::fail(v, kSeries,
                                 "the label '" + ref.label + "' already has a " + ref.axis +
                                     " series (" + c.all(kSeries)[k].where +
                                     "); a label has at most one series per axis");
        ref.file = c.directory() / file;
        if (!fs::is_regular_file(ref.file))
            CaseConfig::fail(v, kSeries, "file " + ref.file.string() + " does not exist");
        try {
            ref.series = readSeries(ref.file);
        } catch (const InputError& e) {
            CaseConfig::fail(v, kSeries, e.what());
        }
        ref.offset = referenceOffset(ref.series);
        if (std::find(r.labels_.begin(), r.labels_.end(), ref.label) == r.labels_.end())
            r.labels_.push_back(ref.label);
        r.recorded_[ref.column]; // the probe's samples are kept from the run's start
        r.series_.push_back(std::move(ref));
    }
    if (c.has(kPrimary)) {
        if (r.series_.empty()) c.fail(kPrimary, "there is no reference.series line for it to name");
        const std::string primary = c.value(kPrimary).text;
        const auto at = std::find(r.labels_.begin(), r.labels_.end(), primary);
        if (at == r.labels_.end()) {
            std::string allowed;
            for (const auto& l : r.labels_)
                allowed += (allowed.empty() ? "" : " ") + l;
            c.fail(kPrimary, "no reference.series has this label; allowed: " + allowed);
        }
        std::rotate(r.labels_.begin(), at, at + 1);
    }
    return r;
}

void TipReferences::record(Real t, const std::vector<Real>& solidValues) {
    for (auto& [column, s] : recorded_) {
        s.t.push_back(t);
        s.value.push_back(solidValues[column]);
    }
}

std::vector<ReferenceError> TipReferences::errors(Real tMax) const {
    std::vector<ReferenceError> out;
    for (const std::string& label : labels_) {
        ReferenceError e;
        e.label = label;
        e.primary = out.empty();
        for (const TipReference& ref : series_) {
            if (ref.label != label) continue;
            const Series& sim = recorded_.at(ref.column);
            const Real er =
                sim.t.empty() ? ErrorMeasure{}.value : relativeError(sim, ref.series, tMax);
            (ref.axis == "horizontal" ? e.horizontal : e.vertical) = er;
        }
        out.push_back(e);
    }
    return out;
}

void TipReferences::report(io::JsonObject& r, Real tMax) const {
    if (series_.empty()) return;
    r.set("reference_primary", labels_.front());
    std::vector<ErrorMeasure> measured;
    for (const TipReference& ref : series_) {
        const Series& sim = recorded_.at(ref.column);
        measured.push_back(sim.t.empty() ? ErrorMeasure{} : measureError(sim, ref.series, tMax));
    }
    for (const std::string& label : labels_)
        for (std::size_t k = 0; k < series_.size(); ++k)
            if (series_[k].label == label)
                r.set("er_d_" + series_[k].axis + "_" + label, measured[k].value);
    io::JsonObject& all = r.object("references");
    for (const std::string& label : labels_) {
        io::JsonObject& one = all.object(label);
        one.set("primary", label == labels_.front());
        for (std::size_t k = 0; k < series_.size(); ++k) {
            const TipReference& ref = series_[k];
            if (ref.label != label) continue;
            io::JsonObject& axis = one.object(ref.axis);
            axis.set("probe", ref.probe);
            axis.set("file", fs::absolute(ref.file).lexically_normal().string());
            axis.set("offset_subtracted", ref.offset);
            axis.set("samples_compared", static_cast<long long>(measured[k].samples));
            axis.set("er_d", measured[k].value);
        }
    }
}

std::string errorLines(const std::vector<ReferenceError>& errors, Real tMax) {
    std::ostringstream out;
    for (const ReferenceError& e : errors)
        out << "floesph: Er_d over 0-" << tMax << " s against " << e.label
            << (e.primary ? " (primary)" : "") << ": horizontal " << percent(e.horizontal)
            << ", vertical " << percent(e.vertical) << "\n";
    return out.str();
}

} // namespace floe::app
