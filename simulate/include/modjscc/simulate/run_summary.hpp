#pragma once
/// \file
/// The sums a simulation keeps over its runs, in blocks of a fixed number of runs, so that a job
/// split into shards of whole blocks merges to exactly the numbers one process gives.

#include <vector>

#include "modjscc/core/shard.hpp"

namespace modjscc::simulate {

/// Runs are summed in blocks of this many (run b * block_runs is the first of block b; the
/// last block may be shorter). Within a block Welford's update adds run after run; the blocks
/// are then folded in block order. Fixed, so that the numbers do not depend on how a job is
/// split.
constexpr long summary_block_runs = 1024;

/// Welford's sums over consecutive runs: for every t the mean of Jbar_t and its squared
/// deviations, and the sum of the runs' mean channel power and of its square.
struct RunSummary {
  long runs = 0;
  std::vector<double> mean, squares;
  double power_total = 0, power_squares = 0;

  /// Adds one more run: its Jbar_t for t = 1..T (horizon = mean.size()) and its channel power.
  void add(const double* costs, double power);
  /// Appends the runs summed in `next` (Chan, Golub and LeVeque's pairwise update). Adding to
  /// an empty summary copies `next`, so a job of one block gives the same bits as Welford alone.
  void append(const RunSummary& next);
};

/// An empty summary for a horizon of `horizon` steps.
RunSummary empty_summary(int horizon);

/// The runs in block `block` of a job of `runs` runs.
long block_runs(long runs, long block);
/// The number of blocks of a job of `runs` runs.
long block_count(long runs);
/// The runs of `shard`'s blocks (block b is share b mod N + 1's).
long share_runs(long runs, const Shard& shard);
/// Throws invalid_parameter naming "shard" unless 1 <= K <= N and N is at most the job's
/// blocks (no share without runs).
void check_shard(const Shard& shard, long runs);

}  // namespace modjscc::simulate
