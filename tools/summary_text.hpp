#pragma once
// Run summaries as text, exactly (hexadecimal floating point), for the simulation journal and
// the parts of a sharded simulation.

#include <string>
#include <vector>

#include "modjscc/simulate/run_summary.hpp"

namespace modjscc::cli {

/// "summary RUNS POWER_TOTAL POWER_SQUARES", then one "MEAN SQUARES" line per t.
std::string summary_text(const simulate::RunSummary& summary);

/// Reads the summary of `horizon` steps starting at lines[at] and moves `at` past it. Throws
/// std::runtime_error when the lines are not one.
simulate::RunSummary read_summary(const std::vector<std::string>& lines, std::size_t& at,
                                  int horizon);

}  // namespace modjscc::cli
