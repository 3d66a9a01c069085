// power, unit_power, from_db, to_db, sdr and optimize.

#include <pybind11/numpy.h>

#include <array>
#include <cmath>
#include <vector>

#include "arguments.hpp"
#include "bindings.hpp"
#include "modjscc/api/ceiling_job.hpp"
#include "modjscc/api/optimize_job.hpp"
#include "modjscc/api/sdr_job.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/power.hpp"
#include "reports.hpp"

namespace modjscc::python {
namespace {

using namespace pybind11::literals;

// (alpha, beta, delta) of an encoder, for elementwise_tuple().
std::array<double, 3> coefficients(const ModuloEncoder& e) {
  return {e.alpha(), e.beta(), e.delta()};
}

py::object power(const py::object& alpha, const py::object& beta, const py::object& delta,
                 const py::object& representative) {
  const Representative rep = representative_argument(representative);
  return elementwise(
      {{"alpha", alpha}, {"beta", beta}, {"delta", delta}},
      [&](double a, double b, double d) {
        return quadrature::encoder_power(ModuloEncoder(a, b, d, rep));
      },
      check_signals_every_block / 64);
}

py::tuple unit_power(const py::object& alpha, const py::object& beta, const py::object& delta,
                     const py::object& representative) {
  const Representative rep = representative_argument(representative);
  return elementwise_tuple(
      {{"alpha", alpha}, {"beta", beta}, {"delta", delta}},
      [&](double a, double b, double d) {
        const ModuloEncoder encoder(a, b, d, rep);
        if (!(quadrature::encoder_power(encoder) > 0))  // named as the keywords, not "power"
          throw conflicting_parameters(parameter_name("alpha") + " and " + parameter_name("beta") +
                                       " send nothing (E[A^2] = 0) with this delta: no rescaling "
                                       "reaches unit power");
        return coefficients(quadrature::scaled_to_unit_power(encoder));
      },
      check_signals_every_block / 64);
}

// 10^(db/10), or 10 log10(ratio) of a ratio > 0: InvalidParameter (naming `name`) for NaN, for
// a ratio <= 0 or infinite, and for decibels whose ratio overflows.
py::object db_conversion(const py::object& value, const char* name, bool to) {
  return elementwise(
      {{name, value}},
      [&](double x) {
        if (to) return to_db(require_positive(name, x));
        const double ratio = from_db(require_finite(name, x));
        if (!std::isfinite(ratio))
          throw invalid_parameter(name, x, "(-inf, 3082], where 10^(db/10) is finite");
        return ratio;
      },
      check_signals_every_block);
}

py::object sdr(const py::object& snr_db, const py::object& px, const py::object& pz,
               const py::object& si_correlation, const py::object& alpha, const py::object& beta,
               const py::object& delta, const py::object& representative, const py::object& snr,
               const py::object& normalize, const py::object& relative_tolerance,
               const py::object& details) {
  using R = api::SdrRequest;
  api::SdrRequest base;
  base.representative = representative_argument(representative);
  base.normalize = bool_argument("normalize", normalize);
  const RequestBroadcast<R, 9> in({{
      {"snr_db", snr_db, [](R& r, double v) { r.setting.snr_db = v; }},
      {"snr", snr, [](R& r, double v) { r.setting.snr = v; }},
      {"px", px, [](R& r, double v) { r.setting.px = v; }},
      {"pz", pz, [](R& r, double v) { r.setting.pz = v; }},
      {"si_correlation", si_correlation, [](R& r, double v) { r.setting.si_correlation = v; }},
      {"alpha", alpha, [](R& r, double v) { r.alpha = v; }},
      {"beta", beta, [](R& r, double v) { r.beta = v; }},
      {"delta", delta, [](R& r, double v) { r.delta = v; }},
      {"relative_tolerance", relative_tolerance, [](R& r, double v) { r.relative_tolerance = v; }},
  }});
  const Broadcast& shape = in.broadcast();
  if (!bool_argument("details", details)) {
    auto out = shape.output<double>();
    double* data = out.mutable_data();
    in.for_each(
        base, [&](std::size_t i, const R& request) { data[i] = api::run_sdr(request).result.sdr; },
        check_signals_every_element);
    return result(shape, out);
  }
  std::vector<api::Json> reports(shape.size());
  in.for_each(
      base,
      [&](std::size_t i, const R& request) {
        reports[i] = api::to_json(api::run_sdr(request), api::Detail::full);
      },
      check_signals_every_element);
  return report_columns(shape, reports, {"representative"});
}

py::object optimize_encoder(const py::object& snr_db, const py::object& px, const py::object& pz,
                            const py::object& si_correlation, const py::object& representative,
                            const py::object& snr, const py::object& family) {
  using R = api::OptimizeRequest;
  api::OptimizeRequest base;
  base.representative = representative_argument(representative);
  base.family = api::parse_choice<api::EncoderFamily>("family", text_argument("family", family));
  const RequestBroadcast<R, 5> in({{
      {"snr_db", snr_db, [](R& r, double v) { r.setting.snr_db = v; }},
      {"snr", snr, [](R& r, double v) { r.setting.snr = v; }},
      {"px", px, [](R& r, double v) { r.setting.px = v; }},
      {"pz", pz, [](R& r, double v) { r.setting.pz = v; }},
      {"si_correlation", si_correlation, [](R& r, double v) { r.setting.si_correlation = v; }},
  }});
  std::vector<api::Json> reports(in.broadcast().size());
  in.for_each(
      base,
      [&](std::size_t i, const R& request) {
        reports[i] = api::to_json(api::run_optimize(request), api::Detail::full);
      },
      check_signals_every_element);
  return report_columns(in.broadcast(), reports, {"representative"});
}

py::object ceiling(const py::object& snr_db, const py::object& px, const py::object& pz,
                   const py::object& si_correlation, const py::object& pieces,
                   const py::object& snr) {
  api::CeilingRequest request;
  request.setting.snr_db = optional_real("snr_db", snr_db);
  request.setting.snr = optional_real("snr", snr);
  request.setting.px = real_argument("px", px);
  request.setting.pz = optional_real("pz", pz);
  request.setting.si_correlation = optional_real("si_correlation", si_correlation);
  request.pieces = integer_argument("pieces", pieces);
  api::Json report;
  {
    py::gil_scoped_release release;
    report = api::to_json(api::run_ceiling(request), api::Detail::full);
  }
  return to_python(report);
}

}  // namespace

void init_sdr(py::module_& m) {
  m.def(
      "power", &power, "alpha"_a, "beta"_a, "delta"_a, "representative"_a = "lattice",
      R"doc(E[A^2], the transmit power of the modulo encoder f_{alpha,beta,Delta} on a standard normal
source, in closed form (quadrature::encoder_power; the "power" field of `modjscc sdr --json`).

alpha, beta     encoder coefficients (dimensionless)
delta           cell width Delta > 0 (units of the normalized source)
representative  "lattice" or "centroid"
Returns E[A^2] (linear; 1 is the channel's power constraint): a float for scalars, else an
ndarray of the broadcast shape.
)doc");

  m.def(
      "unit_power", &unit_power, "alpha"_a, "beta"_a, "delta"_a, "representative"_a = "lattice",
      R"doc(The encoder rescaled to E[A^2] = 1, never above (quadrature::scaled_to_unit_power, what
--normalize does): returns (alpha, beta, delta), floats for scalars, else ndarrays.
Raises InvalidParameter for an encoder that sends nothing.
)doc");

  m.def(
      "from_db", [](const py::object& db) { return db_conversion(db, "db", false); }, "db"_a,
      R"doc(10^(db/10): decibels to a linear power ratio (modjscc::from_db, the conversion every snr_db
argument goes through). Broadcasts.
)doc");
  m.def(
      "to_db", [](const py::object& ratio) { return db_conversion(ratio, "ratio", true); },
      "ratio"_a,
      R"doc(10*log10(ratio): a linear power ratio to decibels (modjscc::to_db). Broadcasts.
)doc");

