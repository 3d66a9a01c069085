#pragma once
// Numpy broadcasting of real-valued arguments for the Python module, with the per-element work
// in a C++ loop that runs without the GIL.
//
// Each argument is a Python number or any array-like of bool, integer or floating type; they
// broadcast against each other by numpy's rules. The loop visits the broadcast elements in C
// order and hands the body the values of all arguments at that element; results go to
// C-contiguous output arrays of the broadcast shape, or to Python scalars when every argument
// was a scalar (0-d).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::python {

namespace py = pybind11;

/// A Python int as a double; InvalidParameter naming `name` (a ValueError, not OverflowError)
/// for one beyond the doubles' range.
inline double integer_value(const std::string& name, py::handle value) {
  const double out = PyLong_AsDouble(value.ptr());
  if (out == -1.0 && PyErr_Occurred()) {
    if (!PyErr_ExceptionMatches(PyExc_OverflowError)) throw py::error_already_set();
    PyErr_Clear();
    const std::string digits = py::str(value);
    throw invalid_parameter(name, digits.substr(0, 12) + "...",
                            "a real number within the doubles' range",
                            "(an int of " + std::to_string(digits.size()) +
                                " characters) is beyond the doubles' range");
  }
  return out;
}

class Broadcast {
 public:
  /// Adds argument `name`. Throws TypeError (naming it) unless it is real-valued.
  Broadcast& add(const char* name, py::handle value) {
    Input input;
    input.name = name;
    if (PyFloat_Check(value.ptr())) {
      input.value = PyFloat_AS_DOUBLE(value.ptr());
    } else if (PyLong_Check(value.ptr())) {
      input.value = integer_value(name, value);
    } else {
      py::array array = py::array::ensure(value);
      if (!array) {
        PyErr_Clear();
        throw_not_real(name, value);
      }
      const char kind = array.dtype().kind();
      if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f') throw_not_real(name, value);
      input.array = py::array_t<double, py::array::forcecast>::ensure(array);
      if (!input.array) throw py::error_already_set();
      for (py::ssize_t d = 0; d < input.array.ndim(); ++d) {
        input.shape.push_back(input.array.shape(d));
        input.strides.push_back(input.array.strides(d));
      }
      input.data = reinterpret_cast<const char*>(input.array.data());
      input.is_array = true;
    }
    inputs_.push_back(std::move(input));
    finished_ = false;
    return *this;
  }

  /// Computes the broadcast shape. Throws ValueError naming the arguments whose shapes clash.
  void finish() {
    std::size_t ndim = 0;
    for (const Input& input : inputs_) ndim = std::max(ndim, input.shape.size());
    shape_.assign(ndim, 1);
    std::vector<const Input*> owner(ndim, nullptr);
    for (const Input& input : inputs_) {
      const std::size_t shift = ndim - input.shape.size();
      for (std::size_t d = 0; d < input.shape.size(); ++d) {
        const py::ssize_t extent = input.shape[d];
        if (extent == 1) continue;
        if (shape_[shift + d] == 1) {
          shape_[shift + d] = extent;
          owner[shift + d] = &input;
        } else if (shape_[shift + d] != extent) {
          throw py::value_error("shape mismatch: " + owner[shift + d]->name + " has shape " +
                                shape_text(owner[shift + d]->shape) + " and " + input.name +
                                " has shape " + shape_text(input.shape) +
                                ", which cannot be broadcast together");
        }
      }
    }
    size_ = 1;
    for (py::ssize_t extent : shape_) size_ *= static_cast<std::size_t>(extent);
    // Strides over the broadcast shape: zero along dimensions an argument does not span.
    for (Input& input : inputs_) {
      input.full_strides.assign(ndim, 0);
      const std::size_t shift = ndim - input.shape.size();
      for (std::size_t d = 0; d < input.shape.size(); ++d)
        if (input.shape[d] != 1) input.full_strides[shift + d] = input.strides[d];
    }
    finished_ = true;
  }

  /// The name of argument j.
  const std::string& name(std::size_t j) const { return inputs_[j].name; }

  /// True when every argument was a scalar (results are then Python scalars).
  bool is_scalar() const { return shape_.empty(); }
  std::size_t size() const { return size_; }
  const std::vector<py::ssize_t>& shape() const { return shape_; }

