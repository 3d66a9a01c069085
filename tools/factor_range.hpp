#pragma once
// The uncertainty ranges of Schemes 4-5 on the command line: "LOW,HIGH" factors of the true
// value, each a number or a fraction ("1/3,3").

#include <string>

#include "modjscc/simulate/closed_loop.hpp"

namespace modjscc::cli {

/// Parses `text`; throws std::invalid_argument naming `flag` unless 0 < LOW <= HIGH, finite.
simulate::FactorRange parse_factor_range(const std::string& flag, const std::string& text);

}  // namespace modjscc::cli
