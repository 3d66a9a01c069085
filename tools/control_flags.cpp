#include "control_flags.hpp"

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/setting.hpp"
#include "setting_flags.hpp"

namespace modjscc::cli {

ControlSetup ControlFlags::setup() const {
  try {
    return ControlSetup(lambda, sigma_w2, from_db(require_finite("snr_db", snr_db)), q, r);
  } catch (const invalid_parameter& error) {
    rethrow_as_flag(error);
  }
}

SiModel ControlFlags::si() const {
  try {
    return std::isnan(sigma_z2) ? SiModel::correlation(si_correlation)
                                : SiModel::sensor_noise(sigma_z2);
  } catch (const invalid_parameter& error) {
    rethrow_as_flag(error);
  }
}

void add_control_options(CLI::App& command, ControlFlags& flags) {
  command.add_option("--lambda", flags.lambda, "plant gain lambda")->capture_default_str();
  command.add_option("--sigma-w2", flags.sigma_w2, "process noise variance sigma_W^2")
      ->capture_default_str();
  CLI::Option* sensor = command.add_option(
      "--sigma-z2", flags.sigma_z2,
      "SI sensor noise variance sigma_Z^2 (the paper's text; the SI ratio moves with P)");
  command
      .add_option("--si-correlation", flags.si_correlation,
                  "SI as a fixed correlation rho_c with the normalized innovation (the authors' "
                  "code, the paper's Figs. 3-5)")
      ->capture_default_str()
      ->excludes(sensor);
  command.add_option("--snr-db", flags.snr_db, "channel SNR in dB")->capture_default_str();
  command.add_option("--q", flags.q, "state cost weight q >= 0")->capture_default_str();
  command.add_option("--r", flags.r, "control cost weight r > 0")->capture_default_str();
  add_representative_option(command, flags.representative);
}

}  // namespace modjscc::cli
