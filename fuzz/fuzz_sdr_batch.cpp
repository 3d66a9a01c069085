// The CSV batch of `sdr --input` (read_sdr_batch, from a stream) and the readers under it:
// read_line, csv_fields and split_fields. The fuzz input is the file.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "modjscc/api/sdr_batch.hpp"
#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"

namespace {

using modjscc::parameter_error;
using modjscc::fuzz::throws;
namespace api = modjscc::api;

constexpr std::size_t npos = std::string::npos;

// The lines read_line must give: the text split at '\n', each without one '\r' before it; a
// last line without '\n' counts unless it is empty (once its '\r' is dropped).
std::vector<std::string> expected_lines(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    const bool terminated = end != npos;
    if (!terminated) end = text.size();
    std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (terminated || !line.empty()) lines.push_back(line);
    begin = end + 1;
  }
  return lines;
}

// read_line gives those lines in order, and refuses the first longer than `longest`.
void check_read_line(const std::string& text, std::size_t longest) {
  std::istringstream in(text);
  std::string line;
  for (const std::string& expected : expected_lines(text)) {
    if (expected.size() > longest) {
      FUZZ_CHECK(throws<parameter_error>([&] { api::read_line(in, line, longest); }));
      return;
    }
    bool read = false;
    FUZZ_CHECK(!throws<parameter_error>([&] { read = api::read_line(in, line, longest); }));
    FUZZ_CHECK(read && line == expected);
  }
  FUZZ_CHECK(!api::read_line(in, line, longest));
}

bool is_trimmed(const std::string& field) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  return field.empty() || (!blank(field.front()) && !blank(field.back()));
}

// The CSV line that quotes every field.
std::string quoted_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    line += i == 0 ? "\"" : ",\"";
    for (char c : fields[i]) line += c == '"' ? std::string("\"\"") : std::string(1, c);
    line += '"';
  }
  return line;
}

void check_fields(const std::string& line) {
  if (!line.empty()) {
    const char separator = line.front();
    const std::vector<std::string> parts = api::split_fields(line, separator);
    FUZZ_CHECK(parts.size() ==
               1 + static_cast<std::size_t>(std::count(line.begin(), line.end(), separator)));
    for (const std::string& part : parts) FUZZ_CHECK(is_trimmed(part));
  }
  std::vector<std::string> fields;
  if (throws<parameter_error>([&] { fields = api::csv_fields(line); })) {
    FUZZ_CHECK(line.find('"') != npos);  // only an unterminated quote is refused
    return;
  }
  FUZZ_CHECK(!fields.empty());
  for (const std::string& field : fields) FUZZ_CHECK(is_trimmed(field));
  // Without quotes a CSV line is a comma list, and quoting every field changes nothing.
  if (!line.empty() && line.find('"') == npos) FUZZ_CHECK(fields == api::split_fields(line));
  FUZZ_CHECK(api::csv_fields(quoted_line(fields)) == fields);
}

// The number of `row_fields` in the column `name` of `header`, as parse_number reads it.
std::optional<double> column(const std::vector<std::string>& header,
                             const std::vector<std::string>& row_fields, const char* name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return api::parse_number(name, row_fields.at(i));
  return std::nullopt;
}

// A batch read without error: validated rows in line order, each with its line's numbers.
void check_batch(const std::string& text) {
  std::istringstream in(text);
  std::vector<api::SdrBatchRow> rows;
  try {
    rows = api::read_sdr_batch(in, "fuzz.csv", api::SdrRequest{});
  } catch (const parameter_error&) {
    return;
  } catch (const modjscc::outside_supported_range&) {
    return;
  }
  FUZZ_CHECK(!rows.empty());
  const std::vector<std::string> lines = expected_lines(text);
  std::vector<std::string> header;
  long previous = 0;
  for (const api::SdrBatchRow& row : rows) {
    FUZZ_CHECK(row.line > previous && row.line <= static_cast<long>(lines.size()));
    for (long number = previous + 1; header.empty() && number < row.line; ++number) {
      std::string line = lines[number - 1];
      if (number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
      if (line.find_first_not_of(" \t\r") != npos) header = api::csv_fields(line);
    }
    FUZZ_CHECK(!header.empty());
    previous = row.line;
    row.request.validate();  // a row read is a valid request: a throw here is a finding
    const std::vector<std::string> fields = api::csv_fields(lines[row.line - 1]);
    const api::SdrRequest& request = row.request;
    FUZZ_CHECK(request.setting.snr_db == column(header, fields, "snr_db"));
    FUZZ_CHECK(request.setting.pz == column(header, fields, "pz"));
    FUZZ_CHECK(request.alpha == column(header, fields, "alpha"));
    FUZZ_CHECK(request.beta == column(header, fields, "beta"));
    FUZZ_CHECK(request.delta == column(header, fields, "delta"));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = modjscc::fuzz::text_of(data, size);
  check_read_line(text, 1 << 16);                           // the batch's limit
  check_read_line(text, text.empty() ? 0 : data[0] % 32u);  // and short ones, to reach it
  for (const std::string& line : expected_lines(text)) check_fields(line);
  check_batch(text);
  return 0;
}