  /// Calls body(i, values) for every element i (C order) of the broadcast shape, values[j]
  /// being argument j's value there; N is the number of arguments. Releases the GIL for the
  /// loop, and takes it back every `check_every` elements to let Ctrl-C (KeyboardInterrupt)
  /// through. Exceptions from `body` propagate (the loop stops at the first).
  template <std::size_t N, class Body>
  void for_each(Body&& body, std::size_t check_every) const {
    if (!finished_ || inputs_.size() != N)
      throw std::logic_error("Broadcast::for_each: not finished, or not " + std::to_string(N) +
                             " arguments");
    if (size_ == 0) return;
    const std::size_t ndim = shape_.size();
    std::array<const char*, N> origin{}, row{};
    std::array<py::ssize_t, N> step{};
    std::array<double, N> values{};
    for (std::size_t j = 0; j < N; ++j) {
      origin[j] =
          inputs_[j].is_array ? inputs_[j].data : reinterpret_cast<const char*>(&inputs_[j].value);
      step[j] = ndim > 0 ? inputs_[j].full_strides[ndim - 1] : 0;
    }
    row = origin;
    std::vector<py::ssize_t> index(ndim, 0);
    const py::ssize_t inner = ndim == 0 ? 1 : shape_[ndim - 1];
    std::size_t next_check = check_every;

    py::gil_scoped_release release;
    for (std::size_t i = 0;;) {
      // The last dimension: each argument's pointer moves by its stride (0 if broadcast).
      std::array<const char*, N> at = row;
      for (py::ssize_t k = 0; k < inner; ++k, ++i) {
        for (std::size_t j = 0; j < N; ++j) {
          std::memcpy(&values[j], at[j], sizeof(double));
          at[j] += step[j];
        }
        try {
          body(i, static_cast<const double*>(values.data()));
        } catch (invalid_parameter& error) {  // a value: say which element holds it
          if (ndim > 0) error.add_context("at index " + index_text(i) + ": ");
          throw;
        }
        if (i + 1 == next_check) {
          next_check += check_every;
          py::gil_scoped_acquire acquire;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        }
      }
      // Advance the outer index (all dimensions but the last).
      std::size_t d = ndim > 0 ? ndim - 1 : 0;
      for (; d > 0; --d) {
        if (++index[d - 1] < shape_[d - 1]) break;
        index[d - 1] = 0;
      }
      if (d == 0) return;
      for (std::size_t j = 0; j < N; ++j) {
        const char* p = origin[j];
        for (std::size_t e = 0; e + 1 < ndim; ++e) p += index[e] * inputs_[j].full_strides[e];
        row[j] = p;
      }
    }
  }

  /// True when argument j holds one value (a scalar or an array of one element); value(j) is it.
  bool single(std::size_t j) const {
    if (!inputs_[j].is_array) return true;
    return inputs_[j].array.size() == 1;
  }
  double value(std::size_t j) const {
    if (!inputs_[j].is_array) return inputs_[j].value;
    double v;
    std::memcpy(&v, inputs_[j].data, sizeof v);
    return v;
  }

  /// A new output array of the broadcast shape.
  template <class T>
  py::array_t<T> output() const {
    return py::array_t<T>(shape_);
  }

 private:
  struct Input {
    std::string name;
    py::array_t<double, py::array::forcecast> array;  // empty for a Python float or int
    double value = 0;                                 // the Python float or int
    bool is_array = false;
    std::vector<py::ssize_t> shape, strides, full_strides;
    const char* data = nullptr;  // the array's first element
  };

  [[noreturn]] static void throw_not_real(const char* name, py::handle value) {
    throw py::type_error(std::string(name) +
                         " must be a real number or an array-like of real numbers, not " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  }

  // The multi-index of element i (C order) of the broadcast shape, e.g. "(1, 2)".
  std::string index_text(std::size_t i) const {
    std::vector<py::ssize_t> index(shape_.size());
    for (std::size_t d = shape_.size(); d-- > 0;) {
      index[d] = static_cast<py::ssize_t>(i % static_cast<std::size_t>(shape_[d]));
      i /= static_cast<std::size_t>(shape_[d]);
    }
    return shape_text(index);
  }

  static std::string shape_text(const std::vector<py::ssize_t>& shape) {
    std::string text = "(";
    for (std::size_t d = 0; d < shape.size(); ++d) {
      if (d > 0) text += ", ";
      text += std::to_string(shape[d]);
    }
    if (shape.size() == 1) text += ",";
    return text + ")";
  }

  std::vector<Input> inputs_;
  std::vector<py::ssize_t> shape_;
  std::size_t size_ = 1;
  bool finished_ = false;
};

/// Named result columns of one broadcast call: doubles, integers, booleans and strings, each
/// an array of the broadcast shape (or a Python scalar for scalar input). Register every
/// column (under the GIL) before the loop; the loop writes through the raw pointers.
class Columns {
 public:
  explicit Columns(const Broadcast& broadcast) : broadcast_(broadcast) {}

  double* doubles(const char* name) { return add<double>(name); }
  std::int64_t* ints(const char* name) { return add<std::int64_t>(name); }
  bool* bools(const char* name) { return add<bool>(name); }
  /// A column that is the same object whatever the shape (e.g. the representative's name).
  void constant(const char* name, py::object value) {
    auto column = std::make_unique<Column>();
    column->name = name;
    column->constant = std::move(value);
    columns_.push_back(std::move(column));
  }
  std::vector<std::string>* strings(const char* name) {
    auto column = std::make_unique<Column>();
    column->name = name;
    column->strings = std::make_unique<std::vector<std::string>>(broadcast_.size());
    std::vector<std::string>* out = column->strings.get();
    columns_.push_back(std::move(column));
    return out;
  }

