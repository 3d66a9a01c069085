#include "modjscc/simulate/run_summary.hpp"

#include <algorithm>

namespace modjscc::simulate {

void RunSummary::add(const double* costs, double power) {
  const double n = static_cast<double>(runs + 1);
  for (std::size_t t = 0; t < mean.size(); ++t) {
    const double delta = costs[t] - mean[t];
    mean[t] += delta / n;
    squares[t] += delta * (costs[t] - mean[t]);
  }
  power_total += power;
  power_squares += power * power;
  ++runs;
}

void RunSummary::append(const RunSummary& next) {
  if (next.runs == 0) return;
  if (runs == 0) {
    *this = next;
    return;
  }
  const double before = static_cast<double>(runs), added = static_cast<double>(next.runs);
  const double total = before + added;
  for (std::size_t t = 0; t < mean.size(); ++t) {
    const double delta = next.mean[t] - mean[t];
    mean[t] += delta * (added / total);
    squares[t] += next.squares[t] + delta * delta * (before * added / total);
  }
  power_total += next.power_total;
  power_squares += next.power_squares;
  runs += next.runs;
}

RunSummary empty_summary(int horizon) {
  RunSummary summary;
  summary.mean.assign(static_cast<std::size_t>(horizon), 0.0);
  summary.squares.assign(static_cast<std::size_t>(horizon), 0.0);
  return summary;
}

long block_runs(long runs, long block) {
  return std::clamp<long>(runs - block * summary_block_runs, 0, summary_block_runs);
}

long block_count(long runs) {
  return (runs + summary_block_runs - 1) / summary_block_runs;
}

}  // namespace modjscc::simulate
