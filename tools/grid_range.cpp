#include "grid_range.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::cli {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

double rounded_to_12_digits(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return std::strtod(buffer, nullptr);
}

}  // namespace

std::vector<double> parse_grid(const std::string& flag, const std::string& text, double lowest,
                               double highest) {
  auto fail = [&](const std::string& why) -> std::invalid_argument {
    return std::invalid_argument(flag + " = '" + text + "' is not a valid grid: " + why +
                                 " (expected START:STOP:STEP with STEP > 0 and STOP >= START, "
                                 "or a comma list)");
  };
  auto number = [&](const std::string& part) {
    char* end = nullptr;
    const double value = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size())
      throw fail("'" + part + "' is not a number");
    if (!std::isfinite(value)) throw fail("'" + part + "' is not finite");
    if (value < lowest || value > highest)
      throw fail("'" + part + "' is outside [" + format_number(lowest) + ", " +
                 format_number(highest) + "]");
    return value;
  };
  if (text.find(':') != std::string::npos) {
    const auto parts = split(text, ':');
    if (parts.size() != 3) throw fail("a range has three fields");
    const double start = number(parts[0]), stop = number(parts[1]), step = number(parts[2]);
    if (!(step > 0)) throw fail("STEP must be > 0");
    if (stop < start) throw fail("STOP is below START");
    const double span = (stop - start) / step;
    if (span > 1e6) throw fail("more than a million values");
    // Inclusive of STOP up to rounding: 0:1:0.1 has 11 values.
    const long count = static_cast<long>(std::floor(span * (1 + 1e-12) + 1e-9)) + 1;
    std::vector<double> values;
    for (long i = 0; i < count; ++i)
      values.push_back(rounded_to_12_digits(start + static_cast<double>(i) * step));
    return values;
  }
  std::vector<double> values;
  for (const std::string& part : split(text, ',')) values.push_back(number(part));
  if (values.empty()) throw fail("no values");
  return values;
}

}  // namespace modjscc::cli
