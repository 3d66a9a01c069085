#include "sdr_schedule.hpp"

#include <cmath>
#include <map>

#include "modjscc/core/setting.hpp"
#include "modjscc/quadrature/sdr.hpp"

namespace modjscc::simulate {
namespace {

// The authors' code (their Fig. 3) took the linear scheme's P_{t|t} times 10^(-1/20), i.e. its
// SDR raised by 0.5 dB.
const double authors_sdr_factor = std::pow(10.0, 1.0 / 20);

// The modulo code's SDR at the SI ratio of P_{t|t-1}. Each ratio is computed once: with a fixed
// ratio, or once P has settled, the ratio repeats exactly.
class ModuloSdr {
 public:
  explicit ModuloSdr(const LoopModel& model) : model_(model) {}

  double operator()(double predicted) {
    const double s2 = model_.si().si_noise_ratio(predicted);
    const auto known = known_.find(s2);
    if (known != known_.end()) return known->second;
    return known_[s2] = computed(s2);
  }

 private:
  double computed(double s2) const {
    const SimulationOptions& o = model_.options();
    const double snr = model_.setup().snr();
    // The authors' code took the linear scheme's SDR raised by 0.5 dB instead.
    if (model_.traits().uses_mse_update && o.mse_update == MseUpdate::linear_minus_1db)
      return (1 + snr + 1 / s2) * authors_sdr_factor;
    quadrature::SdrOptions accurate;
    accurate.relative_tolerance = 1e-10;
    return quadrature::sdr_modulo(*o.encoder, Setting(1.0, s2, snr), accurate).sdr;
  }

  const LoopModel& model_;
  std::map<double, double> known_;
};

}  // namespace

SdrSchedule::SdrSchedule(const LoopModel& model) {
  const int horizon = model.options().horizon;
  predicted_.resize(static_cast<std::size_t>(horizon));
  filtered_.resize(static_cast<std::size_t>(horizon));
  ModuloSdr modulo_sdr(model);
  SharedVariances v = model.initial_variances();
  for (int t = 0; t < horizon; ++t) {
    const double filtered = model.has_closed_form() ? model.closed_form_filtered_variance(v)
                                                    : v.predicted / modulo_sdr(v.predicted);
    predicted_[t] = v.predicted;
    filtered_[t] = filtered;
    model.advance(v, filtered, model.worst_case(t));
  }
}

}  // namespace modjscc::simulate
