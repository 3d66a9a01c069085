#include "modjscc/api/text_input.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::api {
namespace {

// The text is scanned by hand, not with std::regex, whose matcher (libstdc++'s) recurses once per
// character: a field of 40000 digits in a CSV batch overflowed the stack.

// Where the run of decimal digits from `at` ends.
std::size_t digits_end(const std::string& text, std::size_t at) {
  while (at < text.size() && text[at] >= '0' && text[at] <= '9') ++at;
  return at;
}

// Past a '+' at `at`, or a '-' too when `minus` allows it.
std::size_t after_sign(const std::string& text, std::size_t at, bool minus) {
  return at < text.size() && (text[at] == '+' || (minus && text[at] == '-')) ? at + 1 : at;
}

// inf, infinity or nan, in any case.
bool is_special(const std::string& text, std::size_t at) {
  if (text.size() - at > 8) return false;
  std::string word;
  for (; at < text.size(); ++at)
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[at])));
  return word == "inf" || word == "infinity" || word == "nan";
}

// [+-] (DIGITS [. [DIGITS]] | . DIGITS) [(e|E) [+-] DIGITS], or [+-] inf|infinity|nan.
bool is_decimal(const std::string& text) {
  const std::size_t start = after_sign(text, 0, true);
  if (is_special(text, start)) return true;
  std::size_t at = digits_end(text, start);
  bool digits = at > start;
  if (at < text.size() && text[at] == '.') {
    const std::size_t fraction = at + 1;
    at = digits_end(text, fraction);
    digits = digits || at > fraction;
  }
  if (!digits) return false;
  if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
    const std::size_t exponent = after_sign(text, at + 1, true);
    at = digits_end(text, exponent);
    if (at == exponent) return false;
  }
  return at == text.size();
}

// [+] DIGITS, or [+-] DIGITS when `minus` allows it.
bool is_integer(const std::string& text, bool minus) {
  const std::size_t start = after_sign(text, 0, minus);
  return start < text.size() && digits_end(text, start) == text.size();
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r"), last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

double rounded_to_12_digits(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return std::strtod(buffer, nullptr);
}

// A number ("0.5") or a fraction of two numbers ("1/3"); NaN when it is neither.
double parse_factor(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos)
    return is_decimal(text) ? std::strtod(text.c_str(), nullptr) : NAN;
  const std::string top = text.substr(0, slash), bottom = text.substr(slash + 1);
  if (!is_decimal(top) || !is_decimal(bottom)) return NAN;
  return std::strtod(top.c_str(), nullptr) / std::strtod(bottom.c_str(), nullptr);
}

}  // namespace

std::vector<std::string> split_fields(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t at = line.find(separator); at != std::string::npos;
       at = line.find(separator, start)) {
    fields.push_back(trimmed(line.substr(start, at - start)));
    start = at + 1;
  }
  if (start < line.size() || !line.empty()) fields.push_back(trimmed(line.substr(start)));
  return fields;
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    const char c = i < line.size() ? line[i] : ',';
    if (quoted) {
      if (i == line.size()) throw parameter_error("a quoted field is not closed");
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == ',') {
      fields.push_back(trimmed(field));
      field.clear();
    } else if (c == '"' && trimmed(field).empty()) {
      field.clear();
      quoted = true;
    } else {
      field += c;
    }
  }
  return fields;
}

bool read_line(std::istream& in, std::string& line, std::size_t longest) {
  line.clear();
  for (int c; (c = in.get()) != std::char_traits<char>::eof();) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    }
    // At the limit only the '\r' of a "\r\n" may come.
    if (line.size() >= longest && !(line.size() == longest && c == '\r'))
      throw parameter_error("the line is longer than " + std::to_string(longest) +
                            " bytes (is this a CSV file?)");
    line += static_cast<char>(c);
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return !line.empty();
}

double parse_number(const std::string& field, const std::string& text) {
  if (!is_decimal(text))
    throw invalid_parameter(field, text, "a decimal number", "is not a decimal number");
  const double value = std::strtod(text.c_str(), nullptr);
  if (std::isinf(value) && text.find_first_of("iI") == std::string::npos)
    throw invalid_parameter(field, text, "a decimal number", "is beyond the largest double");
  return value;
}