  m.def("sdr", &sdr, "snr_db"_a = py::none(), "px"_a = 1.0, "pz"_a = py::none(),
        "si_correlation"_a = py::none(), "alpha"_a = py::none(), "beta"_a = py::none(),
        "delta"_a = py::none(), "representative"_a = "lattice", py::kw_only(), "snr"_a = py::none(),
        "normalize"_a = false, "relative_tolerance"_a = 1e-9, "details"_a = false,
        R"doc(The SDR P_X/D of the modulo encoder with the exact MMSE decoder E[X|B,Y], by adaptive
quadrature: the "sdr" field of `modjscc sdr --json` for the same arguments, bit for bit.

snr_db              channel SNR in dB, in [-300, 300] (or snr=: linear, in [1e-30, 1e30])
px                  source power P_X > 0 (linear)
pz                  SI noise power P_Z > 0 (linear, same unit as px), or instead
si_correlation      rho_c in (0, 1): P_Z = px (1 - rho_c^2)/rho_c^2
alpha, beta, delta  the encoder (required; delta > 0 in units of the normalized source)
representative      "lattice" or "centroid"
normalize           rescale (alpha, beta) to E[A^2] = 1 first (--normalize)
relative_tolerance  requested relative accuracy of the SDR (--relative-tolerance, > 1e-14)
details             return a dict with every field of `modjscc sdr --json` (snr_db, px, pz,
                    representative, alpha, beta, delta, power, admissible, sdr, sdr_db,
                    distortion, error_estimate, sdr_linear, sdr_two_sided, sdr_no_si) plus
                    relative_error_estimate, evaluations, panels and status
Returns the SDR as a linear ratio (not dB): a float for scalars, else an ndarray. All
numeric arguments broadcast. An encoder with E[A^2] > 1 is evaluated as given (see the
"admissible" field with details=True).
)doc");

