#include "modjscc/api/setting_request.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/power.hpp"

namespace modjscc::api {
namespace {

std::string named(const char* name) {
  return parameter_name(name);
}

// Exactly one of two alternatives, or the named errors.
void require_one_of(const std::optional<double>& first, const char* first_name,
                    const std::optional<double>& second, const char* second_name,
                    const std::string& what) {
  if (first && second)
    throw conflicting_parameters(named(first_name) + " and " + named(second_name) +
                                 " exclude each other: give " + what + " once");
  if (!first && !second)
    throw missing_parameter(named(first_name) + " or " + named(second_name) + " (" + what +
                            ") is required");
}

// +-300 dB keeps every power ratio a normal double.
double snr_from_db(double snr_db) {
  if (!(std::abs(snr_db) <= 300)) throw invalid_parameter("snr_db", snr_db, "[-300, 300]");
  return from_db(snr_db);
}

}  // namespace

double si_noise_power(double px, const std::optional<double>& pz,
                      const std::optional<double>& si_correlation) {
  if (pz) return require_positive("pz", *pz);
  require_open_interval("si_correlation", *si_correlation, 0.0, 1.0);
  const double noise = px * si_noise_ratio_from_correlation(*si_correlation);
  // rho_c so close to 1 that P_Z is no longer a normal double.
  if (!(noise >= std::numeric_limits<double>::min() && std::isfinite(noise)))
    throw invalid_parameter("si_correlation", *si_correlation,
                            "(0, 1), with P_X (1 - rho_c^2)/rho_c^2 a normal double");
  return noise;
}

double channel_snr(const std::optional<double>& snr_db, const std::optional<double>& snr) {
  require_one_of(snr_db, "snr_db", snr, "snr", "the SNR");
  if (snr_db) return snr_from_db(*snr_db);
  if (!(*snr >= 1e-30 && *snr <= 1e30)) throw invalid_parameter("snr", *snr, "[1e-30, 1e30]");
  return *snr;
}

void SettingRequest::validate() const {
  require_one_of(snr_db, "snr_db", snr, "snr", "the SNR");
  require_one_of(pz, "pz", si_correlation, "si_correlation", "the SI quality");
  channel_snr(snr_db, snr);
  require_positive("px", px);
  const double noise = si_noise_power(px, pz, si_correlation);
  if (!std::isfinite(noise / px) || !(noise / px > 0))
    throw invalid_parameter(pz ? "pz" : "si_correlation", pz ? *pz : *si_correlation,
                            "a value with P_Z/P_X a positive finite double");
}

Setting SettingRequest::setting() const {
  validate();
  return Setting(px, si_noise_power(px, pz, si_correlation), channel_snr(snr_db, snr));
}

void CoefficientRequest::validate() const {
  if (!given()) {
    if (normalize)
      throw conflicting_parameters(named("normalize") + " rescales given coefficients: give " +
                                   named("alpha") + ", " + named("beta") + " and " +
                                   named("delta") + " too");
    return;
  }
  for (auto [value, name] : {std::pair{&alpha, "alpha"}, {&beta, "beta"}, {&delta, "delta"}})
    if (!*value)
      throw missing_parameter(named(name) + " is missing: " + named("alpha") + ", " +
                              named("beta") + " and " + named("delta") +
                              " go together (or none of them)");
  const ModuloEncoder encoder(*alpha, *beta, *delta, representative);
  if (normalize) {
    quadrature::scaled_to_unit_power(encoder);  // refuses an encoder that sends nothing
    return;
  }
  const double power = quadrature::encoder_power(encoder);
  if (power > 1 + 1e-12)
    throw conflicting_parameters("the given coefficients have E[A^2] = " + format_number(power) +
                                 " > 1: not admissible (" + named("normalize") +
                                 " rescales them to E[A^2] = 1)");
}

std::optional<ModuloEncoder> CoefficientRequest::encoder() const {
  validate();
  if (!given()) return std::nullopt;
  const ModuloEncoder encoder(*alpha, *beta, *delta, representative);
  return normalize ? quadrature::scaled_to_unit_power(encoder) : encoder;
}

void ControlRequest::validate() const {
  if (sigma_z2 && si_correlation)
    throw conflicting_parameters(named("sigma_z2") + " and " + named("si_correlation") +
                                 " exclude each other: give one SI model");
  require_finite("lambda", lambda);
  require_positive("sigma_w2", sigma_w2);
  snr_from_db(snr_db);
  require_non_negative("q", q);
  require_positive("r", r);
  si();
}

ControlSetup ControlRequest::setup() const {
  validate();
  return ControlSetup(lambda, sigma_w2, snr_from_db(snr_db), q, r);
}

SiModel ControlRequest::si() const {
  if (sigma_z2) return SiModel::sensor_noise(*sigma_z2);
  return SiModel::correlation(si_correlation.value_or(0.9));
}

}  // namespace modjscc::api
