#include "sdr_command.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/power.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "provenance.hpp"
#include "setting_flags.hpp"

namespace modjscc::cli {

Record sdr_record(const SdrPoint& point, double relative_tolerance) {
  ModuloEncoder encoder = point.encoder;
  double power = quadrature::encoder_power(encoder);
  if (point.normalize) {
    encoder = quadrature::scaled_to_unit_power(encoder);
    power = quadrature::encoder_power(encoder);
  }
  quadrature::SdrOptions options;
  options.relative_tolerance = relative_tolerance;
  const auto result = quadrature::sdr_modulo(encoder, point.setting, options);
  const Setting& s = point.setting;
  return {{"snr_db", to_db(s.snr())},
          {"px", s.px()},
          {"pz", s.pz()},
          {"representative", to_string(encoder.representative())},
          {"alpha", encoder.alpha()},
          {"beta", encoder.beta()},
          {"delta", encoder.delta()},
          {"power", power},
          {"admissible", power <= 1.0},
          {"sdr", result.sdr},
          {"sdr_db", to_db(result.sdr)},
          {"distortion", result.distortion * s.px()},
          {"error_estimate", result.error_estimate},
          {"sdr_linear", sdr_linear(s)},
          {"sdr_two_sided", sdr_two_sided(s)},
          {"sdr_no_si", sdr_no_si(s)}};
}

namespace {

struct SdrFlags {
  SettingFlags setting;
  double alpha = NAN, beta = NAN, delta = NAN, tolerance = 1e-9;
  std::string representative = "lattice", input, out;
  bool normalize = false, json = false;
};

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r"), last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double parse_number(const std::string& text, const std::string& column) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw std::invalid_argument("column '" + column + "' value '" + text + "' is not a number");
  return value;
}

// Reads and validates every row before any work starts, so a bad row costs nothing.
std::vector<SdrPoint> read_points(const std::string& path, bool normalize) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--input = '" + path + "' cannot be opened");
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(path + ":1: missing header line");
  const auto header = split_csv(line);
  auto column = [&](const std::string& name, bool required) -> long {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<long>(i);
    if (required)
      throw std::invalid_argument(path + ":1: header lacks column '" + name +
                                  "' (need snr_db,px,pz,alpha,beta,delta[,representative])");
    return -1;
  };
  const long snr_db = column("snr_db", true), px = column("px", true), pz = column("pz", true),
             alpha = column("alpha", true), beta = column("beta", true),
             delta = column("delta", true), representative = column("representative", false);
  std::vector<SdrPoint> points;
  for (long number = 2; std::getline(in, line); ++number) {
    if (trim(line).empty()) continue;
    try {
      const auto fields = split_csv(line);
      if (fields.size() != header.size())
        throw std::invalid_argument("has " + std::to_string(fields.size()) +
                                    " fields, header has " + std::to_string(header.size()));
      auto value = [&](long i) { return parse_number(fields[i], header[i]); };
      const Representative rep = representative < 0 ? Representative::lattice
                                                    : parse_representative(fields[representative]);
      points.push_back({Setting::from_snr_db(value(px), value(pz), value(snr_db)),
                        ModuloEncoder(value(alpha), value(beta), value(delta), rep), normalize});
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(path + ":" + std::to_string(number) + ": " + error.what());
    }
  }
  return points;
}