  /// The column `name` as a float/int/bool/str or an array.
  py::object get(const std::string& name) const {
    for (const auto& column : columns_)
      if (column->name == name) return value(*column);
    throw std::logic_error("no column " + name);
  }

  /// {name: value} in registration order.
  py::dict dict() const {
    py::dict out;
    for (const auto& column : columns_) out[py::str(column->name)] = value(*column);
    return out;
  }

 private:
  struct Column {
    std::string name;
    py::array array;
    py::object constant;
    std::unique_ptr<std::vector<std::string>> strings;
  };

  template <class T>
  T* add(const char* name) {
    auto column = std::make_unique<Column>();
    column->name = name;
    py::array_t<T> array = broadcast_.output<T>();
    T* data = array.mutable_data();
    column->array = std::move(array);
    columns_.push_back(std::move(column));
    return data;
  }

  py::object value(const Column& column) const {
    if (column.constant) return column.constant;
    if (column.strings) {
      if (broadcast_.is_scalar()) return py::str((*column.strings)[0]);
      py::list items;
      for (const std::string& s : *column.strings) items.append(py::str(s));
      py::module_ numpy = py::module_::import("numpy");
      py::object array = numpy.attr("array")(items, py::arg("dtype") = "str");
      return array.attr("reshape")(py::tuple(py::cast(broadcast_.shape())));
    }
    if (broadcast_.is_scalar()) return column.array.attr("item")();
    return column.array;
  }

  const Broadcast& broadcast_;
  std::vector<std::unique_ptr<Column>> columns_;
};

/// The result array `array`, or its one element as a Python scalar when the input was scalar.
template <class T>
py::object result(const Broadcast& broadcast, const py::array_t<T>& array) {
  if (broadcast.is_scalar()) return py::cast(*array.data());
  return array;
}

/// A named argument of a broadcast call: (name, value), the name for error messages.
using Argument = std::pair<const char*, py::handle>;

/// The broadcast of `args`, added in order and finished.
template <std::size_t N>
Broadcast broadcast(const Argument (&args)[N]) {
  Broadcast in;
  for (const Argument& arg : args) in.add(arg.first, arg.second);
  in.finish();
  return in;
}

namespace detail {
template <class F, std::size_t... J>
decltype(auto) call(F& f, const double* v, std::index_sequence<J...>) {
  return f(v[J]...);
}
}  // namespace detail

/// f(v_1, ..., v_N) at every element of `in` (finished, N arguments): an array of the broadcast
/// shape, or a Python float when every argument is a scalar. The loop runs without the GIL,
/// checking for Ctrl-C every `check_every` elements (Broadcast::for_each).
template <std::size_t N, class F>
py::object elementwise(const Broadcast& in, F&& f, std::size_t check_every) {
  auto out = in.output<double>();
  double* data = out.mutable_data();
  in.for_each<N>(
      [&](std::size_t i, const double* v) {
        data[i] = detail::call(f, v, std::make_index_sequence<N>());
      },
      check_every);
  return result(in, out);
}

/// f(v_1, ..., v_N) at every element of the broadcast of the N arguments `args`.
template <std::size_t N, class F>
py::object elementwise(const Argument (&args)[N], F&& f, std::size_t check_every) {
  return elementwise<N>(broadcast(args), f, check_every);
}

/// As elementwise(), for an f that returns K values (a std::array<double, K>): a tuple of K
/// results, each an array of the broadcast shape or a Python float.
template <std::size_t N, class F>
py::tuple elementwise_tuple(const Argument (&args)[N], F&& f, std::size_t check_every) {
  using Values = decltype(detail::call(f, nullptr, std::make_index_sequence<N>()));
  constexpr std::size_t K = std::tuple_size<Values>::value;
  const Broadcast in = broadcast(args);
  std::array<py::array_t<double>, K> out;
  std::array<double*, K> data;
  for (std::size_t k = 0; k < K; ++k) {
    out[k] = in.output<double>();
    data[k] = out[k].mutable_data();
  }
  in.for_each<N>(
      [&](std::size_t i, const double* v) {
        const Values values = detail::call(f, v, std::make_index_sequence<N>());
        for (std::size_t k = 0; k < K; ++k) data[k][i] = values[k];
      },
      check_every);
  py::tuple results(K);
  for (std::size_t k = 0; k < K; ++k) results[k] = result(in, out[k]);
  return results;
}

/// A copy of `values` as a 1-d array.
template <class T>
py::array_t<T> to_array(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

/// The bit pattern of a double, to tell whether a parameter changed from one element to the next
/// (so -0.0 and 0.0 differ, and NaN repeats are seen as repeats).
inline std::uint64_t bits(double value) {
  std::uint64_t out;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

}  // namespace modjscc::python
