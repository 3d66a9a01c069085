// The module's exceptions, and the translation of the library's into them. Messages name the
// parameters as Python keywords.

#include <string>

#include "arguments.hpp"
#include "bindings.hpp"
#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::python {
namespace {

// New references kept for the life of the process.
PyObject* parameter_error_type = nullptr;
PyObject* invalid_parameter_type = nullptr;
PyObject* conflicting_parameters_type = nullptr;
PyObject* missing_parameter_type = nullptr;
PyObject* outside_supported_range_type = nullptr;
PyObject* no_steady_state_type = nullptr;

PyObject* new_exception(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("modjscc.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::reinterpret_borrow<py::object>(type);
  return type;
}

// An exception of `type` with the message and the names the error refers to.
void raise(PyObject* type, const parameter_error& error) {
  py::object exception = py::reinterpret_borrow<py::object>(type)(error.message(keyword_of));
  py::list names;
  for (const std::string& name : error.names()) names.append(keyword_of(name));
  exception.attr("names") = names;
  if (const auto* invalid = dynamic_cast<const invalid_parameter*>(&error)) {
    exception.attr("name") = keyword_of(invalid->name());
    exception.attr("value") = invalid->value();
    exception.attr("valid_range") = invalid->valid_range();
  }
  PyErr_SetObject(type, exception.ptr());
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const invalid_parameter& e) {
    raise(invalid_parameter_type, e);
  } catch (const conflicting_parameters& e) {
    raise(conflicting_parameters_type, e);
  } catch (const missing_parameter& e) {
    raise(missing_parameter_type, e);
  } catch (const parameter_error& e) {
    raise(parameter_error_type, e);
  } catch (const outside_supported_range& e) {
    PyErr_SetString(outside_supported_range_type, e.what());
  } catch (const no_steady_state& e) {
    PyErr_SetString(no_steady_state_type, e.what());
  }
}

}  // namespace

void init_exceptions(py::module_& m) {
  parameter_error_type = new_exception(
      m, "ParameterError",
      "Bad input naming one or more parameters (a ValueError); the attribute names lists them "
      "as keywords. The base of InvalidParameter, ConflictingParameters and MissingParameter.",
      PyExc_ValueError);
  invalid_parameter_type = new_exception(
      m, "InvalidParameter",
      "A parameter outside its valid range (a ParameterError, so a ValueError). The message "
      "names the parameter, its value and the valid range; the attributes name, value and "
      "valid_range hold them.",
      parameter_error_type);
  const py::tuple also_type_error =
      py::make_tuple(py::handle(parameter_error_type), py::handle(PyExc_TypeError));
  conflicting_parameters_type = new_exception(
      m, "ConflictingParameters",
      "Arguments that exclude each other, or one the call does not read (a ParameterError and a "
      "TypeError).",
      also_type_error.ptr());
  missing_parameter_type = new_exception(
      m, "MissingParameter", "A required argument not given (a ParameterError and a TypeError).",
      also_type_error.ptr());
  outside_supported_range_type = new_exception(
      m, "OutsideSupportedRange",
      "Valid input that the numerics cannot serve within their limits, e.g. a partition into "
      "more cells than the engine handles (a ValueError).",
      PyExc_ValueError);
  no_steady_state_type = new_exception(
      m, "NoSteadyState",
      "A control setup with no finite steady-state cost: SDR_inf <= lambda^2, the channel "
      "cannot keep the estimation error bounded (a ValueError).",
      PyExc_ValueError);
  py::register_exception_translator(translate);
}

}  // namespace modjscc::python