void print_summary(const Record& r, bool si_from_correlation) {
  auto get = [&](const char* key) -> const auto& {
    for (const auto& field : r)
      if (field.first == key) return field.second;
    throw std::logic_error(key);
  };
  auto num = [&](const char* key) { return std::get<double>(get(key)); };
  std::ostringstream out;
  out.precision(10);
  out << "modjscc sdr: modulo encoder with the MMSE decoder E[X|B,Y]\n"
      << "  setting         SNR = " << num("snr_db") << " dB, P_X = " << num("px")
      << ", P_Z = " << num("pz") << (si_from_correlation ? " (from --si-correlation)" : "")
      << ", P_X/P_Z = " << to_db(num("px") / num("pz")) << " dB\n"
      << "  encoder         " << std::get<std::string>(get("representative"))
      << " representative, alpha = " << num("alpha") << ", beta = " << num("beta")
      << ", Delta = " << num("delta") << "\n"
      << "  power E[A^2]    " << num("power")
      << (std::get<bool>(get("admissible")) ? "  (admissible)"
                                            : "  (NOT admissible: > 1; see --normalize)")
      << "\n"
      << "  SDR             " << num("sdr") << "  (" << num("sdr_db")
      << " dB), error <= " << num("error_estimate") << "\n"
      << "  distortion      " << num("distortion") << "\n"
      << "  linear scheme   " << num("sdr_linear") << "  (" << to_db(num("sdr_linear")) << " dB)\n"
      << "  two-sided bound " << num("sdr_two_sided") << "  (" << to_db(num("sdr_two_sided"))
      << " dB)\n"
      << "  no SI           " << num("sdr_no_si") << "  (" << to_db(num("sdr_no_si")) << " dB)\n";
  std::cout << out.str();
}

void run_sdr(const SdrFlags& flags) {
  if (!flags.input.empty()) {
    const auto points = read_points(flags.input, flags.normalize);
    std::string text;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Record record = sdr_record(points[i], flags.tolerance);
      if (i == 0) text += csv_header(record) + "\n";
      text += csv_row(record) + "\n";
    }
    if (flags.out.empty())
      std::cout << text;
    else
      write_file_atomically(flags.out, "# " + provenance_line() + "\n" + text);
    return;
  }
  Record record;
  try {
    const Setting setting = flags.setting.setting();
    const ModuloEncoder encoder(flags.alpha, flags.beta, flags.delta,
                                parse_representative(flags.representative));
    record = sdr_record({setting, encoder, flags.normalize}, flags.tolerance);
  } catch (const invalid_parameter& error) {
    rethrow_as_flag(error);
  }
  if (flags.json) {
    const std::string text = to_json(record) + "\n";
    if (flags.out.empty())
      std::cout << text;
    else
      write_file_atomically(flags.out, text);
  } else {
    print_summary(record, flags.setting.si_from_correlation());
  }
}

}  // namespace

void add_sdr_command(CLI::App& app) {
  auto flags = std::make_shared<SdrFlags>();
  CLI::App* sdr = app.add_subcommand(
      "sdr",
      "SDR of a modulo encoder f(x) = alpha*(x - [x]_Delta) + beta*[x]_Delta applied to "
      "X/sqrt(P_X), with the exact MMSE decoder E[X|B,Y]");
  add_setting_options(*sdr, flags->setting);
  auto* alpha = sdr->add_option("--alpha", flags->alpha, "coefficient of the cell representative");
  auto* beta = sdr->add_option("--beta", flags->beta, "coefficient of the modulo residual");
  auto* delta =
      sdr->add_option("--delta", flags->delta, "cell width Delta > 0 (normalized source)");
  add_representative_option(*sdr, flags->representative);
  sdr->add_flag("--normalize", flags->normalize, "rescale (alpha, beta) to unit power E[A^2] = 1");
  sdr->add_flag("--json", flags->json, "print one JSON object instead of the summary");
  sdr->add_option("--relative-tolerance", flags->tolerance,
                  "requested relative accuracy of the SDR")
      ->capture_default_str();
  auto* input = sdr->add_option("--input", flags->input,
                                "CSV of points (header snr_db,px,pz,alpha,beta,delta"
                                "[,representative]); writes one CSV row per point");
  sdr->add_option("--out", flags->out, "write the result to FILE (atomically) instead of stdout");
  const SettingFlags& setting = flags->setting;
  for (auto* option : {setting.snr_db_option, setting.snr_option, setting.pz_option,
                       setting.si_correlation_option, alpha, beta, delta})
    option->excludes(input);
  sdr->callback([flags, alpha, beta, delta, input] {
    if (input->count() == 0) {
      flags->setting.require_given();
      for (auto* option : {alpha, beta, delta})
        if (option->count() == 0) throw CLI::RequiredError(option->get_name());
    }
    run_sdr(*flags);
  });
}

}  // namespace modjscc::cli
