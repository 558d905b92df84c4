#pragma once
/// \file Compare.hpp
/// `floesph compare CASE.ini [--schemes a,b,…|all]`: the coupled case once per interface
/// scheme (every other override applies to all runs; --output.dir names the comparison's
/// folder), each in <output.dir>/<scheme>/, then
/// <output.dir>/comparison.md and comparison.csv (Er_d horizontal and vertical against every
/// reference of the case, one column pair per label, er_d_horizontal_LABEL and
/// er_d_vertical_LABEL in the CSV, the primary first (apps/TipReferences.hpp); peak tip
/// displacements and their times, wall time, sub-steps per fluid step, momentum imbalance) and
/// the plots compare_tip.png (all schemes over every reference, Z19 Fig. 4) and
/// compare_snapshots.png (pressure at 0.04, 0.08, 0.12, 0.16 s, Z19 Fig. 3).

#include "apps/Run.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace floe::app {

/// `schemes`: comma-separated names or "all". Exit codes: 0 every scheme ran to the end,
/// 1 at least one failed numerically (the table says which), 2 bad input (nothing written),
/// 3 a plot failed.
int compareSchemes(const std::filesystem::path& caseFile, const std::vector<std::string>& overrides,
                   const std::string& schemes, const RunOptions& options);

} // namespace floe::app
