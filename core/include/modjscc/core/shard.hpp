#pragma once
/// \file
/// Share K of N of a job (1-based, GNU split's K/N), for jobs split over machines.

#include <cstddef>
#include <string>

namespace modjscc {

/// Item i (a grid point of a table, a block of runs of a simulation) is share K's when
/// i mod N = K - 1: interleaved, so neighbouring items (of similar cost) go to different shares.
struct Shard {
  long index = 1, count = 1;
  bool holds(std::size_t item) const {
    return static_cast<long>(item % static_cast<std::size_t>(count)) == index - 1;
  }
  bool whole() const { return count == 1; }
  /// "K/N", as the flag takes it.
  std::string name() const { return std::to_string(index) + "/" + std::to_string(count); }
};

}  // namespace modjscc
