#include "arguments.hpp"

#include <pybind11/stl.h>

#include <limits>
#include <vector>

#include "modjscc/api/text_input.hpp"

namespace modjscc::python {
namespace {

[[noreturn]] void wrong_type(const char* keyword, const char* wanted, const py::handle& value) {
  throw py::type_error(std::string(keyword) + " must be " + wanted + ", not " +
                       std::string(py::str(py::type::of(value).attr("__name__"))));
}

}  // namespace

std::string keyword_of(const std::string& field) {
  return field == "lambda" ? "lambda_" : field;
}

double real_argument(const char* keyword, const py::handle& value) {
  if (!PyFloat_Check(value.ptr()) && !PyLong_Check(value.ptr()) &&
      !py::isinstance(value, py::module_::import("numbers").attr("Real")))
    wrong_type(keyword, "a real number", value);
  if (PyLong_Check(value.ptr())) return integer_value(keyword, value);
  return py::cast<double>(value);
}

std::optional<double> optional_real(const char* keyword, const py::handle& value) {
  if (!given(value)) return std::nullopt;
  return real_argument(keyword, value);
}

long integer_argument(const char* keyword, const py::handle& value) {
  if (PyBool_Check(value.ptr()) ||
      !py::isinstance(value, py::module_::import("numbers").attr("Integral")))
    wrong_type(keyword, "an integer", value);
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(
      py::int_(py::reinterpret_borrow<py::object>(value)).ptr(), &overflow);
  if (overflow != 0)
    return overflow > 0 ? std::numeric_limits<long>::max() : std::numeric_limits<long>::min();
  if (v == -1 && PyErr_Occurred()) throw py::error_already_set();
  return static_cast<long>(v);
}

std::uint64_t seed_argument(const py::handle& value) {
  if (PyBool_Check(value.ptr()) ||
      !py::isinstance(value, py::module_::import("numbers").attr("Integral")))
    wrong_type("seed", "an integer", value);
  return api::parse_unsigned(
      "seed", std::string(py::str(py::int_(py::reinterpret_borrow<py::object>(value)))));
}

bool bool_argument(const char* keyword, const py::handle& value) {
  if (PyBool_Check(value.ptr())) return value.ptr() == Py_True;
  if (py::isinstance(value, py::module_::import("numpy").attr("bool_")))
    return py::cast<bool>(value);
  wrong_type(keyword, "True or False", value);
}

std::string text_argument(const char* keyword, const py::handle& value) {
  if (!py::isinstance<py::str>(value)) wrong_type(keyword, "a str", value);
  return py::cast<std::string>(value);
}

std::optional<simulate::FactorRange> optional_range(const char* field, const py::handle& value) {
  if (!given(value)) return std::nullopt;
  if (py::isinstance<py::str>(value)) return api::parse_factor_range(field, py::str(value));
  std::vector<double> pair;
  try {
    pair = py::cast<std::vector<double>>(value);
  } catch (const std::exception&) {  // a cast_error, or Python's own (len() of a 0-d array)
    wrong_type(field, "(low, high) or 'LOW,HIGH'", value);
  }
  if (pair.size() != 2) wrong_type(field, "(low, high) or 'LOW,HIGH'", value);
  return simulate::FactorRange{pair[0], pair[1]};
}

}  // namespace modjscc::python
