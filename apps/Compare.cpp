#include "apps/Compare.hpp"

#include "apps/CaseConfig.hpp"
#include "apps/Plots.hpp"
#include "apps/Run.hpp"
#include "apps/Simulation.hpp"
#include "apps/io/AtomicFile.hpp"
#include "core/Error.hpp"
#include "coupling/SchemeTable.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace floe::app {

namespace {

std::vector<std::string> parseSchemes(const std::string& list) {
    std::vector<std::string> out;
    if (list == "all") {
        for (const auto& e : schemeTable())
            out.push_back(e.name);
        return out;
    }
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
        bool known = false;
        for (const auto& e : schemeTable())
            known = known || e.name == name;
        if (!known)
            throw InputError(
                "--schemes: '" + name +
                "' is not a known interface scheme; allowed: all, or a comma-separated "
                "list of: " +
                schemeNames());
        out.push_back(name);
    }
    if (out.empty()) throw InputError("--schemes: no scheme given");
    return out;
}

std::string percent(Real v) {
    if (!std::isfinite(v)) return "–";
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << 100.0 * v;
    return s.str();
}

std::string num(Real v, int digits) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

std::string sci(Real v) {
    std::ostringstream s;
    s << std::scientific << std::setprecision(2) << v;
    return s.str();
}

/// The table's columns: every run of the comparison reads the same case, so the first row's
/// references name the columns of all rows.
std::vector<ReferenceError> columns(const std::vector<RunSummary>& rows) {
    return rows.empty() ? std::vector<ReferenceError>{} : rows.front().references;
}

std::string comparisonMarkdown(const fs::path& caseFile, const std::vector<RunSummary>& rows) {
    const std::vector<ReferenceError> refs = columns(rows);
    std::ostringstream md;
    md << "# Interface schemes compared: " << caseFile.string() << "\n\n"
       << "Er_d = sqrt(sum (d - d0)^2) / sqrt(sum d0^2) over 0-0.4 s (NUMERICS 7) against each "
          "reference of the case";
    if (!refs.empty()) md << " (primary: " << refs.front().label << ")";
    md << "; momentum imbalance = sum |interface momentum created| / sum |load| dt.\n\n"
       << "| scheme | status |";
    for (const auto& ref : refs)
        md << " Er_d dx " << ref.label << " [%] | Er_d dy " << ref.label << " [%] |";
    md << " peak dx [m] | at t [s] | peak dy [m] | at t [s] | wall [s] | solid share | sub-steps "
          "mean / max | momentum imbalance |\n"
       << "|---|---|";
    for (std::size_t k = 0; k < refs.size(); ++k)
        md << "---|---|";
    md << "---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
        const bool ok = r.status == "completed";
        const std::string status = ok ? "completed" : "failed at t = " + num(r.tReached, 4) + " s";
        // A failed run's Er_d covers only 0 … t_reached: marked, not comparable.
        const std::string partial = ok ? "" : " (to t = " + num(r.tReached, 3) + " s)";
        md << "| " << r.scheme << " | " << status << " |";
        for (std::size_t k = 0; k < refs.size(); ++k) {
            const Real nan = std::numeric_limits<Real>::quiet_NaN();
            const bool has = k < r.references.size();
            const Real h = has ? r.references[k].horizontal : nan;
            const Real v = has ? r.references[k].vertical : nan;
            md << " " << percent(h) << (std::isfinite(h) ? partial : "") << " | " << percent(v)
               << (std::isfinite(v) ? partial : "") << " |";
        }
        md << " " << num(r.peakDx, 4) << " | " << num(r.tPeakDx, 3) << " | " << num(r.peakDy, 4)
           << " | " << num(r.tPeakDy, 3) << " | " << num(r.wallSeconds, 1) << " | "
           << num(r.solidShare, 2) << " | " << num(r.subStepsMean, 1) << " / " << r.subStepsMax
           << " | " << sci(r.momentumImbalance) << " |\n";
    }
    if (!rows.empty())
        md << "\n"
           << rows.front().fluidParticles << " fluid and " << rows.front().solidParticles
           << " solid particles; coupling.two_sided_dummies = "
           << (rows.front().twoSidedDummies ? "true" : "false")
           << ", coupling.acceleration_relaxation = " << rows.front().accelerationRelaxation
           << ".\n";
    return md.str();
}

