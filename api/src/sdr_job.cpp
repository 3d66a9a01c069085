#include "modjscc/api/sdr_job.hpp"

#include <fstream>

#include "modjscc/api/choices.hpp"
#include "modjscc/api/text_input.hpp"
#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/power.hpp"

namespace modjscc::api {

void SdrRequest::validate() const {
  setting.validate();
  for (auto [value, name] : {std::pair{&alpha, "alpha"}, {&beta, "beta"}, {&delta, "delta"}})
    if (!*value) throw missing_parameter(parameter_name(name) + " is required");
  const ModuloEncoder encoder(*alpha, *beta, *delta, representative);
  if (normalize) quadrature::scaled_to_unit_power(encoder);  // refuses one that sends nothing
  require_open_interval("relative_tolerance", relative_tolerance, 1e-14, 1.0);
}

SdrReport run_sdr(const SdrRequest& request) {
  request.validate();
  const Setting setting = request.setting.setting();
  ModuloEncoder encoder(*request.alpha, *request.beta, *request.delta, request.representative);
  if (request.normalize) encoder = quadrature::scaled_to_unit_power(encoder);
  quadrature::SdrOptions options;
  options.relative_tolerance = request.relative_tolerance;
  return {setting, encoder, quadrature::encoder_power(encoder),
          quadrature::sdr_modulo(encoder, setting, options)};
}

Json to_json(const SdrReport& report, Detail detail) {
  const Setting& s = report.setting;
  const quadrature::SdrResult& r = report.result;
  Json out = {{"snr_db", to_db(s.snr())},
              {"px", s.px()},
              {"pz", s.pz()},
              {"representative", to_string(report.encoder.representative())},
              {"alpha", report.encoder.alpha()},
              {"beta", report.encoder.beta()},
              {"delta", report.encoder.delta()},
              {"power", report.power},
              {"admissible", report.power <= 1.0},
              {"sdr", r.sdr},
              {"sdr_db", to_db(r.sdr)},
              {"distortion", r.distortion * s.px()},
              {"error_estimate", r.error_estimate},
              {"sdr_linear", sdr_linear(s)},
              {"sdr_two_sided", sdr_two_sided(s)},
              {"sdr_no_si", sdr_no_si(s)}};
  if (detail == Detail::full) {
    out["relative_error_estimate"] = r.relative_error_estimate;
    out["evaluations"] = r.evaluations;
    out["panels"] = r.panels;
    out["status"] = quadrature::to_string(r.status);
  }
  return out;
}

namespace {

// The column `name` of `header`, or -1.
long column_of(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<long>(i);
  return -1;
}

SdrRequest batch_row(const std::vector<std::string>& header, const std::vector<std::string>& fields,
                     const SdrRequest& defaults) {
  if (fields.size() != header.size())
    throw parameter_error("the row has " + std::to_string(fields.size()) + " fields, the header " +
                          std::to_string(header.size()));
  auto number = [&](const char* name) -> std::optional<double> {
    const long i = column_of(header, name);
    if (i < 0) return std::nullopt;
    return parse_number(name, fields[static_cast<std::size_t>(i)]);
  };
  SdrRequest request = defaults;
  request.setting = {number("snr_db"), std::nullopt, number("px").value_or(defaults.setting.px),
                     number("pz"), std::nullopt};
  request.alpha = number("alpha");
  request.beta = number("beta");
  request.delta = number("delta");
  if (const long i = column_of(header, "representative"); i >= 0)
    request.representative =
        parse_choice<Representative>("representative", fields[static_cast<std::size_t>(i)]);
  request.validate();
  return request;
}

}  // namespace

std::vector<SdrBatchRow> read_sdr_batch(const std::string& path, const SdrRequest& defaults) {
  const SettingRequest& given = defaults.setting;
  for (auto [value, name] : {std::pair{&given.snr_db, "snr_db"},
                             {&given.snr, "snr"},
                             {&given.pz, "pz"},
                             {&given.si_correlation, "si_correlation"},
                             {&defaults.alpha, "alpha"},
                             {&defaults.beta, "beta"},
                             {&defaults.delta, "delta"}})
    if (*value)
      throw conflicting_parameters(parameter_name(name) + " comes from the " +
                                   parameter_name("input") + " file, one value per row");
  std::ifstream in(path);
  if (!in) throw invalid_parameter("input", path, "a readable CSV file", "cannot be opened");
  std::string line;
  if (!std::getline(in, line))
    throw invalid_parameter("input", path, "a CSV file with a header", "has no header line");
  const std::vector<std::string> header = split_fields(line);
  for (const char* name : {"snr_db", "pz", "alpha", "beta", "delta"})
    if (column_of(header, name) < 0)
      throw invalid_parameter("input", path, "a CSV file with a header",
                              ": the header lacks column '" + std::string(name) +
                                  "' (need snr_db,pz,alpha,beta,delta[,px][,representative])");
  std::vector<SdrBatchRow> rows;
  for (long number = 2; std::getline(in, line); ++number) {
    if (split_fields(line).empty() || line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    try {
      rows.push_back({number, batch_row(header, split_fields(line), defaults)});
    } catch (const parameter_error& error) {
      // In a file the names are its columns, as the user typed them.
      throw parameter_error(path + ":" + std::to_string(number) + ": " + error.what());
    }
  }
  return rows;
}

}  // namespace modjscc::api
