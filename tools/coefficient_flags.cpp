#include "coefficient_flags.hpp"

#include <stdexcept>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/power.hpp"
#include "setting_flags.hpp"

namespace modjscc::cli {

void add_coefficient_options(CLI::App& command, CoefficientFlags& flags) {
  command.add_option("--alpha", flags.alpha,
                     "given modulo coefficient alpha (with --beta, --delta; optimized if none)");
  command.add_option("--beta", flags.beta, "given modulo coefficient beta");
  command.add_option("--delta", flags.delta, "given cell width Delta");
  command.add_flag("--normalize", flags.normalize,
                   "rescale the given (alpha, beta) to unit power E[A^2] = 1");
}

std::optional<ModuloEncoder> given_encoder(const CoefficientFlags& flags,
                                           Representative representative) {
  const int count = !std::isnan(flags.alpha) + !std::isnan(flags.beta) + !std::isnan(flags.delta);
  if (count == 0) return std::nullopt;
  if (count < 3)
    throw std::invalid_argument("--alpha, --beta and --delta go together (or none of them)");
  try {
    const ModuloEncoder encoder(flags.alpha, flags.beta, flags.delta, representative);
    if (flags.normalize) return quadrature::scaled_to_unit_power(encoder);
    const double power = quadrature::encoder_power(encoder);
    if (power > 1 + 1e-12)
      throw std::invalid_argument("the given coefficients have E[A^2] = " + format_number(power) +
                                  " > 1: not admissible (--normalize rescales them to E[A^2] = 1)");
    return encoder;
  } catch (const invalid_parameter& error) {
    rethrow_as_flag(error);
  }
}

}  // namespace modjscc::cli
