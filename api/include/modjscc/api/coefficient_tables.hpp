#pragma once
/// \file
/// The coefficient tables a request reads: the shipped ones (loaded once per process) or a file
/// written by `modjscc table`.

#include <memory>
#include <optional>
#include <string>

#include "modjscc/optimize/coefficient_table.hpp"

namespace modjscc::api {

/// The table at `path`, or the shipped table of `representative` when no path is given (loaded
/// on first use, thread-safe).
std::shared_ptr<const optimize::CoefficientTable> coefficient_table(
    Representative representative, const std::optional<std::string>& path = std::nullopt);

}  // namespace modjscc::api
