#pragma once
// The SDR schedule of a closed loop: P_{t|t-1} and P_{t|t} = P_{t|t-1}/SDR_t for t = 1..T of the
// variance recursion sensor and controller share, along the nominal path (worst-case scaling),
// computed once before the runs and only read by them. A run follows it unless its own draws
// enter the recursion (LoopModel::shared_recursion_depends_on_draws).

#include <vector>

#include "loop_model.hpp"

namespace modjscc::simulate {

class SdrSchedule {
 public:
  // The modulo code's SDR by quadrature (or the authors' shortcut, Scheme 3's mse_update), the
  // other codes' in closed form.
  explicit SdrSchedule(const LoopModel& model);

  const std::vector<double>& predicted() const { return predicted_; }  // P_{t|t-1}, t = 1..T
  const std::vector<double>& filtered() const { return filtered_; }    // P_{t|t}, t = 1..T

 private:
  std::vector<double> predicted_, filtered_;
};

}  // namespace modjscc::simulate