long parse_integer(const std::string& field, const std::string& text, long low, long high) {
  const std::string range = "[" + std::to_string(low) + ", " + std::to_string(high) + "]";
  if (!is_integer(text, true))
    throw invalid_parameter(field, text, range, "is not an integer in " + range);
  errno = 0;
  const long long value = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE)
    throw invalid_parameter(field, text, range, "is outside the valid range " + range);
  if (value < low || value > high)
    throw invalid_parameter(field, static_cast<double>(value), range);
  return static_cast<long>(value);
}

std::uint64_t parse_unsigned(const std::string& field, const std::string& text) {
  const std::string range = "[0, 18446744073709551615]";
  const bool digits = is_integer(text, false);
  errno = 0;
  const unsigned long long value = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE)
    throw invalid_parameter(field, text, range, "is not an integer in " + range);
  return value;
}

namespace {

// The checks of a range, naming it as the user gave it (`shown`: its text or its numbers).
void check_factor_range(const std::string& field, const std::string& shown,
                        const simulate::FactorRange& range) {
  const std::string expected = "LOW,HIGH with 0 < LOW <= HIGH, each a number or a fraction";
  if (!std::isfinite(range.low) || !std::isfinite(range.high))
    throw invalid_parameter(field, shown, expected,
                            "is not LOW,HIGH with finite numbers, e.g. 1/3,3");
  if (!(range.low > 0))
    throw invalid_parameter(field, shown, expected,
                            "has LOW = " + format_number(range.low) + " outside (0, inf)");
  if (!(range.low <= range.high))
    throw invalid_parameter(field, shown, expected,
                            "is inverted (LOW " + format_number(range.low) + " > HIGH " +
                                format_number(range.high) + ")");
}

}  // namespace

Shard parse_shard(const std::string& field, const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw invalid_parameter(field, text, "K/N with 1 <= K <= N", "is not K/N");
  const long count = parse_integer(field, text.substr(slash + 1), 1, 100000);
  const long index = parse_integer(field, text.substr(0, slash), 1, 100000);
  if (index > count) throw invalid_parameter(field, text, "K/N with 1 <= K <= N", "has K > N");
  return {index, count};
}

simulate::FactorRange parse_factor_range(const std::string& field, const std::string& text) {
  const auto parts = split_fields(text);
  const simulate::FactorRange range =
      parts.size() == 2 ? simulate::FactorRange{parse_factor(parts[0]), parse_factor(parts[1])}
                        : simulate::FactorRange{NAN, NAN};
  check_factor_range(field, text, range);
  return range;
}

void require_factor_range(const std::string& field, const simulate::FactorRange& range) {
  check_factor_range(field, format_number(range.low) + "," + format_number(range.high), range);
}

std::vector<double> parse_grid(const std::string& field, const std::string& text, double lowest,
                               double highest) {
  const std::string expected = "START:STOP:STEP with STEP > 0 and STOP >= START, or a comma list";
  auto fail = [&](const std::string& why) {
    return invalid_parameter(field, text, expected,
                             "is not a valid grid: " + why + " (expected " + expected + ")");
  };
  auto number = [&](const std::string& part) {
    if (!is_decimal(part)) throw fail(quoted_text(part) + " is not a number");
    const double value = std::strtod(part.c_str(), nullptr);
    if (!std::isfinite(value)) throw fail(quoted_text(part) + " is not finite");
    if (value < lowest || value > highest)
      throw fail(quoted_text(part) + " is outside [" + format_number(lowest) + ", " +
                 format_number(highest) + "]");
    return value;
  };
  if (text.find(':') != std::string::npos) {
    const auto parts = split_fields(text, ':');
    if (parts.size() != 3) throw fail("a range has three fields");
    const double start = number(parts[0]), stop = number(parts[1]), step = number(parts[2]);
    if (!(step > 0)) throw fail("STEP must be > 0");
    if (stop < start) throw fail("STOP is below START");
    // Inclusive of STOP up to rounding: 0:1:0.1 has 11 values (0:1e6:1 has too many).
    const double count = std::floor((stop - start) / step * (1 + 1e-12) + 1e-9) + 1;
    if (!(count <= 1e6)) throw fail("more than a million values");
    std::vector<double> values;
    for (long i = 0; i < static_cast<long>(count); ++i)  // the slack may carry one past STOP
      values.push_back(std::min(rounded_to_12_digits(start + static_cast<double>(i) * step), stop));
    return values;
  }
  std::vector<double> values;
  for (const std::string& part : split_fields(text)) values.push_back(number(part));
  if (values.empty()) throw fail("no values");
  return values;
}

}  // namespace modjscc::api
