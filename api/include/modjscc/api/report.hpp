#pragma once
/// \file
/// How a job's report is rendered for the faces: an ordered JSON value, whose keys are the JSON
/// keys and CSV columns of the command line and the dict keys of Python.

#include <nlohmann/json.hpp>

namespace modjscc::api {

/// Keys in insertion order: the order the faces print them.
using Json = nlohmann::ordered_json;

/// Which fields a rendering carries: the command line's documented keys, or those plus the
/// diagnostics Python's dicts add (evaluation counts, messages, whole curves).
enum class Detail { standard, full };

}  // namespace modjscc::api