std::string comparisonCsv(const std::vector<RunSummary>& rows) {
    const std::vector<ReferenceError> refs = columns(rows);
    std::ostringstream csv;
    csv << "scheme,status,t_reached,";
    for (const auto& ref : refs)
        csv << "er_d_horizontal_" << ref.label << ",er_d_vertical_" << ref.label << ",";
    csv << "peak_dx,t_peak_dx,peak_dy,t_peak_dy,wall_seconds,solid_share,substeps_mean,"
           "substeps_max,momentum_imbalance,fluid_particles,solid_particles,steps\n";
    for (const auto& r : rows) {
        const bool ok = r.status == "completed";
        csv << r.scheme << "," << (ok ? "completed" : "failed") << "," << r.tReached << ",";
        for (std::size_t k = 0; k < refs.size(); ++k) {
            const Real nan = std::numeric_limits<Real>::quiet_NaN();
            const bool has = k < r.references.size();
            csv << (has ? r.references[k].horizontal : nan) << ","
                << (has ? r.references[k].vertical : nan) << ",";
        }
        csv << r.peakDx << "," << r.tPeakDx << "," << r.peakDy << "," << r.tPeakDy << ","
            << r.wallSeconds << "," << r.solidShare << "," << r.subStepsMean << "," << r.subStepsMax
            << "," << r.momentumImbalance << "," << r.fluidParticles << "," << r.solidParticles
            << "," << r.steps << "\n";
    }
    return csv.str();
}

/// Run the case once per scheme into outDir/<scheme>. 0 when every run completed, 1 when one
/// failed (its row is kept), 2 on bad input, 128 + signal when one was interrupted.
int runEachScheme(const fs::path& caseFile, const std::vector<std::string>& overrides,
                  const std::vector<std::string>& names, const fs::path& outDir,
                  const RunOptions& options, std::vector<RunSummary>& rows) {
    bool anyFailed = false;
    // --output.dir names the comparison's folder; each run goes to a subfolder of it.
    std::vector<std::string> common;
    for (const auto& o : overrides)
        if (o.rfind("--output.dir=", 0) != 0) common.push_back(o);
    for (const std::string& name : names) {
        std::vector<std::string> ov = common;
        ov.push_back("--coupling.scheme=" + name);
        ov.push_back("--output.dir=" + (outDir / name).string());
        CaseConfig config;
        try {
            config = CaseConfig::load(caseFile, ov);
        } catch (const InputError& e) {
            std::cerr << "floesph: error: " << e.what() << "\n";
            return 2;
        }
        std::cerr << "floesph compare: scheme " << name << "\n";
        RunOptions o = options;
        o.plots = false;
        o.overrides = ov;
        RunSummary s;
        const int rc = runLoadedCase(caseFile, config, o, &s);
        if (rc == 2) return 2;   // bad input: the first scheme's check failed, nothing is kept
        if (rc > 128) return rc; // interrupted: the scheme's run.json says how to resume it
        if (rc == 1) anyFailed = true;
        rows.push_back(s);
    }
    return anyFailed ? 1 : 0;
}

} // namespace

int compareSchemes(const fs::path& caseFile, const std::vector<std::string>& overrides,
                   const std::string& schemes, const RunOptions& options) {
    std::vector<std::string> names;
    fs::path outDir;
    try {
        names = parseSchemes(schemes);
        const CaseConfig config = CaseConfig::load(caseFile, overrides);
        if (config.text("case.mode", "fluid") != "coupled")
            config.fail("case.mode", "floesph compare needs case.mode = coupled");
        outDir = config.requiredText("output.dir");
        for (const auto& o : overrides)
            if (o.rfind("--coupling.scheme=", 0) == 0)
                throw InputError("compare sets --coupling.scheme itself; use --schemes");
    } catch (const InputError& e) {
        std::cerr << "floesph: error: " << e.what() << "\n";
        return 2;
    }
    std::vector<RunSummary> rows;
    const int rc = runEachScheme(caseFile, overrides, names, outDir, options, rows);
    if (rc == 2 || rc > 128) return rc;
    const std::string md = comparisonMarkdown(caseFile, rows);
    io::writeFileAtomically(outDir / "comparison.md", md);
    io::writeFileAtomically(outDir / "comparison.csv", comparisonCsv(rows));
    std::cout << md;
    std::cerr << "floesph compare: table in " << (outDir / "comparison.md").string() << "\n";

    if (options.plots) {
        std::vector<std::string> args = {"compare", outDir.string()};
        for (const auto& r : rows)
            args.push_back(r.scheme);
        if (!runPostScript("plot_gate.py", args)) return 3;
    }
    return rc;
}

} // namespace floe::app
