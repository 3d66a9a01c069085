#pragma once
/// \file
/// The uncertainty ranges of Schemes 4-5: [low, high] factors of the true L_t (or R_t), and
/// their text form "LOW,HIGH", each a number or a fraction ("1/3,3"), as the CLI takes them.

#include <string>

namespace modjscc::simulate {

/// A closed interval [low, high] of factors.
struct FactorRange {
  double low, high;
};

/// Parses "LOW,HIGH"; throws std::invalid_argument naming `name` (e.g. "--l-range") unless both
/// are finite numbers or fractions with 0 < LOW <= HIGH.
FactorRange parse_factor_range(const std::string& name, const std::string& text);

/// Throws std::invalid_argument naming `name` unless 0 < low <= high, both finite.
void validate(const std::string& name, const FactorRange& range);

}  // namespace modjscc::simulate
