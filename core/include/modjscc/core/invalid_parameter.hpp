#pragma once
/// \file
/// The one error type for bad input, and the checks that raise it.

#include <stdexcept>
#include <string>

namespace modjscc {

/// Thrown when a parameter is outside its valid range. The message names the parameter,
/// its value and the valid range, e.g. "delta = -1 is outside the valid range (0, inf)".
class invalid_parameter : public std::invalid_argument {
 public:
  /// `valid_range` as text, e.g. "(0, inf)".
  invalid_parameter(std::string name, double value, std::string valid_range);
  const std::string& name() const noexcept { return name_; }  ///< the parameter, e.g. "delta"
  double value() const noexcept { return value_; }            ///< the value refused
  /// The valid range as text.
  const std::string& valid_range() const noexcept { return valid_range_; }

 private:
  std::string name_;
  double value_;
  std::string valid_range_;
};

/// Thrown when the input is valid but the numerics cannot serve it within their limits
/// (e.g. a partition into more cells than the engine handles).
class outside_supported_range : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

/// Formats a double the way every message of the library does (shortest round-trip form).
std::string format_number(double value);

/// Throws invalid_parameter unless `value` is finite.
double require_finite(const char* name, double value);
/// Throws invalid_parameter unless `value` is finite and > 0.
double require_positive(const char* name, double value);
/// Throws invalid_parameter unless `value` is finite and >= 0.
double require_non_negative(const char* name, double value);
/// Throws invalid_parameter unless `low < value < high` (open interval) and finite.
double require_open_interval(const char* name, double value, double low, double high);

}  // namespace modjscc
