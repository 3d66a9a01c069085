#pragma once
// Reports of the request layer (ordered JSON) as Python values: dicts of floats, ints, bools and
// strs for one report; for the reports of a broadcast call, dicts of arrays of its shape.

#include <pybind11/pybind11.h>

#include <set>
#include <string>
#include <vector>

#include "broadcast.hpp"
#include "modjscc/api/report.hpp"

namespace modjscc::python {

/// One report as Python values: objects become dicts, lists of numbers ndarrays, null None.
py::object to_python(const api::Json& report);

/// The reports of every element of `in` (in C order): to_python() of the one report when the
/// input was scalar, else a dict (nested as the reports are) of arrays of the broadcast shape.
/// Keys in `constant_keys` (fields that do not depend on the element, such as the
/// representative) hold the first report's value instead of an array.
py::object report_columns(const Broadcast& in, const std::vector<api::Json>& reports,
                          const std::set<std::string>& constant_keys);

}  // namespace modjscc::python
