// The number, range and grid parsers of the command line: parse_number, parse_integer,
// parse_unsigned, parse_factor_range and parse_grid. The first byte of the input chooses the
// bounds (those the tool uses, and extremes); the rest is the text given to every parser, each
// checked against a reference written here from the documented grammar.

#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"

namespace {

using modjscc::parameter_error;
using modjscc::fuzz::throws;
namespace api = modjscc::api;

// data[0] % 5 picks the bounds: the seeds begin with '2', '3', '4', '0' or '1' for these in order
// (the first: the grids' bounds and --runs'; the second: the default SNR span and --horizon's).
struct Bounds {
  double lowest, highest;  // of a grid
  long low, high;          // of an integer
};
constexpr Bounds bounds[] = {{-300, 300, 2, 1L << 24},
                             {-10, 40, 1, 100000},
                             {1e-300, 1e300, LONG_MIN, LONG_MAX},
                             {0, 1, 0, 0},
                             {-1.7e308, 1.7e308, -1, 1}};

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// The documented grammar, through strtod: all of the text is one number written with digits,
// signs, '.', 'e' and 'E' only (no blanks, no hex, no "nan(...)"), or [+-] inf, infinity or nan.
bool is_decimal(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return false;
  if (text.find_first_not_of("0123456789+-.eE") == std::string::npos) return true;
  std::string word = text.substr(text[0] == '+' || text[0] == '-' ? 1 : 0);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word == "inf" || word == "infinity" || word == "nan";
}

bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

// strtod of all of `text`.
double whole_strtod(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  FUZZ_CHECK(end == text.c_str() + text.size());
  return value;
}

void check_number(const std::string& text) {
  double value = 0;
  const bool refused = throws<parameter_error>([&] { value = api::parse_number("x", text); });
  // Digits that overflow to inf are refused ("is beyond the largest double"); inf spelled out
  // is a value.
  const bool overflows = is_decimal(text) && std::isinf(whole_strtod(text)) &&
                         text.find_first_of("iI") == std::string::npos;
  FUZZ_CHECK(refused == (!is_decimal(text) || overflows));
  if (refused) return;
  FUZZ_CHECK(same(value, whole_strtod(text)));
  char shortest[40];
  std::snprintf(shortest, sizeof shortest, "%.17g", value);
  FUZZ_CHECK(same(std::strtod(shortest, nullptr), value));  // round-trips
}

// Whether `text` is [+] digits (or [+-] digits, `minus_allowed`) of a `value` in [low, high].
bool integer_in(const std::string& text, bool minus_allowed, __int128 low, __int128 high,
                __int128& value) {
  const bool minus = !text.empty() && text[0] == '-' && minus_allowed;
  std::size_t at = !text.empty() && (text[0] == '+' || minus) ? 1 : 0;
  if (at == text.size()) return false;
  value = 0;
  for (; at < text.size(); ++at) {
    if (!is_digit(text[at])) return false;
    value = value * 10 + (text[at] - '0');
    if (value > (__int128(1) << 65)) return false;  // beyond any bound
  }
  if (minus) value = -value;
  return value >= low && value <= high;
}

void check_integers(const std::string& text, const Bounds& b) {
  __int128 expected = 0;
  long value = 0;
  bool valid = integer_in(text, true, b.low, b.high, expected);
  FUZZ_CHECK(valid == !throws<parameter_error>(
                          [&] { value = api::parse_integer("x", text, b.low, b.high); }));
  if (valid) FUZZ_CHECK(value == expected);
  std::uint64_t seed = 0;
  valid = integer_in(text, false, 0, UINT64_MAX, expected);
  FUZZ_CHECK(valid == !throws<parameter_error>([&] { seed = api::parse_unsigned("x", text); }));
  if (valid) FUZZ_CHECK(seed == expected);
}

// A factor: a number, or a number over a number, as the range reads it (NaN if neither).
double factor(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return is_decimal(text) ? whole_strtod(text) : NAN;
  const std::string top = text.substr(0, slash), bottom = text.substr(slash + 1);
  return is_decimal(top) && is_decimal(bottom) ? whole_strtod(top) / whole_strtod(bottom) : NAN;
}

void check_factor_range(const std::string& text) {
  const std::vector<std::string> parts = api::split_fields(text);
  const double low = parts.size() == 2 ? factor(parts[0]) : NAN;
  const double high = parts.size() == 2 ? factor(parts[1]) : NAN;
  const bool valid = std::isfinite(low) && std::isfinite(high) && low > 0 && low <= high;
  modjscc::simulate::FactorRange range{};
  FUZZ_CHECK(valid ==
             !throws<parameter_error>([&] { range = api::parse_factor_range("x", text); }));
  if (valid) FUZZ_CHECK(range.low == low && range.high == high);
}

bool in_bounds(double value, const Bounds& b) {
  return std::isfinite(value) && value >= b.lowest && value <= b.highest;
}

// START:STOP:STEP: from START to STOP by STEP, each value within rounding of START + i STEP.
void check_range(const std::string& text, const Bounds& b, const std::vector<double>& values) {
  const std::vector<std::string> parts = api::split_fields(text, ':');
  FUZZ_CHECK(parts.size() == 3);
  const double start = whole_strtod(parts[0]), stop = whole_strtod(parts[1]),
               step = whole_strtod(parts[2]);
  FUZZ_CHECK(in_bounds(start, b) && in_bounds(stop, b) && step > 0 && start <= stop);
  // Beyond rounding, the last value may move by the slack that makes STOP inclusive.
  const double slack = (1e-12 * (stop - start) / step + 2e-9) * step;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double exact = start + static_cast<double>(i) * step;
    FUZZ_CHECK(std::fabs(values[i] - exact) <= 1e-11 * std::fabs(exact) + slack);
    FUZZ_CHECK(i == 0 || values[i] >= values[i - 1]);
  }
  FUZZ_CHECK(values.back() + step * (1 + 1e-9) >= stop);  // it reaches STOP
}

void check_grid(const std::string& text, const Bounds& b) {
  std::vector<double> values;
  if (throws<parameter_error>([&] { values = api::parse_grid("x", text, b.lowest, b.highest); })) {
    if (text.find(':') != std::string::npos) return;
    // A comma list is refused only for a value that is not a number within the bounds.
    bool any_bad = false;
    for (const std::string& part : api::split_fields(text))
      any_bad = any_bad || !is_decimal(part) || !in_bounds(whole_strtod(part), b);
    FUZZ_CHECK(any_bad || text.empty());
    return;
  }
  FUZZ_CHECK(!values.empty() && values.size() <= 1000000);
  for (double value : values) FUZZ_CHECK(in_bounds(value, b));
  if (text.find(':') != std::string::npos) return check_range(text, b, values);
  const std::vector<std::string> parts = api::split_fields(text);
  FUZZ_CHECK(values.size() == parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i)
    FUZZ_CHECK(is_decimal(parts[i]) && values[i] == whole_strtod(parts[i]));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Bounds& b = bounds[data[0] % (sizeof bounds / sizeof bounds[0])];
  const std::string text = modjscc::fuzz::text_of(data + 1, size - 1);
  check_number(text);
  check_integers(text, b);
  check_factor_range(text);
  check_grid(text, b);
  return 0;
}
