#include "modjscc/api/report.hpp"

#include <cmath>
#include <optional>
#include <utility>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::api {
namespace {

// The path ("modulo.cost", "cost_mean[3]") and value of the first non-finite number in `value`.
std::optional<std::pair<std::string, double>> first_non_finite(const Json& value,
                                                               const std::string& path) {
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    return std::pair{path, value.get<double>()};
  if (value.is_object()) {
    for (const auto& item : value.items())
      if (auto found =
              first_non_finite(item.value(), path.empty() ? item.key() : path + "." + item.key()))
        return found;
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      if (auto found = first_non_finite(value[i], path + "[" + std::to_string(i) + "]"))
        return found;
  }
  return std::nullopt;
}

}  // namespace

void require_finite_report(const Json& report, const std::string& job) {
  if (const auto found = first_non_finite(report, ""))
    throw outside_supported_range(job + ": " + found->first + " = " + format_number(found->second) +
                                  " is not finite at this setting: outside the supported range");
}

}  // namespace modjscc::api
