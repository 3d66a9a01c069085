#pragma once
// The sum over runs of a closed loop, in run order: Welford's running mean and squared
// deviations of Jbar_t for every t and the total channel power. Its state is the job's
// SimulationCheckpoint, so a job continues from one to the same bytes.

#include <optional>

#include "modjscc/simulate/closed_loop.hpp"

namespace modjscc::simulate {

class RunAccumulator {
 public:
  // No runs yet, or continuing `resume`: invalid_parameter unless it fits `runs` and `horizon`.
  RunAccumulator(int runs, int horizon, const std::optional<SimulationCheckpoint>& resume);

  long runs_done() const { return state_.runs_done; }
  // Adds run runs_done(): its Jbar_t for t = 1..T and its mean channel power.
  void add(const double* costs, double power);
  const SimulationCheckpoint& checkpoint() const { return state_; }
  // The mean, standard error and channel power over all the runs (runs_done() == runs).
  void fill(SimulationResult& result) const;

 private:
  int runs_, horizon_;
  SimulationCheckpoint state_;
};

}  // namespace modjscc::simulate
