#include "modjscc/core/closed_forms.hpp"

#include <cmath>

namespace modjscc {

double sdr_no_si(const Setting& setting) {
  return 1.0 + setting.snr();
}

double sdr_two_sided(const Setting& setting) {
  return (1.0 + setting.px() / setting.pz()) * (1.0 + setting.snr());
}

double sdr_linear(const Setting& setting) {
  return 1.0 + setting.snr() + setting.px() / setting.pz();
}

double linear_mmse_estimate(const Setting& setting, double b, double y) {
  const double px = setting.px(), pz = setting.pz(), snr = setting.snr();
  return (std::sqrt(px) * pz * b + (px / snr) * y) / (pz + (px + pz) / snr);
}

}  // namespace modjscc
