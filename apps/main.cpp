/// \file main.cpp
/// The floesph command line. All errors reach here as exceptions; this is the only place that
/// turns them into exit codes.

#include "apps/CaseSchema.hpp"
#include "apps/Compare.hpp"
#include "apps/Run.hpp"
#include "apps/SourceId.hpp"
#include "apps/io/OutputError.hpp"
#include "core/Error.hpp"

#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#ifndef FLOESPH_VERSION
#define FLOESPH_VERSION "unknown"
#endif

namespace {

const char* kUsage = R"(usage:
  floesph run CASE.ini [--section.key=value ...] [--threads N] [--no-plots] [--no-progress]
                    [--resume OUTDIR/snap_NNNNNN.h5]
                        continue a run (any mode) from one of its snapshots, bit for bit
                        (same case and overrides, any --threads; another output.dir)
  floesph compare CASE.ini [--schemes a,b,...|all] [--section.key=value ...] [--threads N]
                        [--no-plots] [--no-progress]
                        run a coupled case once per interface scheme and tabulate them
  floesph keys          list every case key with its meaning
  floesph --version

exit codes: 0 done, 1 the run failed numerically or its output could not be written
            (output so far kept), 2 bad input (nothing written), 3 the run finished but a
            plot failed, 130 / 143 interrupted by SIGINT / SIGTERM (snapshot written; a
            second signal aborts at once)
)";

int usageError(const std::string& what) {
    std::cerr << "floesph: error: " << what << "\n" << kUsage;
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    // Past a file-size limit (ulimit -f) a write should fail with EFBIG and be reported like
    // a full disk, not kill the program with SIGXFSZ and no word.
    std::signal(SIGXFSZ, SIG_IGN);
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
        std::cout << kUsage;
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version" || args[0] == "version") {
        std::cout << "floesph " << FLOESPH_VERSION << " (source " << floe::app::sourceId() << ")\n";
        return 0;
    }
    if (args[0] == "keys") {
        for (const auto& k : floe::app::caseSchema())
            std::cout << k.name << (k.repeatable ? " (repeatable)" : "") << "\n    " << k.help
                      << "\n";
        return 0;
    }
    const bool compare = args[0] == "compare";
    if (args[0] != "run" && !compare) return usageError("unknown command '" + args[0] + "'");
    if (args.size() < 2 || args[1].rfind("--", 0) == 0)
        return usageError(args[0] + " needs a case file");

    floe::app::RunOptions options;
    std::vector<std::string> overrides;
    std::string schemes = "all";
    for (std::size_t k = 2; k < args.size(); ++k) {
        const std::string& a = args[k];
        if (compare && (a == "--schemes" || a.rfind("--schemes=", 0) == 0)) {
            if (a == "--schemes" && k + 1 >= args.size())
                return usageError("--schemes needs a list of scheme names or 'all'");
            schemes = a == "--schemes" ? args[++k] : a.substr(10);
        } else if (!compare && (a == "--resume" || a.rfind("--resume=", 0) == 0)) {
            const std::string v =
                a == "--resume" ? (k + 1 < args.size() ? args[++k] : "") : a.substr(9);
            if (v.empty())
                return usageError("--resume needs a snapshot file (OUTDIR/snap_NNNNNN.h5)");
            options.resumeFrom = v;
        } else if (a == "--no-plots") {
            options.plots = false;
        } else if (a == "--no-progress") {
            options.progress = false;
        } else if (a == "--threads" || a.rfind("--threads=", 0) == 0) {
            std::string v =
                a == "--threads" ? (k + 1 < args.size() ? args[++k] : "") : a.substr(10);
            try {
                std::size_t used = 0;
                options.threads = std::stoi(v, &used);
                if (used != v.size() || options.threads < 1) throw std::invalid_argument(v);
            } catch (const std::exception&) {
                return usageError("--threads needs a positive integer, got '" + v + "'");
            }
        } else if (a.rfind("--", 0) == 0) {
            overrides.push_back(a);
        } else {
            return usageError("unexpected argument '" + a + "'");
        }
    }
    try {
        if (compare) return floe::app::compareSchemes(args[1], overrides, schemes, options);
        return floe::app::runCase(args[1], overrides, options);
    } catch (const floe::InputError& e) {
        std::cerr << "floesph: error: " << e.what() << "\n";
        return 2;
    } catch (const floe::io::OutputError& e) {
        std::cerr << "floesph: error: the output could not be written: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "floesph: internal error: " << e.what() << "\n";
        return 4;
    }
}
