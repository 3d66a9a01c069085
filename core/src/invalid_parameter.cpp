#include "modjscc/core/invalid_parameter.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace modjscc {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

invalid_parameter::invalid_parameter(std::string name, double value, std::string valid_range)
    : std::invalid_argument(name + " = " + format_number(value) + " is outside the valid range " +
                            valid_range),
      name_(std::move(name)),
      value_(value),
      valid_range_(std::move(valid_range)) {}

double require_finite(const char* name, double value) {
  if (!std::isfinite(value)) throw invalid_parameter(name, value, "(-inf, inf), finite");
  return value;
}

double require_positive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0)) throw invalid_parameter(name, value, "(0, inf)");
  return value;
}

double require_non_negative(const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0)) throw invalid_parameter(name, value, "[0, inf)");
  return value;
}

double require_open_interval(const char* name, double value, double low, double high) {
  if (!(std::isfinite(value) && value > low && value < high))
    throw invalid_parameter(name, value,
                            "(" + format_number(low) + ", " + format_number(high) + ")");
  return value;
}

}  // namespace modjscc
