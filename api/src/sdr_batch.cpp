#include "modjscc/api/sdr_batch.hpp"

#include <exception>
#include <fstream>

#include "modjscc/api/choices.hpp"
#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::api {
namespace {

constexpr std::size_t longest_line = 1 << 16;

// The column `name` of `header`, or -1.
long column_of(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<long>(i);
  return -1;
}

void require_columns(const std::vector<std::string>& header) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (!header[i].empty() && column_of(header, header[i]) != static_cast<long>(i))
      throw parameter_error("the header names column '" + header[i] + "' twice");
  for (const char* name : {"snr_db", "pz", "alpha", "beta", "delta"})
    if (column_of(header, name) < 0)
      throw parameter_error("the header lacks column '" + std::string(name) +
                            "' (need snr_db,pz,alpha,beta,delta[,px][,representative])");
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

// Options given on the command line that each row gives instead.
void refuse_row_options(const SdrRequest& defaults) {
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
}

// "path:line: " before a message (the names in a file are its columns, as the user typed them).
std::string where(const std::string& path, long line) {
  return path + ":" + std::to_string(line) + ": ";
}

// The rows of a batch read from `in`, whose messages call it `path`.
std::vector<SdrBatchRow> read_rows(std::istream& in, const std::string& path,
                                   const SdrRequest& defaults) {
  std::vector<std::string> header;
  std::vector<SdrBatchRow> rows;
  std::string line;
  for (long number = 1;; ++number) {
    try {
      if (!read_line(in, line, longest_line)) break;
      if (number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // a BOM
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      if (header.empty()) {
        header = csv_fields(line);
        require_columns(header);
      } else {
        rows.push_back({number, batch_row(header, csv_fields(line), defaults)});
      }
    } catch (const parameter_error& error) {
      throw parameter_error(where(path, number) + error.what());
    }
  }
  if (header.empty())
    throw invalid_parameter("input", path, "a CSV file with a header", "has no header line");
  if (rows.empty())
    throw invalid_parameter("input", path, "a CSV file with rows", "has a header but no rows");
  return rows;
}

}  // namespace

std::vector<SdrBatchRow> read_sdr_batch(const std::string& path, const SdrRequest& defaults) {
  refuse_row_options(defaults);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw invalid_parameter("input", path, "a readable CSV file", "cannot be opened");
  return read_rows(in, path, defaults);
}

std::vector<SdrBatchRow> read_sdr_batch(std::istream& in, const std::string& name,
                                        const SdrRequest& defaults) {
  refuse_row_options(defaults);
  return read_rows(in, name, defaults);
}

std::vector<SdrReport> run_sdr_batch(const std::string& path, const std::vector<SdrBatchRow>& rows,
                                     const std::function<void()>& progress) {
  std::vector<std::optional<SdrReport>> reports(rows.size());
  std::exception_ptr error;
  std::size_t failed_at = rows.size();
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t i = 0; i < rows.size(); ++i) {
    try {
      SdrRequest request = rows[i].request;
      request.parallel = false;  // the rows run in parallel instead
      reports[i] = run_sdr(request);
    } catch (...) {
#pragma omp critical(modjscc_sdr_batch_error)
      if (i < failed_at) {  // the first row's error, whatever the schedule
        failed_at = i;
        error = std::current_exception();
      }
    }
#pragma omp critical(modjscc_sdr_batch_progress)
    if (progress) progress();
  }
  if (error) {
    const std::string context = where(path, rows[failed_at].line);
    try {
      std::rethrow_exception(error);
    } catch (const outside_supported_range& e) {
      throw outside_supported_range(context + e.what());
    } catch (const parameter_error& e) {
      throw parameter_error(context + e.what());
    } catch (const std::exception& e) {
      throw std::runtime_error(context + e.what());
    }
  }
  std::vector<SdrReport> out;
  out.reserve(rows.size());
  for (auto& report : reports) out.push_back(std::move(*report));
  return out;
}

}  // namespace modjscc::api
