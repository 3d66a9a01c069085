#pragma once
// Grid flags: "START:STOP:STEP" (inclusive) or a comma list "a,b,c".

#include <string>
#include <vector>

namespace modjscc::cli {

/// The values of a grid flag. Throws std::invalid_argument naming `flag` for a malformed range
/// (STOP < START, STEP <= 0, non-numbers, NaN or infinities, more than a million values).
/// Range values are start + i*step rounded to 12 significant digits (so 0.1 steps print as
/// 0.3, not 0.30000000000000004). Every value must lie in [lowest, highest].
std::vector<double> parse_grid(const std::string& flag, const std::string& text, double lowest,
                               double highest);

}  // namespace modjscc::cli
