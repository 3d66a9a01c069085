#include "run_accumulator.hpp"

#include <algorithm>
#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::simulate {
namespace {

// Throws invalid_parameter unless `resume` is a checkpoint of a job of `runs` and `horizon`.
void check_fits(const SimulationCheckpoint& resume, int runs, int horizon) {
  if (resume.runs_done < 0 || resume.runs_done > runs)
    throw invalid_parameter("resume.runs_done", static_cast<double>(resume.runs_done), "[0, runs]");
  const std::size_t size = static_cast<std::size_t>(horizon);
  if (resume.mean.size() != size || resume.squares.size() != size)
    throw invalid_parameter("resume.mean.size", static_cast<double>(resume.mean.size()),
                            "{horizon}");
}

}  // namespace

RunAccumulator::RunAccumulator(int runs, int horizon,
                               const std::optional<SimulationCheckpoint>& resume)
    : runs_(runs), horizon_(horizon) {
  if (resume) {
    check_fits(*resume, runs, horizon);
    state_ = *resume;
  } else {
    state_.mean.assign(static_cast<std::size_t>(horizon), 0.0);
    state_.squares.assign(static_cast<std::size_t>(horizon), 0.0);
  }
}

void RunAccumulator::add(const double* costs, double power) {
  const double n = static_cast<double>(state_.runs_done + 1);
  for (int t = 0; t < horizon_; ++t) {
    const double delta = costs[t] - state_.mean[t];
    state_.mean[t] += delta / n;
    state_.squares[t] += delta * (costs[t] - state_.mean[t]);
  }
  state_.power_total += power;
  state_.power_squares += power * power;
  ++state_.runs_done;
}

void RunAccumulator::fill(SimulationResult& result) const {
  result.cost_mean = state_.mean;
  result.cost_stderr.resize(static_cast<std::size_t>(horizon_));
  for (int t = 0; t < horizon_; ++t)
    result.cost_stderr[t] = std::sqrt(state_.squares[t] / (runs_ - 1.0) / runs_);
  result.channel_power = state_.power_total / runs_;
  const double spread = state_.power_squares - state_.power_total * result.channel_power;
  result.channel_power_stderr = std::sqrt(std::max(spread, 0.0) / (runs_ - 1.0) / runs_);
}

}  // namespace modjscc::simulate
