#include "reports.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdint>

namespace modjscc::python {
namespace {

bool all_numbers(const api::Json& list) {
  for (const api::Json& item : list)
    if (!item.is_number()) return false;
  return !list.empty();
}

bool all_integers(const api::Json& list) {
  for (const api::Json& item : list)
    if (!item.is_number_integer()) return false;
  return true;
}

template <class T>
py::array_t<T> array_of(const std::vector<const api::Json*>& values,
                        const std::vector<py::ssize_t>& shape) {
  py::array_t<T> out(shape);
  T* data = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) data[i] = values[i]->get<T>();
  return out;
}

// The field `key` of every report, as one Python value.
py::object column(const std::vector<const api::Json*>& values,
                  const std::vector<py::ssize_t>& shape,
                  const std::set<std::string>& constant_keys);

py::dict object_columns(const std::vector<const api::Json*>& reports,
                        const std::vector<py::ssize_t>& shape,
                        const std::set<std::string>& constant_keys) {
  py::dict out;
  for (const auto& item : reports.front()->items()) {
    if (constant_keys.count(item.key())) {
      out[py::str(item.key())] = to_python(item.value());
      continue;
    }
    std::vector<const api::Json*> values;
    for (const api::Json* report : reports) values.push_back(&report->at(item.key()));
    out[py::str(item.key())] = column(values, shape, constant_keys);
  }
  return out;
}

py::object column(const std::vector<const api::Json*>& values,
                  const std::vector<py::ssize_t>& shape,
                  const std::set<std::string>& constant_keys) {
  const api::Json& first = *values.front();
  if (first.is_object()) return object_columns(values, shape, constant_keys);
  if (first.is_boolean()) return array_of<bool>(values, shape);
  if (first.is_number_integer()) return array_of<std::int64_t>(values, shape);
  if (first.is_number()) return array_of<double>(values, shape);
  py::list items;
  for (const api::Json* value : values) items.append(to_python(*value));
  py::object array = py::module_::import("numpy").attr("array")(
      items, py::arg("dtype") = first.is_string() ? py::object(py::str("str")) : py::none());
  return array.attr("reshape")(py::tuple(py::cast(shape)));
}

}  // namespace

py::object to_python(const api::Json& report) {
  if (report.is_object()) {
    py::dict out;
    for (const auto& item : report.items()) out[py::str(item.key())] = to_python(item.value());
    return out;
  }
  if (report.is_array()) {
    if (!all_numbers(report)) {
      py::list out;
      for (const api::Json& item : report) out.append(to_python(item));
      return out;
    }
    std::vector<const api::Json*> values;
    for (const api::Json& item : report) values.push_back(&item);
    const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(values.size())};
    if (all_integers(report)) return array_of<std::int64_t>(values, shape);
    return array_of<double>(values, shape);
  }
  if (report.is_null()) return py::none();
  if (report.is_boolean()) return py::bool_(report.get<bool>());
  if (report.is_number_unsigned()) return py::int_(report.get<std::uint64_t>());
  if (report.is_number_integer()) return py::int_(report.get<std::int64_t>());
  if (report.is_number()) return py::float_(report.get<double>());
  return py::str(report.get<std::string>());
}

py::object report_columns(const Broadcast& in, const std::vector<api::Json>& reports,
                          const std::set<std::string>& constant_keys) {
  if (in.is_scalar()) return to_python(reports.front());
  if (reports.empty()) return py::dict();
  std::vector<const api::Json*> pointers;
  for (const api::Json& report : reports) pointers.push_back(&report);
  return object_columns(pointers, in.shape(), constant_keys);
}

}  // namespace modjscc::python
