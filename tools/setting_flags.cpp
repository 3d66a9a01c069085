#include "setting_flags.hpp"

namespace modjscc::cli {

void SettingFlags::require_given() const {
  if (snr_db_option->count() + snr_option->count() == 0)
    throw CLI::RequiredError("--snr-db or --snr");
  if (pz_option->count() + si_correlation_option->count() == 0)
    throw CLI::RequiredError("--pz or --si-correlation");
}

double SettingFlags::noise_power() const {
  try {
    const double noise = !std::isnan(pz) ? pz
                                         : require_positive("px", px) *
                                               si_noise_ratio_from_correlation(si_correlation);
    return Setting(px, noise, 1.0).pz();
  } catch (const invalid_parameter& error) {
    rethrow_as_flag(error);
  }
}

Setting SettingFlags::setting() const {
  const double noise = noise_power();
  try {
    return Setting(px, noise, !std::isnan(snr) ? snr : from_db(snr_db));
  } catch (const invalid_parameter& error) {
    rethrow_as_flag(error);
  }
}

void add_setting_options(CLI::App& command, SettingFlags& flags, bool with_snr) {
  if (with_snr) {
    flags.snr_db_option = command.add_option("--snr-db", flags.snr_db, "channel SNR in dB");
    flags.snr_option =
        command.add_option("--snr", flags.snr, "channel SNR, linear (instead of --snr-db)");
    flags.snr_db_option->excludes(flags.snr_option);
  }
  command.add_option("--px", flags.px, "source power P_X")->capture_default_str();
  flags.pz_option = command.add_option("--pz", flags.pz, "SI noise power P_Z (Y = X + Z)");
  flags.si_correlation_option =
      command.add_option("--si-correlation", flags.si_correlation,
                         "SI as correlation rho_c in (0,1): P_Z = P_X (1 - rho_c^2)/rho_c^2");
  flags.pz_option->excludes(flags.si_correlation_option);
}

void add_representative_option(CLI::App& command, std::string& representative) {
  command
      .add_option("--representative", representative,
                  "cell representative: lattice (t_k = k Delta, the paper's formula) or centroid "
                  "(Gaussian centroid, the authors' code)")
      ->check(CLI::IsMember({"lattice", "centroid"}))
      ->capture_default_str();
}

void rethrow_as_flag(const invalid_parameter& error) {
  throw std::invalid_argument(error.message([](const std::string& name) {
    std::string flag = "--" + name;
    for (char& c : flag)
      if (c == '_') c = '-';
    return flag;
  }));
}

}  // namespace modjscc::cli
