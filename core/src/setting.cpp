#include "modjscc/core/setting.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc {

double from_db(double db) {
  return std::pow(10.0, require_finite("snr_db", db) / 10.0);
}

double to_db(double ratio) {
  return 10.0 * std::log10(ratio);
}

double si_noise_ratio_from_correlation(double rho_c) {
  require_open_interval("si_correlation", rho_c, 0.0, 1.0);
  return (1.0 - rho_c) * (1.0 + rho_c) / (rho_c * rho_c);
}

Setting::Setting(double px, double pz, double snr)
    : px_(require_positive("px", px)),
      pz_(require_positive("pz", pz)),
      snr_(require_positive("snr", snr)) {
  // +-300 dB keeps every SDR of the setting a normal double.
  if (!(pz_ / px_ >= 1e-30 && pz_ / px_ <= 1e30))
    throw outside_supported_range("P_Z/P_X = " + format_number(pz_ / px_) +
                                  " is outside the supported range [1e-30, 1e30]");
}

Setting Setting::from_snr_db(double px, double pz, double snr_db) {
  return Setting(px, pz, from_db(snr_db));
}

}  // namespace modjscc
