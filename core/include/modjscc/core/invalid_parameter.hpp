#pragma once
/// \file
/// The errors for bad input, and the checks that raise them.
///
/// Every error about a parameter keeps its message as a pattern in which each parameter's name
/// is marked, so that each face spells the names its own way: the library's names are the
/// request fields ("snr_db"), the command line spells them as flags ("--snr-db"), Python as
/// keywords ("snr_db", "lambda_"). what() uses the library's names.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace modjscc {

/// How a face spells a parameter's name.
using ParameterSpelling = std::function<std::string(const std::string& name)>;

/// `name` marked for a parameter_error pattern.
std::string parameter_name(const std::string& name);

/// User text made safe for a one-line message: control characters written as escapes.
std::string quoted_text(const std::string& text);

/// Bad input about one or more named parameters (the base of the three kinds below).
class parameter_error : public std::invalid_argument {
 public:
  /// `pattern` is the message with each parameter written as parameter_name(name).
  explicit parameter_error(std::string pattern);
  /// The message with every parameter spelled by `spelling`.
  std::string message(const ParameterSpelling& spelling) const;
  /// The parameters the message names, in order of appearance.
  std::vector<std::string> names() const;
  /// The message with the library's names.
  const char* what() const noexcept override { return plain_.c_str(); }
  /// Puts `prefix` (e.g. "points.csv:3: ") before the message; for a rethrow that keeps the
  /// error's kind.
  void add_context(const std::string& prefix);

 private:
  std::string pattern_, plain_;
};

/// A parameter outside its valid range, or a text that is not one of its choices. The message
/// names the parameter, its value and the valid range, e.g. "delta = -1 is outside the valid
/// range (0, inf)".
class invalid_parameter : public parameter_error {
 public:
  /// `valid_range` as text, e.g. "(0, inf)".
  invalid_parameter(std::string name, double value, std::string valid_range);
  /// A text value outside `valid_range` (shown quoted), e.g. a word not among the choices.
  invalid_parameter(std::string name, const std::string& text, std::string valid_range,
                    const std::string& reason);
  /// "name = 'text' is not one of: a, b, c".
  static invalid_parameter not_one_of(const std::string& name, const std::string& text,
                                      const std::vector<std::string>& choices);

  const std::string& name() const noexcept { return name_; }  ///< the parameter, e.g. "delta"
  /// The value refused (NaN when it was a text).
  double value() const noexcept { return value_; }
  /// The value as the user gave it: a number in shortest form, or the text.
  const std::string& value_text() const noexcept { return value_text_; }
  /// The valid range as text.
  const std::string& valid_range() const noexcept { return valid_range_; }

 private:
  std::string name_;
  double value_;
  std::string value_text_, valid_range_;
};

/// Two or more parameters that exclude each other, or a combination that does not fit (e.g.
/// coefficients for a scheme that uses none).
class conflicting_parameters : public parameter_error {
 public:
  using parameter_error::parameter_error;
};

/// A required parameter that was not given.
class missing_parameter : public parameter_error {
 public:
  using parameter_error::parameter_error;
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
double require_finite(const std::string& name, double value);
/// Throws invalid_parameter unless `value` is finite and > 0.
double require_positive(const std::string& name, double value);
/// Throws invalid_parameter unless `value` is finite and >= 0.
double require_non_negative(const std::string& name, double value);
/// Throws invalid_parameter unless `low < value < high` (open interval) and finite.
double require_open_interval(const std::string& name, double value, double low, double high);
/// Throws invalid_parameter unless `low <= value <= high` and finite.
double require_closed_interval(const std::string& name, double value, double low, double high);
/// Throws invalid_parameter unless `low <= value <= high` (closed interval).
long require_in_range(const std::string& name, long value, long low, long high);

}  // namespace modjscc