  m.def(
      "optimize", &optimize_encoder, "snr_db"_a = py::none(), "px"_a = 1.0, "pz"_a = py::none(),
      "si_correlation"_a = py::none(), "representative"_a = "lattice", py::kw_only(),
      "snr"_a = py::none(), "family"_a = "modulo",
      R"doc(The modulo encoder (alpha, beta, Delta) of highest SDR under E[A^2] <= 1 with the exact MMSE
decoder (global search, then local polish): `modjscc optimize --json`, bit for bit.

snr_db          channel SNR in dB (or snr=: linear)
px              source power P_X > 0
pz              SI noise power P_Z > 0, or instead si_correlation rho_c in (0, 1)
representative  "lattice" or "centroid"
family          "modulo", or "sloped": then also the central cells' own slopes and offsets
                (`--family sloped`: the keys family, sdr_sloped, sdr_sloped_db, gain_db,
                sloped_power, cell_offsets, cell_slopes; seconds per element)
Returns a dict with the keys of `modjscc optimize --json`: snr_db, px, pz, representative,
alpha, beta (>= 0), delta, power (E[A^2]), sdr (linear), sdr_db, sdr_linear, sdr_two_sided,
evaluations, status ("converged", "roundoff_limited", "max_evaluations" or "failed"), plus
sdr_error_estimate, message and seconds (wall clock). Floats/ints/strs for scalar input;
ndarrays of the broadcast shape for arrays (one search per element, in C order). A failed
search is reported in status and message, not raised. About 0.1-1 s per element.
)doc");

  m.def(
      "ceiling", &ceiling, "snr_db"_a = py::none(), "px"_a = 1.0, "pz"_a = py::none(),
      "si_correlation"_a = py::none(), "pieces"_a = 129, py::kw_only(), "snr"_a = py::none(),
      R"doc(A locally optimal scalar encoder under E[A^2] <= 1 with the exact MMSE decoder, against the
modulo optima: `modjscc ceiling --json`, bit for bit. Found by the grid iteration of Akyol
et al. (decoder = posterior mean, encoder = argmin of distortion + lambda power, relaxation
in SNR) from four starts, an odd piecewise-affine fit and an NLopt polish on the exact
engine; the SDR is exact for the map returned. A local optimum, not a bound.

snr_db          channel SNR in dB, in [-20, 40] (or snr=: linear)
px              source power P_X > 0
pz              SI noise power P_Z with P_X/P_Z in [-30, 30] dB, or instead si_correlation
pieces          the most pieces of the fitted maps, in [1, 4095] (the modulo optimum, when
                nothing beats it, keeps all its cells)
Returns a dict with the keys of `modjscc ceiling --json` (sdr, sdr_db, power, sdr_modulo,
gap_db, sdr_two_sided, pieces, starts, the map as breakpoints, offsets and slopes of f on
X/sqrt(P_X), ...) plus seconds. Scalars only. Seconds to tens of seconds.
)doc");
}

}  // namespace modjscc::python
