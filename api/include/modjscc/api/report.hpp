#pragma once
/// \file
/// How a job's report is rendered for the faces: an ordered JSON value, whose keys are the JSON
/// keys and CSV columns of the command line and the dict keys of Python.

#include <nlohmann/json.hpp>
#include <string>

namespace modjscc::api {

/// Keys in insertion order: the order the faces print them.
using Json = nlohmann::ordered_json;

/// Which fields a rendering carries: the command line's documented keys, or those plus the
/// diagnostics Python's dicts add (evaluation counts, messages, whole curves).
enum class Detail { standard, full };

}  // namespace modjscc::api

namespace modjscc::api {

/// The invariant every report keeps: no number in it is NaN or infinite. Throws
/// outside_supported_range naming the first field that is not (`job`, e.g. "sdr", says whose)
/// rather than letting it be printed as an answer.
void require_finite_report(const Json& report, const std::string& job);

}  // namespace modjscc::api
