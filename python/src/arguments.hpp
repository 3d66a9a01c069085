#pragma once
// Python arguments to request fields: None for "not given", real numbers, integers, words and
// ranges, each refused with a TypeError naming the keyword when it has the wrong type. Values
// themselves are validated by the request layer, not here.

#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "modjscc/api/choices.hpp"
#include "modjscc/simulate/factor_range.hpp"

namespace modjscc::python {

namespace py = pybind11;

/// How often the broadcast loops look for Ctrl-C: after every element for the expensive calls
/// (an SDR, a search), every 2^16 elements for the per-sample codecs (about 30 ms of decoding).
constexpr std::size_t check_signals_every_element = 1;
constexpr std::size_t check_signals_every_block = std::size_t{1} << 16;

/// How Python spells a request field: as its keyword ("lambda" is the keyword lambda_).
std::string keyword_of(const std::string& field);

/// True unless `value` is None.
inline bool given(const py::handle& value) {
  return !value.is_none();
}

/// A real number argument of a call that does not broadcast; TypeError naming it otherwise.
double real_argument(const char* keyword, const py::handle& value);
/// The same, or nothing for None.
std::optional<double> optional_real(const char* keyword, const py::handle& value);
/// An integer argument (a Python int, not a bool); TypeError naming it otherwise. Values beyond
/// a long are clamped so that the request refuses them with their range.
long integer_argument(const char* keyword, const py::handle& value);
/// A seed: an int in [0, 2^64 - 1] (the request layer's parser words the refusal).
std::uint64_t seed_argument(const py::handle& value);
/// A bool argument (True, False or a numpy bool); TypeError naming it otherwise.
bool bool_argument(const char* keyword, const py::handle& value);
/// A text argument; TypeError naming it otherwise.
std::string text_argument(const char* keyword, const py::handle& value);

/// A word of enum E (None: nothing), parsed by the request layer.
template <class E>
std::optional<E> optional_choice(const char* field, const py::handle& value) {
  if (!given(value)) return std::nullopt;
  return api::parse_choice<E>(field, text_argument(field, value));
}

/// The representative's word ("lattice" or "centroid"); TypeError unless a str.
inline Representative representative_argument(const py::handle& value) {
  return api::parse_choice<Representative>("representative",
                                           text_argument("representative", value));
}

/// A range given as (low, high) or as the command line's text "LOW,HIGH" (None: nothing).
std::optional<simulate::FactorRange> optional_range(const char* field, const py::handle& value);

}  // namespace modjscc::python

#include <array>

#include "broadcast.hpp"

namespace modjscc::python {

/// The numeric arguments of a call that broadcasts into one request per element. Each argument
/// given sets its field of the request at every element; None leaves the field as the base
/// request has it (not given: the request layer then says what is missing).
template <class Request, std::size_t N>
class RequestBroadcast {
 public:
  struct Field {
    const char* keyword;
    py::handle value;
    void (*set)(Request&, double);
  };

  /// Throws TypeError naming an argument that is not real, ValueError for clashing shapes.
  explicit RequestBroadcast(const std::array<Field, N>& fields) : fields_(fields) {
    for (const Field& field : fields_)  // None: a placeholder that is never read
      in_.add(field.keyword, given(field.value) ? field.value : py::float_(0.0));
    in_.finish();
  }

  const Broadcast& broadcast() const { return in_; }

  /// Calls body(i, request) for every element i, without the GIL (Broadcast::for_each).
  template <class Body>
  void for_each(const Request& base, Body&& body, std::size_t check_every) const {
    in_.template for_each<N>(
        [&](std::size_t i, const double* v) {
          Request request = base;
          for (std::size_t j = 0; j < N; ++j)
            if (given(fields_[j].value)) fields_[j].set(request, v[j]);
          body(i, request);
        },
        check_every);
  }

 private:
  std::array<Field, N> fields_;
  Broadcast in_;
};

}  // namespace modjscc::python
