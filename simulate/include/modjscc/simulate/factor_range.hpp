#pragma once
/// \file
/// The uncertainty ranges of Schemes 4-5: [low, high] factors of the true L_t (or R_t).

namespace modjscc::simulate {

/// A closed interval [low, high] of factors, 0 < low <= high.
struct FactorRange {
  double low, high;
};

}  // namespace modjscc::simulate
