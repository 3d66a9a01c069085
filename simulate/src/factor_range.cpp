#include "modjscc/simulate/factor_range.hpp"

#include <cmath>
#include <stdexcept>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::simulate {
namespace {

// A number ("0.5") or a fraction of two numbers ("1/3"); NaN when it is neither.
double parse_factor(const std::string& text) {
  const std::size_t slash = text.find('/');
  try {
    std::size_t used = 0;
    if (slash == std::string::npos) {
      const double value = std::stod(text, &used);
      return used == text.size() ? value : NAN;
    }
    const std::string numerator = text.substr(0, slash), denominator = text.substr(slash + 1);
    const double top = std::stod(numerator, &used);
    if (used != numerator.size()) return NAN;
    const double bottom = std::stod(denominator, &used);
    return used == denominator.size() ? top / bottom : NAN;
  } catch (const std::exception&) {
    return NAN;
  }
}

void check(const std::string& prefix, double low, double high) {
  if (!std::isfinite(low) || !std::isfinite(high))
    throw std::invalid_argument(prefix + " is not LOW,HIGH with finite numbers, e.g. 1/3,3");
  if (!(low > 0))
    throw std::invalid_argument(prefix + ": LOW = " + format_number(low) +
                                " is outside the valid range (0, inf)");
  if (!(low <= high))
    throw std::invalid_argument(prefix + ": the range is inverted (LOW " + format_number(low) +
                                " > HIGH " + format_number(high) + ")");
}

}  // namespace

FactorRange parse_factor_range(const std::string& name, const std::string& text) {
  const std::size_t comma = text.find(',');
  const double low = comma == std::string::npos ? NAN : parse_factor(text.substr(0, comma));
  const double high = comma == std::string::npos ? NAN : parse_factor(text.substr(comma + 1));
  check(name + " = '" + text + "'", low, high);
  return {low, high};
}

void validate(const std::string& name, const FactorRange& range) {
  check(name + " = (" + format_number(range.low) + ", " + format_number(range.high) + ")",
        range.low, range.high);
}

}  // namespace modjscc::simulate
