#pragma once
// The flags that give a control setup, shared by `bounds` and `horizon`. Defaults: the paper's
// Fig. 3 setup (lambda = 2, sigma_W^2 = 1, SNR = 6 dB, q = 5, r = 1) with the SI model its
// curves were drawn with, rho_c = 0.9.

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

#include "modjscc/core/control_cost.hpp"

namespace modjscc::cli {

struct ControlFlags {
  double lambda = 2, sigma_w2 = 1, snr_db = 6, q = 5, r = 1;
  double sigma_z2 = NAN, si_correlation = 0.9;
  std::string representative = "lattice";

  /// The validated setup and SI model; bad values throw std::invalid_argument naming the flag.
  ControlSetup setup() const;
  SiModel si() const;
};

/// Registers --lambda, --sigma-w2, --sigma-z2 | --si-correlation, --snr-db, --q, --r and
/// --representative on `command`.
void add_control_options(CLI::App& command, ControlFlags& flags);

}  // namespace modjscc::cli
