#pragma once
// The flags that give a JSCC setting, shared by the subcommands: --snr-db | --snr, --px,
// --pz | --si-correlation. And the translation of library errors into flag names.

#include <CLI/CLI.hpp>
#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/setting.hpp"

namespace modjscc::cli {

struct SettingFlags {
  double snr_db = NAN, snr = NAN, px = 1.0, pz = NAN, si_correlation = NAN;
  CLI::Option *snr_db_option = nullptr, *snr_option = nullptr, *pz_option = nullptr,
              *si_correlation_option = nullptr;

  /// True when the SI was given as a correlation.
  bool si_from_correlation() const { return std::isnan(pz); }
  /// Throws CLI::RequiredError when a setting flag is missing.
  void require_given() const;
  /// The validated setting; bad values throw std::invalid_argument naming the flag.
  Setting setting() const;
  /// Just P_Z, from --pz or from --si-correlation and --px (validated the same way).
  double noise_power() const;
};

/// Registers --snr-db, --snr (unless `with_snr` is false), --px, --pz and --si-correlation on
/// `command`.
void add_setting_options(CLI::App& command, SettingFlags& flags, bool with_snr = true);

/// Registers --representative lattice|centroid (default lattice) on `command`.
void add_representative_option(CLI::App& command, std::string& representative);

/// Library errors name the parameter ("snr_db"); on the command line it is the flag
/// ("--snr-db"): rethrows `error` as std::invalid_argument worded with the flag.
[[noreturn]] void rethrow_as_flag(const invalid_parameter& error);

}  // namespace modjscc::cli
