#include "apps/ProbeLine.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace floe::app {

std::vector<ProbeLine> probeLines(const CaseConfig& c, const std::string& usage) {
    std::vector<ProbeLine> lines;
    std::set<std::string> seen;
    for (const CaseValue& v : c.all("probes.probe")) {
        std::istringstream in(v.text);
        ProbeLine p;
        p.line = v;
        in >> p.name >> p.type;
        if (p.name.empty() || p.type.empty()) CaseConfig::fail(v, "probes.probe", usage);
        const bool identifier = std::all_of(p.name.begin(), p.name.end(), [](char ch) {
            return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
        });
        if (!identifier || p.name == "t")
            CaseConfig::fail(v, "probes.probe",
                             "probe name '" + p.name + "' must be letters, digits and _ (not 't')");
        if (!seen.insert(p.name).second)
            CaseConfig::fail(v, "probes.probe", "probe name '" + p.name + "' is used twice");
        std::string rest;
        std::getline(in, rest);
        p.args = {rest, v.where};
        lines.push_back(p);
    }
    return lines;
}

bool isSolidProbeType(const std::string& type) {
    return type == "tip_dx" || type == "tip_dy" || type == "von_mises_max" || type == "surge" ||
           type == "heave" || type == "pitch" || type == "flexure" || type == "mooring_tension";
}

} // namespace floe::app
