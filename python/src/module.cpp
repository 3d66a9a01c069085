// The Python module `modjscc`: the library's SDR, optimization, coefficient table, LQG bounds,
// per-sample codecs and closed-loop simulation, vectorized over numpy arrays.
//
// Every function computes what the command-line tool computes for the same input (the same
// library calls in the same order, with the same options), so the numbers agree bit for bit.
// Array arguments broadcast as in numpy; the per-element work runs in a C++ loop without the
// GIL (broadcast.hpp).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "broadcast.hpp"
#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/encoder.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/optimize/coefficient_table.hpp"
#include "modjscc/optimize/encoder_search.hpp"
#include "modjscc/optimize/steady_state.hpp"
#include "modjscc/quadrature/posterior.hpp"
#include "modjscc/quadrature/power.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "modjscc/simulate/closed_loop.hpp"
#include "modjscc/simulate/factor_range.hpp"
#include "modjscc/simulate/linear_codec.hpp"
#include "modjscc/simulate/modulo_codec.hpp"
#include "modjscc/simulate/two_sided_codec.hpp"

#ifndef MODJSCC_VERSION
#define MODJSCC_VERSION "unknown"
#endif

namespace modjscc::python {
namespace {

using namespace pybind11::literals;

// How often the loops look for Ctrl-C: per element for the expensive calls (an SDR, a search),
// every 2^16 elements for the per-sample codecs (about 30 ms of decoding).
constexpr std::size_t heavy = 1;
constexpr std::size_t light = std::size_t{1} << 16;

// Exception types (new references kept for the life of the process).
PyObject* invalid_parameter_type = nullptr;
PyObject* outside_supported_range_type = nullptr;
PyObject* no_steady_state_type = nullptr;

bool given(const py::handle& value) {
  return !value.is_none();
}

// A real scalar argument of a call that does not broadcast; TypeError naming it otherwise.
double scalar(const std::string& function, const char* name, const py::object& value) {
  try {
    return py::cast<double>(value);
  } catch (const py::cast_error&) {
    throw py::type_error(function + "(): " + name + " must be a real number, not " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  }
}

[[noreturn]] void missing(const std::string& function, const char* name) {
  throw py::type_error(function + "() missing required argument '" + name + "'");
}

// The channel SNR given as snr_db (dB) or snr (linear): exactly one of them.
struct SnrArgument {
  bool db;
  py::object value;
  const char* name() const { return db ? "snr_db" : "snr"; }
  double linear(double v) const { return db ? from_db(v) : v; }
};

SnrArgument snr_argument(const std::string& function, const py::object& snr_db,
                         const py::object& snr) {
  if (given(snr_db) && given(snr))
    throw py::type_error(function + "() takes snr_db (dB) or snr (linear), not both");
  if (!given(snr_db) && !given(snr))
    throw py::type_error(function + "() missing required argument 'snr_db' (or 'snr', linear)");
  return given(snr_db) ? SnrArgument{true, snr_db} : SnrArgument{false, snr};
}

// The SI given as pz or si_correlation: exactly one of them.
struct SiArgument {
  bool pz;
  py::object value;
  const char* name() const { return pz ? "pz" : "si_correlation"; }
};

SiArgument si_argument(const std::string& function, const py::object& pz,
                       const py::object& si_correlation) {
  if (given(pz) && given(si_correlation))
    throw py::type_error(function + "() takes pz or si_correlation, not both");
  if (!given(pz) && !given(si_correlation))
    throw py::type_error(function + "() missing required argument 'pz' (or 'si_correlation')");
  return given(pz) ? SiArgument{true, pz} : SiArgument{false, si_correlation};
}

// The setting exactly as the CLI's --snr-db|--snr, --px, --pz|--si-correlation build it
// (tools/setting_flags.cpp): P_Z from --pz, or P_X (1 - rho_c^2)/rho_c^2; P_X and P_Z are
// validated before the SNR.
Setting cli_setting(const SnrArgument& snr, double snr_value, double px, const SiArgument& si,
                    double si_value) {
  const double noise =
      si.pz ? si_value : require_positive("px", px) * si_noise_ratio_from_correlation(si_value);
  const double pz = Setting(px, noise, 1.0).pz();
  return Setting(px, pz, snr.linear(snr_value));
}

// A representative name, or the library's ValueError naming `representative`.
Representative representative_of(const std::string& text) {
  return parse_representative(text);
}

// (alpha, beta, delta) of an encoder, for elementwise_tuple().
std::array<double, 3> coefficients(const ModuloEncoder& e) {
  return {e.alpha(), e.beta(), e.delta()};
}

// ---------------------------------------------------------------------------------------------
// Encoder power.

py::object power(const py::object& alpha, const py::object& beta, const py::object& delta,
                 const std::string& representative) {
  const Representative rep = representative_of(representative);
  return elementwise(
      {{"alpha", alpha}, {"beta", beta}, {"delta", delta}},
      [&](double a, double b, double d) {
        return quadrature::encoder_power(ModuloEncoder(a, b, d, rep));
      },
      light / 64);
}

py::tuple unit_power(const py::object& alpha, const py::object& beta, const py::object& delta,
                     const std::string& representative) {
  const Representative rep = representative_of(representative);
  return elementwise_tuple(
      {{"alpha", alpha}, {"beta", beta}, {"delta", delta}},
      [&](double a, double b, double d) {
        return coefficients(quadrature::scaled_to_unit_power(ModuloEncoder(a, b, d, rep)));
      },
      light / 64);
}

py::object db_conversion(const py::object& value, const char* name, bool to) {
  return elementwise(
      {{name, value}}, [&](double x) { return to ? to_db(x) : from_db(x); }, light);
}

// ---------------------------------------------------------------------------------------------
// SDR (modjscc sdr).

py::object sdr(const py::object& snr_db, const py::object& px, const py::object& pz,
               const py::object& si_correlation, const py::object& alpha, const py::object& beta,
               const py::object& delta, const std::string& representative, const py::object& snr,
               bool normalize, const py::object& relative_tolerance, bool details) {
  const SnrArgument snr_arg = snr_argument("sdr", snr_db, snr);
  const SiArgument si_arg = si_argument("sdr", pz, si_correlation);
  if (!given(alpha)) missing("sdr", "alpha");
  if (!given(beta)) missing("sdr", "beta");
  if (!given(delta)) missing("sdr", "delta");
  const Representative rep = representative_of(representative);
  Broadcast in;
  in.add(snr_arg.name(), snr_arg.value)
      .add("px", px)
      .add(si_arg.name(), si_arg.value)
      .add("alpha", alpha)
      .add("beta", beta)
      .add("delta", delta)
      .add("relative_tolerance", relative_tolerance)
      .finish();
  Columns columns(in);
  double *c_snr_db = nullptr, *c_px = nullptr, *c_pz = nullptr, *c_alpha = nullptr,
         *c_beta = nullptr, *c_delta = nullptr, *c_power = nullptr, *c_sdr_db = nullptr,
         *c_distortion = nullptr, *c_error = nullptr, *c_linear = nullptr, *c_two_sided = nullptr,
         *c_no_si = nullptr, *c_relative_error = nullptr;
  bool* c_admissible = nullptr;
  std::int64_t *c_evaluations = nullptr, *c_panels = nullptr;
  std::vector<std::string>* c_status = nullptr;
  if (details) {
    c_snr_db = columns.doubles("snr_db");
    c_px = columns.doubles("px");
    c_pz = columns.doubles("pz");
    columns.constant("representative", py::str(to_string(rep)));
    c_alpha = columns.doubles("alpha");
    c_beta = columns.doubles("beta");
    c_delta = columns.doubles("delta");
    c_power = columns.doubles("power");
    c_admissible = columns.bools("admissible");
  }
  double* c_sdr = columns.doubles("sdr");
  if (details) {
    c_sdr_db = columns.doubles("sdr_db");
    c_distortion = columns.doubles("distortion");
    c_error = columns.doubles("error_estimate");
    c_linear = columns.doubles("sdr_linear");
    c_two_sided = columns.doubles("sdr_two_sided");
    c_no_si = columns.doubles("sdr_no_si");
    c_relative_error = columns.doubles("relative_error_estimate");
    c_evaluations = columns.ints("evaluations");
    c_panels = columns.ints("panels");
    c_status = columns.strings("status");
  }
  in.for_each<7>(
      [&](std::size_t i, const double* v) {
        // tools/sdr_command.cpp, sdr_record(): the setting, the encoder, its power (after
        // --normalize if given), then the SDR with the requested tolerance.
        const Setting s = cli_setting(snr_arg, v[0], v[1], si_arg, v[2]);
        ModuloEncoder encoder(v[3], v[4], v[5], rep);
        double p = quadrature::encoder_power(encoder);
        if (normalize) {
          encoder = quadrature::scaled_to_unit_power(encoder);
          p = quadrature::encoder_power(encoder);
        }
        quadrature::SdrOptions options;
        options.relative_tolerance = v[6];
        const quadrature::SdrResult r = quadrature::sdr_modulo(encoder, s, options);
        c_sdr[i] = r.sdr;
        if (!details) return;
        c_snr_db[i] = to_db(s.snr());
        c_px[i] = s.px();
        c_pz[i] = s.pz();
        c_alpha[i] = encoder.alpha();
        c_beta[i] = encoder.beta();
        c_delta[i] = encoder.delta();
        c_power[i] = p;
        c_admissible[i] = p <= 1.0;
        c_sdr_db[i] = to_db(r.sdr);
        c_distortion[i] = r.distortion * s.px();
        c_error[i] = r.error_estimate;
        c_linear[i] = sdr_linear(s);
        c_two_sided[i] = sdr_two_sided(s);
        c_no_si[i] = sdr_no_si(s);
        c_relative_error[i] = r.relative_error_estimate;
        c_evaluations[i] = r.evaluations;
        c_panels[i] = r.panels;
        (*c_status)[i] = quadrature::to_string(r.status);
      },
      heavy);
  if (!details) return columns.get("sdr");
  return columns.dict();
}

// ---------------------------------------------------------------------------------------------
// Optimization (modjscc optimize).

py::dict optimize_encoder(const py::object& snr_db, const py::object& px, const py::object& pz,
                          const py::object& si_correlation, const std::string& representative,
                          const py::object& snr) {
  const SnrArgument snr_arg = snr_argument("optimize", snr_db, snr);
  const SiArgument si_arg = si_argument("optimize", pz, si_correlation);
  const Representative rep = representative_of(representative);
  Broadcast in;
  in.add(snr_arg.name(), snr_arg.value).add("px", px).add(si_arg.name(), si_arg.value).finish();
  Columns columns(in);
  double* c_snr_db = columns.doubles("snr_db");
  double* c_px = columns.doubles("px");
  double* c_pz = columns.doubles("pz");
  columns.constant("representative", py::str(to_string(rep)));
  double* c_alpha = columns.doubles("alpha");
  double* c_beta = columns.doubles("beta");
  double* c_delta = columns.doubles("delta");
  double* c_power = columns.doubles("power");
  double* c_sdr = columns.doubles("sdr");
  double* c_sdr_db = columns.doubles("sdr_db");
  double* c_linear = columns.doubles("sdr_linear");
  double* c_two_sided = columns.doubles("sdr_two_sided");
  std::int64_t* c_evaluations = columns.ints("evaluations");
  std::vector<std::string>* c_status = columns.strings("status");
  double* c_error = columns.doubles("sdr_error_estimate");
  std::vector<std::string>* c_message = columns.strings("message");
  double* c_seconds = columns.doubles("seconds");
  in.for_each<3>(
      [&](std::size_t i, const double* v) {
        // tools/optimize_command.cpp, run_optimize() and optimize_record().
        const Setting s = cli_setting(snr_arg, v[0], v[1], si_arg, v[2]);
        optimize::EncoderSearchOptions options;
        options.representative = rep;
        const optimize::EncoderSearchResult r = optimize::optimize_encoder(s, options);
        c_snr_db[i] = to_db(s.snr());
        c_px[i] = s.px();
        c_pz[i] = s.pz();
        c_alpha[i] = r.alpha;
        c_beta[i] = r.beta;
        c_delta[i] = r.delta;
        c_power[i] = r.power;
        c_sdr[i] = r.sdr;
        c_sdr_db[i] = to_db(r.sdr);
        c_linear[i] = sdr_linear(s);
        c_two_sided[i] = sdr_two_sided(s);
        c_evaluations[i] = r.evaluations;
        (*c_status)[i] = optimize::to_string(r.status);
        c_error[i] = r.sdr_error_estimate;
        (*c_message)[i] = r.message;
        c_seconds[i] = r.seconds;
      },
      heavy);
  return columns.dict();
}

// ---------------------------------------------------------------------------------------------
// The coefficient table.

// The shipped tables, loaded on first use (under the GIL).
const optimize::CoefficientTable& shipped_table(Representative rep) {
  static std::map<Representative, std::unique_ptr<optimize::CoefficientTable>> cache;
  std::unique_ptr<optimize::CoefficientTable>& slot = cache[rep];
  if (!slot)
    slot = std::make_unique<optimize::CoefficientTable>(optimize::CoefficientTable::shipped(rep));
  return *slot;
}

py::tuple table(const py::object& snr_db, const py::object& px_over_pz_db,
                const std::string& representative, const py::object& path) {
  const Representative rep = representative_of(representative);
  std::optional<optimize::CoefficientTable> loaded;
  if (given(path)) loaded = optimize::CoefficientTable::load(py::str(path));
  const optimize::CoefficientTable& grid = loaded ? *loaded : shipped_table(rep);
  return elementwise_tuple(
      {{"snr_db", snr_db}, {"px_over_pz_db", px_over_pz_db}},
      [&](double snr, double si) { return coefficients(grid.at(snr, si)); }, light / 64);
}

py::dict table_grid(const std::string& representative, const py::object& path) {
  const Representative rep = representative_of(representative);
  std::optional<optimize::CoefficientTable> loaded;
  if (given(path)) loaded = optimize::CoefficientTable::load(py::str(path));
  const optimize::CoefficientTable& grid = loaded ? *loaded : shipped_table(rep);
  return py::dict("snr_db"_a = to_array(grid.snr_db()),
                  "px_over_pz_db"_a = to_array(grid.px_over_pz_db()),
                  "representative"_a = to_string(grid.representative()));
}

// ---------------------------------------------------------------------------------------------
// The exact posterior.

// The decoder of the last single encoder this thread used: building one tabulates the offsets
// of 129 cells (for centroids, a normal tail each), which would dominate a per-sample call.
const quadrature::ModuloPosterior& cached_decoder(double alpha, double beta, double delta,
                                                  Representative rep) {
  struct Entry {
    std::uint64_t key[3];
    Representative rep;
    quadrature::ModuloPosterior decoder;
  };
  thread_local std::optional<Entry> last;
  if (!last || last->key[0] != bits(alpha) || last->key[1] != bits(beta) ||
      last->key[2] != bits(delta) || last->rep != rep) {
    const ModuloEncoder encoder(alpha, beta, delta, rep);  // validates first
    last.reset();
    last.emplace(
        Entry{{bits(alpha), bits(beta), bits(delta)}, rep, quadrature::ModuloPosterior(encoder)});
  }
  return last->decoder;
}

// Calls store(i, moments) at every element of the broadcast of posterior_inputs(), building the
// decoder only when (alpha, beta, delta) change from one element to the next.
template <class Store>
void posterior_loop(const Broadcast& in, Representative rep, Store&& store) {
  if (in.single(2) && in.single(3) && in.single(4) && in.single(5)) {
    // One encoder and one SNR (the common case): one decoder, as a ModuloController holds (and
    // kept for the next call). The errors come in the same order as below.
    // A copy: a Python signal handler run by the loop's Ctrl-C check could replace the cache.
    const quadrature::ModuloPosterior decoder =
        cached_decoder(in.value(2), in.value(3), in.value(4), rep);
    const double snr = from_db(in.value(5));
    in.for_each<10>(
        [&](std::size_t i, const double* v) {
          store(i, decoder.moments({v[6], v[7], v[8], v[9], snr}, v[0], v[1]));
        },
        light);
    return;
  }
  std::optional<quadrature::ModuloPosterior> decoder;
  std::uint64_t key[3] = {0, 0, 0}, snr_key = 0;
  double snr = 0;
  bool have_snr = false;
  in.for_each<10>(
      [&](std::size_t i, const double* v) {
        if (!decoder || bits(v[2]) != key[0] || bits(v[3]) != key[1] || bits(v[4]) != key[2]) {
          decoder.emplace(ModuloEncoder(v[2], v[3], v[4], rep));
          key[0] = bits(v[2]);
          key[1] = bits(v[3]);
          key[2] = bits(v[4]);
        }
        if (!have_snr || bits(v[5]) != snr_key) {
          snr = from_db(v[5]);
          snr_key = bits(v[5]);
          have_snr = true;
        }
        store(i, decoder->moments({v[6], v[7], v[8], v[9], snr}, v[0], v[1]));
      },
      light);
}

Broadcast posterior_inputs(const py::object& b, const py::object& y, const py::object& alpha,
                           const py::object& beta, const py::object& delta,
                           const py::object& snr_db, const py::object& prior_mean,
                           const py::object& prior_variance, const py::object& pz,
                           const py::object& p_enc) {
  Broadcast in;
  in.add("b", b)
      .add("y", y)
      .add("alpha", alpha)
      .add("beta", beta)
      .add("delta", delta)
      .add("snr_db", snr_db)
      .add("prior_mean", prior_mean)
      .add("prior_variance", prior_variance)
      .add("pz", pz)
      .add("p_enc", p_enc)
      .finish();
  return in;
}

py::object posterior_mean(const py::object& b, const py::object& y, const py::object& alpha,
                          const py::object& beta, const py::object& delta, const py::object& snr_db,
                          const py::object& prior_mean, const py::object& prior_variance,
                          const py::object& pz, const py::object& p_enc,
                          const std::string& representative) {
  const Representative rep = representative_of(representative);
  Broadcast in =
      posterior_inputs(b, y, alpha, beta, delta, snr_db, prior_mean, prior_variance, pz, p_enc);
  auto out = in.output<double>();
  double* data = out.mutable_data();
  posterior_loop(in, rep,
                 [&](std::size_t i, const quadrature::PosteriorMoments& m) { data[i] = m.mean; });
  return result(in, out);
}

// The moments of quadrature::PosteriorMoments as columns.
struct MomentColumns {
  explicit MomentColumns(const Broadcast& in)
      : columns(in),
        mean(columns.doubles("mean")),
        variance(columns.doubles("variance")),
        log_evidence(columns.doubles("log_evidence")),
        cells(columns.ints("cells")) {}
  void store(std::size_t i, const quadrature::PosteriorMoments& m) {
    mean[i] = m.mean;
    variance[i] = m.variance;
    log_evidence[i] = m.log_evidence;
    cells[i] = m.cells;
  }
  Columns columns;
  double *mean, *variance, *log_evidence;
  std::int64_t* cells;
};

py::dict posterior_moments(const py::object& b, const py::object& y, const py::object& alpha,
                           const py::object& beta, const py::object& delta,
                           const py::object& snr_db, const py::object& prior_mean,
                           const py::object& prior_variance, const py::object& pz,
                           const py::object& p_enc, const std::string& representative) {
  const Representative rep = representative_of(representative);
  Broadcast in =
      posterior_inputs(b, y, alpha, beta, delta, snr_db, prior_mean, prior_variance, pz, p_enc);
  MomentColumns out(in);
  posterior_loop(in, rep,
                 [&](std::size_t i, const quadrature::PosteriorMoments& m) { out.store(i, m); });
  return out.columns.dict();
}

// ---------------------------------------------------------------------------------------------
// LQG bounds (modjscc bounds).

// tools/coefficient_flags.cpp, given_encoder(): all three or none; --normalize rescales;
// otherwise E[A^2] <= 1 + 1e-12.
ModuloEncoder given_encoder(double alpha, double beta, double delta, Representative rep,
                            bool normalize) {
  const ModuloEncoder encoder(alpha, beta, delta, rep);
  if (normalize) return quadrature::scaled_to_unit_power(encoder);
  const double p = quadrature::encoder_power(encoder);
  if (p > 1 + 1e-12)
    throw std::invalid_argument("the given coefficients have E[A^2] = " + format_number(p) +
                                " > 1: not admissible (normalize=True rescales them to "
                                "E[A^2] = 1)");
  return encoder;
}

int coefficient_count(const py::object& alpha, const py::object& beta, const py::object& delta) {
  const int count = given(alpha) + given(beta) + given(delta);
  if (count != 0 && count != 3)
    throw py::type_error("alpha, beta and delta go together (or none of them)");
  return count;
}

// The SI model of the control commands: sigma_z2 (sensor noise) or si_correlation (default 0.9).
struct ControlSi {
  bool sensor;
  py::object value;
  const char* name() const { return sensor ? "sigma_z2" : "si_correlation"; }
  SiModel model(double v) const {
    return sensor ? SiModel::sensor_noise(v) : SiModel::correlation(v);
  }
};

ControlSi control_si(const std::string& function, const py::object& sigma_z2,
                     const py::object& si_correlation) {
  if (given(sigma_z2) && given(si_correlation))
    throw py::type_error(function + "() takes sigma_z2 or si_correlation, not both");
  if (given(sigma_z2)) return {true, sigma_z2};
  return {false, given(si_correlation) ? si_correlation : py::object(py::float_(0.9))};
}

// tools/control_flags.cpp, ControlFlags::setup().
ControlSetup control_setup(double lambda, double sigma_w2, double snr_db, double q, double r) {
  return ControlSetup(lambda, sigma_w2, from_db(require_finite("snr_db", snr_db)), q, r);
}

struct StateColumns {
  explicit StateColumns(const Broadcast& in)
      : columns(in),
        P(columns.doubles("P")),
        rho(columns.doubles("rho")),
        sdr(columns.doubles("sdr")),
        cost(columns.doubles("cost")) {}
  void store(std::size_t i, const SteadyState& s) {
    P[i] = s.P;
    rho[i] = s.rho;
    sdr[i] = s.sdr;
    cost[i] = s.cost;
  }
  Columns columns;
  double *P, *rho, *sdr, *cost;
};

py::dict bounds(const py::object& lambda, const py::object& sigma_w2, const py::object& snr_db,
                const py::object& q, const py::object& r, const py::object& sigma_z2,
                const py::object& si_correlation, const py::object& alpha, const py::object& beta,
                const py::object& delta, const std::string& representative, bool normalize) {
  const ControlSi si_arg = control_si("bounds", sigma_z2, si_correlation);
  const bool coefficients = coefficient_count(alpha, beta, delta) == 3;
  const Representative rep = representative_of(representative);
  Broadcast in;
  in.add("lambda", lambda)
      .add("sigma_w2", sigma_w2)
      .add("snr_db", snr_db)
      .add("q", q)
      .add("r", r)
      .add(si_arg.name(), si_arg.value);
  // Without coefficients, placeholders keep the argument count fixed (they are not read).
  const py::object unused = py::float_(0.0);
  in.add("alpha", coefficients ? alpha : unused)
      .add("beta", coefficients ? beta : unused)
      .add("delta", coefficients ? delta : unused)
      .finish();
  Columns top(in);
  double* c_S = top.doubles("S");
  double* c_L = top.doubles("L");
  StateColumns two_sided(in), linear(in), modulo(in);
  double* c_alpha = modulo.columns.doubles("alpha");
  double* c_beta = modulo.columns.doubles("beta");
  double* c_delta = modulo.columns.doubles("delta");
  double* c_power = modulo.columns.doubles("power");
  modulo.columns.constant("representative", py::str(to_string(rep)));
  double* c_optimized_for = modulo.columns.doubles("optimized_for_P");
  double* c_gap = modulo.columns.doubles("coupling_gap");
  std::int64_t* c_optimizations = modulo.columns.ints("optimizations");
  std::vector<std::string>* c_message = modulo.columns.strings("message");
  Columns tail(in);
  double* c_impossibility = tail.doubles("impossibility");
  double* c_achievable = tail.doubles("achievable");
  std::vector<std::string>* c_si = tail.strings("si_model");
  in.for_each<9>(
      [&](std::size_t i, const double* v) {
        // tools/bounds_command.cpp, compute().
        const ControlSetup setup = control_setup(v[0], v[1], v[2], v[3], v[4]);
        const SiModel si = si_arg.model(v[5]);
        std::optional<ModuloEncoder> encoder;
        if (coefficients) encoder = given_encoder(v[6], v[7], v[8], rep, normalize);
        const RiccatiSolution riccati = steady_state_riccati(setup.lambda(), setup.q(), setup.r());
        const SteadyState s1 = two_sided_steady_state(setup, si);
        const SteadyState s2 = linear_steady_state(setup, si);
        optimize::ModuloSteadyState s3;
        if (encoder) {
          s3 = optimize::modulo_steady_state(setup, si, *encoder);
        } else {
          optimize::EncoderSearchOptions options;
          options.representative = rep;
          s3 = optimize::optimal_modulo_steady_state(setup, si, options);
        }
        c_S[i] = riccati.S;
        c_L[i] = riccati.L;
        two_sided.store(i, s1);
        linear.store(i, s2);
        modulo.store(i, s3.state);
        c_alpha[i] = s3.alpha;
        c_beta[i] = s3.beta;
        c_delta[i] = s3.delta;
        c_power[i] = s3.power;
        c_optimized_for[i] = s3.optimized_for_P;
        c_gap[i] = s3.coupling_gap;
        c_optimizations[i] = s3.optimizations;
        (*c_message)[i] = s3.message;
        c_impossibility[i] = s1.cost;
        c_achievable[i] = s3.state.cost;
        (*c_si)[i] = si.describe();
      },
      heavy);
  py::dict out = top.dict();
  out["two_sided"] = two_sided.columns.dict();
  out["linear"] = linear.columns.dict();
  out["modulo"] = modulo.columns.dict();
  for (auto item : tail.dict()) out[item.first] = item.second;
  out["optimized"] = !coefficients;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Closed-loop simulation (modjscc simulate).

// Underscores for dashes, so that "two_sided" names "two-sided".
std::string dashed(std::string text) {
  for (char& c : text)
    if (c == '_') c = '-';
  return text;
}

std::string choice(const char* name, const std::string& text,
                   std::initializer_list<const char*> valid) {
  const std::string value = dashed(text);
  std::string list;
  for (const char* v : valid) {
    if (value == v) return value;
    list += std::string(list.empty() ? "" : ", ") + v;
  }
  throw std::invalid_argument(std::string(name) + " = '" + text +
                              "' is not one of the valid values {" + list + "}");
}

// A range given as (low, high) or as the CLI's "LOW,HIGH" text (each a number or "a/b").
simulate::FactorRange factor_range(const char* name, const py::object& value) {
  if (py::isinstance<py::str>(value)) return simulate::parse_factor_range(name, py::str(value));
  const auto pair = py::cast<std::vector<double>>(value);
  if (pair.size() != 2)
    throw py::type_error(std::string(name) + " must be (low, high) or 'LOW,HIGH'");
  const simulate::FactorRange range{pair[0], pair[1]};
  simulate::validate(name, range);
  return range;
}

py::dict simulate_loop(const std::string& scheme, double lambda, double sigma_w2, double snr_db,
                       double q, double r, const py::object& sigma_z2,
                       const py::object& si_correlation, const py::object& alpha,
                       const py::object& beta, const py::object& delta,
                       const std::string& representative, bool normalize,
                       const std::string& encoder, const std::string& scaling,
                       const py::object& l_range, double reference, const py::object& r_range,
                       const std::string& mse_update, const std::string& decoder_prior, int runs,
                       int horizon, std::uint64_t seed) {
  // tools/simulate_command.cpp, run_simulate() and simulation_options().
  const ControlSi si_arg = control_si("simulate", sigma_z2, si_correlation);
  const ControlSetup setup = control_setup(lambda, sigma_w2, snr_db, q, r);
  const SiModel si = si_arg.model(scalar("simulate", si_arg.name(), si_arg.value));
  simulate::SimulationOptions options;
  options.scheme = simulate::parse_scheme(dashed(scheme));
  const std::string code = choice("encoder", encoder, {"modulo", "linear", "two-sided"});
  options.code = code == "linear"      ? simulate::SensorCode::linear
                 : code == "two-sided" ? simulate::SensorCode::two_sided
                                       : simulate::SensorCode::modulo;
  if (options.code == simulate::SensorCode::two_sided &&
      options.scheme != simulate::Scheme::tracking)
    throw std::invalid_argument(
        "encoder = 'two-sided' is the tracking benchmark; for regulation use "
        "scheme = 'two-sided'");
  options.scaling = choice("scaling", scaling, {"worst", "random"}) == "random"
                        ? simulate::Scaling::randomized
                        : simulate::Scaling::worst_case;
  options.gain_range = factor_range("l_range", l_range);
  options.reference_range = factor_range("r_range", r_range);
  options.reference = require_finite("reference", reference);
  options.mse_update = choice("mse_update", mse_update, {"sdr", "authors"}) == "authors"
                           ? simulate::MseUpdate::linear_minus_1db
                           : simulate::MseUpdate::sdr;
  options.decoder_prior =
      choice("decoder_prior", decoder_prior, {"prediction", "authors"}) == "authors"
          ? simulate::DecoderPrior::state_power
          : simulate::DecoderPrior::prediction;
  if (runs < 2 || runs > (1 << 24))
    throw std::invalid_argument("runs = " + std::to_string(runs) +
                                " is outside the valid range [2, 16777216]");
  if (horizon < 1 || horizon > 100000)
    throw std::invalid_argument("horizon = " + std::to_string(horizon) +
                                " is outside the valid range [1, 100000]");
  options.runs = runs;
  options.horizon = horizon;
  options.seed = seed;
  const Representative rep = representative_of(representative);
  if (coefficient_count(alpha, beta, delta) == 3)
    options.encoder =
        given_encoder(scalar("simulate", "alpha", alpha), scalar("simulate", "beta", beta),
                      scalar("simulate", "delta", delta), rep, normalize);
  const bool modulo_code = options.scheme == simulate::Scheme::modulo ||
                           ((options.scheme == simulate::Scheme::uncertain ||
                             options.scheme == simulate::Scheme::tracking) &&
                            options.code == simulate::SensorCode::modulo);
  if (options.encoder && !modulo_code)
    throw std::invalid_argument("alpha, beta and delta set the modulo code, which scheme '" +
                                scheme + "' with encoder '" + encoder + "' does not use");
  // Ctrl-C between blocks of runs.
  options.progress = [](long, long) {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  simulate::SimulationResult result;
  {
    py::gil_scoped_release release;
    if (!options.encoder && modulo_code) {
      // tools/simulate_command.cpp, optimal_encoder().
      optimize::EncoderSearchOptions search;
      search.representative = rep;
      const optimize::ModuloSteadyState steady =
          optimize::optimal_modulo_steady_state(setup, si, search);
      options.encoder =
          ModuloEncoder(steady.alpha, steady.beta, steady.delta, steady.representative);
    }
    result = simulate::simulate_closed_loop(setup, si, options);
  }
  std::vector<std::int64_t> t(result.cost_mean.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<std::int64_t>(k + 1);
  py::dict out("scheme"_a = simulate::to_string(options.scheme), "runs"_a = options.runs,
               "horizon"_a = options.horizon, "t"_a = to_array(t),
               "cost_mean"_a = to_array(result.cost_mean),
               "cost_stderr"_a = to_array(result.cost_stderr),
               "predicted_cost"_a = result.predicted_cost.empty()
                                        ? py::object(py::none())
                                        : py::object(to_array(result.predicted_cost)),
               "prediction"_a = result.prediction, "channel_power"_a = result.channel_power,
               "seed"_a = options.seed, "si_model"_a = si.describe());
  if (options.encoder) {
    out["alpha"] = options.encoder->alpha();
    out["beta"] = options.encoder->beta();
    out["delta"] = options.encoder->delta();
    out["representative"] = to_string(options.encoder->representative());
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Exceptions.

PyObject* new_exception(py::module_& m, const char* name, const char* doc) {
  const std::string qualified = std::string("modjscc.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, PyExc_ValueError, nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::reinterpret_borrow<py::object>(type);
  return type;
}

void register_exceptions(py::module_& m) {
  invalid_parameter_type = new_exception(
      m, "InvalidParameter",
      "A parameter outside its valid range (a ValueError). The message names the parameter, "
      "its value and the valid range; the attributes name, value and valid_range hold them.");
  outside_supported_range_type = new_exception(
      m, "OutsideSupportedRange",
      "Valid input that the numerics cannot serve within their limits, e.g. a partition into "
      "more cells than the engine handles (a ValueError).");
  no_steady_state_type = new_exception(
      m, "NoSteadyState",
      "A control setup with no finite steady-state cost: SDR_inf <= lambda^2, the channel "
      "cannot keep the estimation error bounded (a ValueError).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const invalid_parameter& e) {
      py::object error = py::reinterpret_borrow<py::object>(invalid_parameter_type)(e.what());
      error.attr("name") = e.name();
      error.attr("value") = e.value();
      error.attr("valid_range") = e.valid_range();
      PyErr_SetObject(invalid_parameter_type, error.ptr());
    } catch (const outside_supported_range& e) {
      PyErr_SetString(outside_supported_range_type, e.what());
    } catch (const no_steady_state& e) {
      PyErr_SetString(no_steady_state_type, e.what());
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Per-sample codecs.

template <class Controller>
Controller make_controller(const char* cls, const py::object& snr_db, const py::object& snr) {
  const SnrArgument s = snr_argument(cls, snr_db, snr);
  return Controller(s.linear(scalar(cls, s.name(), s.value)));
}

// The broadcast of the controllers' decode() and moments() arguments.
Broadcast decoder_inputs(const py::object& b, const py::object& y, const py::object& prior_mean,
                         const py::object& prior_variance, const py::object& pz,
                         const py::object& p_enc) {
  return broadcast({{"b", b},
                    {"y", y},
                    {"prior_mean", prior_mean},
                    {"prior_variance", prior_variance},
                    {"pz", pz},
                    {"p_enc", p_enc}});
}

// Controller::decode(b, y, prior_mean, prior_variance, pz, p_enc) at every element.
template <class Controller>
py::object decode(const Controller& self, const py::object& b, const py::object& y,
                  const py::object& prior_mean, const py::object& prior_variance,
                  const py::object& pz, const py::object& p_enc) {
  return elementwise<6>(
      decoder_inputs(b, y, prior_mean, prior_variance, pz, p_enc),
      [&](auto... v) { return self.decode(v...); }, light);
}

// The broadcast of the two-sided codec's encode(x, ...) and decode(b, ...) arguments, the first
// one named `first`.
Broadcast two_sided_inputs(const char* first, const py::object& value, const py::object& y,
                           const py::object& prior_mean, const py::object& prior_variance,
                           const py::object& pz) {
  return broadcast({{first, value},
                    {"y", y},
                    {"prior_mean", prior_mean},
                    {"prior_variance", prior_variance},
                    {"pz", pz}});
}

void bind_codecs(py::module_& m) {
  py::class_<simulate::ModuloSensor>(
      m, "ModuloSensor",
      R"doc(The sensor of the modulo code: A = f(x / sqrt(p_enc)), f the modulo encoder
f(x) = alpha*(x - [x]_Delta) + beta*[x]_Delta on the normalized source (SPEC section 1).

ModuloSensor(alpha, beta, delta, representative="lattice")
  alpha, beta     coefficients of the cell representative and of the modulo residual
  delta           cell width Delta > 0 (in units of the normalized source)
  representative  "lattice" (t_k = k*Delta, the paper's formula) or "centroid" (Gaussian
                  centroid of the cell, the authors' code)
)doc")
      .def(py::init([](double alpha, double beta, double delta, const std::string& rep) {
             return simulate::ModuloSensor(
                 ModuloEncoder(alpha, beta, delta, representative_of(rep)));
           }),
           "alpha"_a, "beta"_a, "delta"_a, "representative"_a = "lattice")
      .def(
          "encode",
          [](const simulate::ModuloSensor& self, const py::object& x, const py::object& p_enc) {
            return elementwise(
                {{"x", x}, {"p_enc", p_enc}}, [&](auto... v) { return self.encode(v...); }, light);
          },
          "x"_a, "p_enc"_a = 1.0,
          R"doc(The channel input A = f(x / sqrt(p_enc)) (unit-power scale when E[A^2] = 1).

x      the value to send (state or prediction error), same units as sqrt(p_enc)
p_enc  the normalization power P_enc > 0 (variance units of x)
Broadcasts x and p_enc; a float for scalars, else an ndarray.
)doc")
      .def_property_readonly("alpha",
                             [](const simulate::ModuloSensor& s) { return s.encoder().alpha(); })
      .def_property_readonly("beta",
                             [](const simulate::ModuloSensor& s) { return s.encoder().beta(); })
      .def_property_readonly("delta",
                             [](const simulate::ModuloSensor& s) { return s.encoder().delta(); })
      .def_property_readonly(
          "representative",
          [](const simulate::ModuloSensor& s) { return to_string(s.encoder().representative()); })
      .def_property_readonly(
          "power",
          [](const simulate::ModuloSensor& s) { return quadrature::encoder_power(s.encoder()); },
          "E[A^2] of the encoder on a standard normal source")
      .def("__repr__", [](const simulate::ModuloSensor& s) {
        const ModuloEncoder& e = s.encoder();
        return "ModuloSensor(alpha=" + format_number(e.alpha()) +
               ", beta=" + format_number(e.beta()) + ", delta=" + format_number(e.delta()) +
               ", representative='" + to_string(e.representative()) + "')";
      });

  py::class_<simulate::ModuloController>(
      m, "ModuloController",
      R"doc(The controller (decoder) of the modulo code: the exact MMSE estimate E[X | B = b, Y = y] of
quadrature::ModuloPosterior, for prior X ~ N(prior_mean, prior_variance), SI Y = X + Z with
Z ~ N(0, pz), and channel B = f(X / sqrt(p_enc)) + N with N ~ N(0, 1/SNR).

ModuloController(alpha, beta, delta, snr_db=None, representative="lattice", *, snr=None)
  alpha, beta, delta, representative   the encoder, as for ModuloSensor
  snr_db   channel SNR in dB (converted by modjscc::from_db, as the CLI does), or
  snr      the channel SNR as a linear power ratio instead
)doc")
      .def(py::init([](double alpha, double beta, double delta, const py::object& snr_db,
                       const std::string& rep, const py::object& snr) {
             const SnrArgument s = snr_argument("ModuloController", snr_db, snr);
             const ModuloEncoder encoder(alpha, beta, delta, representative_of(rep));
             return simulate::ModuloController(
                 encoder, s.linear(scalar("ModuloController", s.name(), s.value)));
           }),
           "alpha"_a, "beta"_a, "delta"_a, "snr_db"_a = py::none(), "representative"_a = "lattice",
           py::kw_only(), "snr"_a = py::none())
      .def("decode", &decode<simulate::ModuloController>, "b"_a, "y"_a, "prior_mean"_a = 0.0,
           "prior_variance"_a = 1.0, "pz"_a = 1.0, "p_enc"_a = 1.0,
           R"doc(E[X | B = b, Y = y], the exact posterior mean.

b               channel output (channel-input units, unit power)
y               side information Y = X + Z (units of X)
prior_mean      mean of the prior of X (units of X)
prior_variance  variance of the prior of X (> 0, units of X^2)
pz              SI noise power P_Z (> 0, units of X^2)
p_enc           the sensor's normalization power P_enc (> 0, units of X^2)
All broadcast; a float for scalars, else an ndarray. Same value, bit for bit, as
modjscc.posterior_mean with this controller's encoder and SNR.
)doc")
      .def(
          "moments",
          [](const simulate::ModuloController& self, const py::object& b, const py::object& y,
             const py::object& prior_mean, const py::object& prior_variance, const py::object& pz,
             const py::object& p_enc) {
            const Broadcast in = decoder_inputs(b, y, prior_mean, prior_variance, pz, p_enc);
            MomentColumns out(in);
            in.for_each<6>(
                [&](std::size_t i, const double* v) {
                  out.store(i, self.moments(v[0], v[1], v[2], v[3], v[4], v[5]));
                },
                light);
            return out.columns.dict();
          },
          "b"_a, "y"_a, "prior_mean"_a = 0.0, "prior_variance"_a = 1.0, "pz"_a = 1.0,
          "p_enc"_a = 1.0,
          R"doc(The posterior summary at (b, y): a dict with "mean" (E[X|b,y], units of X), "variance"
(Var[X|b,y], units of X^2), "log_evidence" (log of the joint density p(b, y)) and "cells"
(cells summed, int). Arguments as for decode(); floats/ints for scalars, else ndarrays.
)doc")
      .def_property_readonly(
          "alpha", [](const simulate::ModuloController& c) { return c.encoder().alpha(); })
      .def_property_readonly("beta",
                             [](const simulate::ModuloController& c) { return c.encoder().beta(); })
      .def_property_readonly(
          "delta", [](const simulate::ModuloController& c) { return c.encoder().delta(); })
      .def_property_readonly("representative",
                             [](const simulate::ModuloController& c) {
                               return to_string(c.encoder().representative());
                             })
      .def_property_readonly("snr", &simulate::ModuloController::snr, "channel SNR (linear)")
      .def_property_readonly(
          "snr_db", [](const simulate::ModuloController& c) { return to_db(c.snr()); },
          "channel SNR in dB")
      .def("__repr__", [](const simulate::ModuloController& c) {
        const ModuloEncoder& e = c.encoder();
        return "ModuloController(alpha=" + format_number(e.alpha()) +
               ", beta=" + format_number(e.beta()) + ", delta=" + format_number(e.delta()) +
               ", snr=" + format_number(c.snr()) + ", representative='" +
               to_string(e.representative()) + "')";
      });

  py::class_<simulate::LinearSensor>(
      m, "LinearSensor",
      R"doc(The sensor of the linear code: A = x / sqrt(p_enc) (Scheme 2: x the controller's prediction
error, p_enc = P_{t|t-1}; Schemes 4-5: x the state, p_enc = P_{X_t}). No parameters.
)doc")
      .def(py::init<>())
      .def(
          "encode",
          [](const simulate::LinearSensor& self, const py::object& x, const py::object& p_enc) {
            return elementwise(
                {{"x", x}, {"p_enc", p_enc}}, [&](auto... v) { return self.encode(v...); }, light);
          },
          "x"_a, "p_enc"_a = 1.0, R"doc(The channel input A = x / sqrt(p_enc).

x      the value to send (units of X)
p_enc  the normalization power P_enc > 0 (units of X^2)
Broadcasts; a float for scalars, else an ndarray.
)doc")
      .def("__repr__", [](const simulate::LinearSensor&) { return std::string("LinearSensor()"); });

  py::class_<simulate::LinearController>(
      m, "LinearController",
      R"doc(The controller of the linear code: the linear MMSE estimate of X from B = X/sqrt(p_enc) + N
(N ~ N(0, 1/SNR)) and Y = X + Z (Z ~ N(0, pz)) with prior N(prior_mean, prior_variance).

LinearController(snr_db=None, *, snr=None)
  snr_db  channel SNR in dB (or snr: linear)
)doc")
      .def(py::init([](const py::object& snr_db, const py::object& snr) {
             return make_controller<simulate::LinearController>("LinearController", snr_db, snr);
           }),
           "snr_db"_a = py::none(), py::kw_only(), "snr"_a = py::none())
      .def(
          "decode", &decode<simulate::LinearController>, "b"_a, "y"_a, "prior_mean"_a = 0.0,
          "prior_variance"_a = 1.0, "pz"_a = 1.0, "p_enc"_a = 1.0,
          R"doc(E[X | B = b, Y = y] = P_post (prior_mean/prior_variance + y/pz + b SNR/sqrt(p_enc)).

b (channel units), y, prior_mean (units of X), prior_variance, pz, p_enc (> 0, units of X^2).
Broadcasts; a float for scalars, else an ndarray.
)doc")
      .def(
          "filtered_variance",
          [](const simulate::LinearController& self, const py::object& prior_variance,
             const py::object& pz, const py::object& p_enc) {
            return elementwise(
                {{"prior_variance", prior_variance}, {"pz", pz}, {"p_enc", p_enc}},
                [&](auto... v) { return self.filtered_variance(v...); }, light);
          },
          "prior_variance"_a = 1.0, "pz"_a = 1.0, "p_enc"_a = 1.0,
          R"doc(The decoder's MSE P_post = 1/(1/prior_variance + 1/pz + SNR/p_enc) (units of X^2). Broadcasts.
)doc")
      .def_property_readonly("snr", &simulate::LinearController::snr, "channel SNR (linear)")
      .def_property_readonly(
          "snr_db", [](const simulate::LinearController& c) { return to_db(c.snr()); },
          "channel SNR in dB")
      .def("__repr__", [](const simulate::LinearController& c) {
        return "LinearController(snr=" + format_number(c.snr()) + ")";
      });

  py::class_<simulate::TwoSidedSensor>(
      m, "TwoSidedSensor",
      R"doc(The sensor of Scheme 1 (two-sided SI, the benchmark): it also sees the SI y and the
controller's prior N(prior_mean, prior_variance), and sends the innovation of x given both at
unit power; everything is jointly Gaussian. No parameters.
)doc")
      .def(py::init<>())
      .def(
          "encode",
          [](const simulate::TwoSidedSensor& self, const py::object& x, const py::object& y,
             const py::object& prior_mean, const py::object& prior_variance, const py::object& pz) {
            return elementwise<5>(
                two_sided_inputs("x", x, y, prior_mean, prior_variance, pz),
                [&](auto... v) { return self.encode(v...); }, light);
          },
          "x"_a, "y"_a, "prior_mean"_a = 0.0, "prior_variance"_a = 1.0, "pz"_a = 1.0,
          R"doc(A = (x - mu - rho (y - mu)) / sqrt(pz || v), rho = v/(v + pz), mu = prior_mean,
v = prior_variance, a||b = ab/(a+b).

x, y, prior_mean in units of X; prior_variance, pz > 0 in units of X^2. Broadcasts.
)doc")
      .def("__repr__",
           [](const simulate::TwoSidedSensor&) { return std::string("TwoSidedSensor()"); });

  py::class_<simulate::TwoSidedController>(
      m, "TwoSidedController",
      R"doc(The controller of Scheme 1 (two-sided SI): E[X | B, Y] is linear.

TwoSidedController(snr_db=None, *, snr=None)
  snr_db  channel SNR in dB (or snr: linear)
)doc")
      .def(py::init([](const py::object& snr_db, const py::object& snr) {
             return make_controller<simulate::TwoSidedController>("TwoSidedController", snr_db,
                                                                  snr);
           }),
           "snr_db"_a = py::none(), py::kw_only(), "snr"_a = py::none())
      .def(
          "decode",
          [](const simulate::TwoSidedController& self, const py::object& b, const py::object& y,
             const py::object& prior_mean, const py::object& prior_variance, const py::object& pz) {
            return elementwise<5>(
                two_sided_inputs("b", b, y, prior_mean, prior_variance, pz),
                [&](auto... v) { return self.decode(v...); }, light);
          },
          "b"_a, "y"_a, "prior_mean"_a = 0.0, "prior_variance"_a = 1.0, "pz"_a = 1.0,
          R"doc(E[X | B = b, Y = y] = mu + rho (y - mu) + sqrt(pz || v) b / (1 + 1/SNR).

b (channel units), y, prior_mean (units of X), prior_variance, pz (> 0, units of X^2).
Broadcasts; a float for scalars, else an ndarray.
)doc")
      .def(
          "filtered_variance",
          [](const simulate::TwoSidedController& self, const py::object& prior_variance,
             const py::object& pz) {
            return elementwise(
                {{"prior_variance", prior_variance}, {"pz", pz}},
                [&](auto... v) { return self.filtered_variance(v...); }, light);
          },
          "prior_variance"_a = 1.0, "pz"_a = 1.0,
          R"doc(The decoder's MSE (pz || prior_variance) / (1 + SNR) (units of X^2). Broadcasts.
)doc")
      .def_property_readonly("snr", &simulate::TwoSidedController::snr, "channel SNR (linear)")
      .def_property_readonly(
          "snr_db", [](const simulate::TwoSidedController& c) { return to_db(c.snr()); },
          "channel SNR in dB")
      .def("__repr__", [](const simulate::TwoSidedController& c) {
        return "TwoSidedController(snr=" + format_number(c.snr()) + ")";
      });
}

}  // namespace

void bind(py::module_& m) {
  m.doc() =
      R"doc(modjscc: optimized modulo JSCC encoders with receiver side information (SI), and LQG
control-cost bounds, vectorized over numpy arrays.

The modulo encoder is f(x) = alpha*(x - [x]_Delta) + beta*[x]_Delta on the normalized source
Xn = X/sqrt(P_X); the decoder is the exact MMSE estimate E[X | B, Y] with SI Y = X + Z,
Z ~ N(0, P_Z), and channel B = f(Xn) + N, N ~ N(0, 1/SNR).

Units and conventions
  snr_db          channel SNR in dB, converted with 10^(snr_db/10) (modjscc::from_db, as the
                  command-line tool); functions that take snr_db also take snr= (linear)
  px, pz          source and SI noise powers (linear, any common unit)
  si_correlation  SI as a correlation rho_c in (0, 1) with the normalized source:
                  P_Z = P_X (1 - rho_c^2)/rho_c^2 (give pz or si_correlation, not both)
  delta           cell width Delta in units of the normalized source
  representative  "lattice" (t_k = k*Delta, the paper's formula, the default) or "centroid"
                  (the Gaussian centroid of the cell, the authors' code)
  SDRs, powers    linear power ratios (sdr_db fields are in dB)

Numeric arguments broadcast against each other as in numpy: scalars give Python floats
(ints, bools, strs where the field is one), arrays give ndarrays of the broadcast shape. The
work runs in C++ without the GIL. Every result equals, bit for bit, what the command-line tool
`modjscc` prints for the same input (with --json, 17 significant digits).

Errors: a parameter outside its valid range raises InvalidParameter (a ValueError) whose
message names the parameter, e.g. "delta = -1 is outside the valid range (0, inf)"; other bad
values (an unknown representative, incompatible shapes) raise ValueError;
OutsideSupportedRange and NoSteadyState (both ValueErrors) report input the numerics cannot
serve and control setups without a finite steady-state cost. Missing or conflicting
arguments (e.g. both pz and si_correlation) raise TypeError, non-numeric ones TypeError.
)doc";
  m.attr("__version__") = MODJSCC_VERSION;
  m.attr("REPRESENTATIVES") = py::make_tuple("lattice", "centroid");
  register_exceptions(m);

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
      "from_db", [](const py::object& db) { return db_conversion(db, "snr_db", false); }, "db"_a,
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

snr_db              channel SNR in dB (or snr=: linear)
px                  source power P_X > 0 (linear)
pz                  SI noise power P_Z > 0 (linear, same unit as px), or instead
si_correlation      rho_c in (0, 1): P_Z = px (1 - rho_c^2)/rho_c^2
alpha, beta, delta  the encoder (required; delta > 0 in units of the normalized source)
representative      "lattice" or "centroid"
normalize           rescale (alpha, beta) to E[A^2] = 1 first (--normalize)
relative_tolerance  requested relative accuracy of the SDR (--relative-tolerance, >= 1e-14)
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
      "snr"_a = py::none(),
      R"doc(The modulo encoder (alpha, beta, Delta) of highest SDR under E[A^2] <= 1 with the exact MMSE
decoder (global search, then local polish): `modjscc optimize --json`, bit for bit.

snr_db          channel SNR in dB (or snr=: linear)
px              source power P_X > 0
pz              SI noise power P_Z > 0, or instead si_correlation rho_c in (0, 1)
representative  "lattice" or "centroid"
Returns a dict with the keys of `modjscc optimize --json`: snr_db, px, pz, representative,
alpha, beta (>= 0), delta, power (E[A^2]), sdr (linear), sdr_db, sdr_linear, sdr_two_sided,
evaluations, status ("converged", "roundoff_limited", "max_evaluations" or "failed"), plus
sdr_error_estimate, message and seconds (wall clock). Floats/ints/strs for scalar input;
ndarrays of the broadcast shape for arrays (one search per element, in C order). A failed
search is reported in status and message, not raised. About 0.1-1 s per element.
)doc");

  m.def("table", &table, "snr_db"_a, "px_over_pz_db"_a, "representative"_a = "lattice",
        py::kw_only(), "path"_a = py::none(),
        R"doc(The optimized unit-power encoder interpolated from the shipped coefficient table
(optimize::CoefficientTable::shipped(representative).at(snr_db, px_over_pz_db)).

snr_db          channel SNR in dB, inside the table's grid
px_over_pz_db   SI quality P_X/P_Z in dB, inside the table's grid
representative  "lattice" or "centroid" (which shipped table)
path            a CSV written by `modjscc table` to use instead of the shipped one
Returns (alpha, beta, delta): floats for scalars, else ndarrays of the broadcast shape.
The shipped tables are found in $MODJSCC_DATA_DIR, the installed data folder or the source
tree, and loaded once per process.
)doc");

  m.def(
      "table_grid", &table_grid, "representative"_a = "lattice", py::kw_only(),
      "path"_a = py::none(),
      R"doc(The grid of a coefficient table: a dict with "snr_db" and "px_over_pz_db" (ndarrays, dB)
and "representative". Arguments as for table().
)doc");

  m.def(
      "posterior_mean", &posterior_mean, "b"_a, "y"_a, "alpha"_a, "beta"_a, "delta"_a, "snr_db"_a,
      "prior_mean"_a = 0.0, "prior_variance"_a = 1.0, "pz"_a = 1.0, "p_enc"_a = 1.0,
      "representative"_a = "lattice",
      R"doc(E[X | B = b, Y = y], the exact MMSE estimate (quadrature::ModuloPosterior; the same value, bit
for bit, as simulate::ModuloController::decode), for prior X ~ N(prior_mean, prior_variance),
SI Y = X + Z with Z ~ N(0, pz) and channel B = f(X/sqrt(p_enc)) + N, N ~ N(0, 1/SNR).

b                   channel output (channel-input units)
y                   side information (units of X)
alpha, beta, delta  the encoder (delta in units of the normalized source X/sqrt(p_enc))
snr_db              channel SNR in dB
prior_mean          prior mean of X (units of X)
prior_variance      prior variance of X (> 0, units of X^2)
pz                  SI noise power P_Z (> 0, units of X^2)
p_enc               encoder normalization power P_enc (> 0, units of X^2)
representative      "lattice" or "centroid"
Returns E[X|b,y] in units of X: a float for scalars, else an ndarray. Every numeric argument
broadcasts; the decoder is rebuilt only where (alpha, beta, delta) change between
consecutive elements, so fixed coefficients cost nothing extra.
)doc");

  m.def("posterior_moments", &posterior_moments, "b"_a, "y"_a, "alpha"_a, "beta"_a, "delta"_a,
        "snr_db"_a, "prior_mean"_a = 0.0, "prior_variance"_a = 1.0, "pz"_a = 1.0, "p_enc"_a = 1.0,
        "representative"_a = "lattice",
        R"doc(The posterior summary at (b, y), arguments as for posterior_mean(): a dict with "mean"
(E[X|b,y], units of X), "variance" (Var[X|b,y], units of X^2), "log_evidence" (log p(b, y))
and "cells" (cells summed, int). Floats/ints for scalars, else ndarrays.
)doc");

  m.def(
      "bounds", &bounds, "lambda_"_a = 2.0, "sigma_w2"_a = 1.0, "snr_db"_a = 6.0, "q"_a = 5.0,
      "r"_a = 1.0, "sigma_z2"_a = py::none(), "si_correlation"_a = py::none(),
      "alpha"_a = py::none(), "beta"_a = py::none(), "delta"_a = py::none(),
      "representative"_a = "lattice", "normalize"_a = false,
      R"doc(Steady-state LQG costs over the AWGN channel with SI at the controller: Scheme 1 (two-sided
SI, the Theorem 2 lower bound), Scheme 2 (linear) and Scheme 3 (modulo, Theorem 1; the
coefficients optimized jointly with rho_inf unless given): `modjscc bounds --json`, bit for
bit. Defaults are the paper's Fig. 3 setup.

lambda_             plant gain lambda (`lambda` is a Python keyword)
sigma_w2            process noise variance sigma_W^2 > 0
snr_db              channel SNR in dB
q, r                cost weights q >= 0, r > 0
sigma_z2            SI sensor noise variance sigma_Z^2 > 0 (the paper's text: the SI ratio
                    moves with P), or instead
si_correlation      SI as a fixed correlation rho_c in (0, 1) with the normalized innovation
                    (the authors' code); 0.9 when neither is given
alpha, beta, delta  given modulo coefficients (all three or none: optimized if none); they
                    must have E[A^2] <= 1 unless normalize=True rescales them to E[A^2] = 1
representative      "lattice" or "centroid"
Returns the dict of `modjscc bounds --json`: "S", "L" (Riccati), "two_sided", "linear" and
"modulo" (dicts of P, rho, sdr, cost; the modulo one also alpha, beta, delta, power and
representative, optimized_for_P, coupling_gap, optimizations, message), "impossibility"
(Theorem 2's J) and "achievable" (Theorem 1's J), plus "si_model" and "optimized". Numeric
arguments broadcast (values become ndarrays). Raises NoSteadyState when a scheme has no
finite cost. The optimized case takes seconds per element.
)doc");

  m.def(
      "simulate", &simulate_loop, "scheme"_a, "lambda_"_a = 2.0, "sigma_w2"_a = 1.0,
      "snr_db"_a = 6.0, "q"_a = 5.0, "r"_a = 1.0, "sigma_z2"_a = py::none(),
      "si_correlation"_a = py::none(), "alpha"_a = py::none(), "beta"_a = py::none(),
      "delta"_a = py::none(), "representative"_a = "lattice", "normalize"_a = false,
      "encoder"_a = "modulo", "scaling"_a = "worst", "l_range"_a = py::make_tuple(1.0 / 3, 3.0),
      "reference"_a = 10.0, "r_range"_a = py::make_tuple(1.0 / 3, 3.0), "mse_update"_a = "sdr",
      "decoder_prior"_a = "prediction", "runs"_a = 1024, "horizon"_a = 100, "seed"_a = 1,
      R"doc(Closed-loop Monte Carlo of Schemes 1-5 (simulate::simulate_closed_loop): the running average
cost Jbar_t over independent runs, as `modjscc simulate` (its CSV rows, bit for bit). Scalar
arguments only (one simulation per call); OpenMP threads over runs, results independent of
the thread count.

scheme          "two-sided" (Scheme 1), "linear" (2), "modulo" (3), "uncertain" (4: no
                control knowledge at the sensor) or "tracking" (5: integral action);
                underscores work for dashes
lambda_, sigma_w2, snr_db (dB), q, r, sigma_z2 | si_correlation, representative
                the control setup and SI model, as for bounds()
alpha, beta, delta, normalize
                given modulo coefficients (else the steady-state optimum is computed)
encoder         Schemes 4-5: "modulo", "linear" or (tracking only) "two-sided"
scaling         Schemes 4-5: "worst" (L_t = L_min, R_t = R_max) or "random"
l_range         Schemes 4-5: the sensor's range of L_t as factors (low, high) of the true L_t
                (or the CLI's text "1/3,3")
reference       Scheme 5: the reference R_t
r_range         Scheme 5: the sensor's range of R_t as factors (low, high)
mse_update      Scheme 3's P_{t|t}: "sdr" or "authors" (linear MSE lowered by 1 dB)
decoder_prior   Schemes 4-5: "prediction" or "authors" (N(0, P_X))
runs, horizon   R in [2, 2^24] runs of T in [1, 100000] steps
seed            seed of all random streams
Returns a dict: "t" (1..T), "cost_mean", "cost_stderr" (ndarrays), "predicted_cost" (ndarray,
or None where there is no deterministic prediction), "prediction" (what it is), and
"channel_power", "scheme", "runs", "horizon", "seed", "si_model", and the encoder's "alpha",
"beta", "delta", "representative" when the modulo code runs.
)doc");

  bind_codecs(m);
}

}  // namespace modjscc::python

PYBIND11_MODULE(modjscc, m) {
  modjscc::python::bind(m);
}
