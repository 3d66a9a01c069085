#include "modjscc/simulate/run_summary.hpp"

#include <algorithm>
#include <string>

#include "modjscc/core/invalid_parameter.hpp"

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

long share_runs(long runs, const Shard& shard) {
  long total = 0;
  for (long block = shard.index - 1; block < block_count(runs); block += shard.count)
    total += block_runs(runs, block);
  return total;
}

void check_shard(const Shard& shard, long runs) {
  const long blocks = block_count(runs);
  if (shard.index < 1 || shard.index > shard.count)
    throw invalid_parameter("shard", shard.name(), "K/N with 1 <= K <= N", "is not a share K/N");
  if (shard.count > blocks)
    throw invalid_parameter("shard", shard.name(), "K/N with N <= " + std::to_string(blocks),
                            "leaves shares without runs: the " + std::to_string(runs) +
                                " runs are " + std::to_string(blocks) + " blocks of up to " +
                                std::to_string(summary_block_runs) +
                                ", so N <= " + std::to_string(blocks));
}

}  // namespace modjscc::simulate
