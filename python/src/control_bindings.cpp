// bounds and simulate: the control jobs.

#include <pybind11/numpy.h>

#include <vector>

#include "arguments.hpp"
#include "bindings.hpp"
#include "modjscc/api/bounds_job.hpp"
#include "modjscc/api/horizon_job.hpp"
#include "modjscc/api/simulate_job.hpp"
#include "reports.hpp"

namespace modjscc::python {
namespace {

using namespace pybind11::literals;

py::object bounds(const py::object& lambda, const py::object& sigma_w2, const py::object& snr_db,
                  const py::object& q, const py::object& r, const py::object& sigma_z2,
                  const py::object& si_correlation, const py::object& alpha, const py::object& beta,
                  const py::object& delta, const py::object& representative,
                  const py::object& normalize) {
  using R = api::BoundsRequest;
  api::BoundsRequest base;
  base.coefficients.representative = representative_argument(representative);
  base.coefficients.normalize = bool_argument("normalize", normalize);
  const RequestBroadcast<R, 10> in({{
      {"lambda_", lambda, [](R& b, double v) { b.control.lambda = v; }},
      {"sigma_w2", sigma_w2, [](R& b, double v) { b.control.sigma_w2 = v; }},
      {"snr_db", snr_db, [](R& b, double v) { b.control.snr_db = v; }},
      {"q", q, [](R& b, double v) { b.control.q = v; }},
      {"r", r, [](R& b, double v) { b.control.r = v; }},
      {"sigma_z2", sigma_z2, [](R& b, double v) { b.control.sigma_z2 = v; }},
      {"si_correlation", si_correlation, [](R& b, double v) { b.control.si_correlation = v; }},
      {"alpha", alpha, [](R& b, double v) { b.coefficients.alpha = v; }},
      {"beta", beta, [](R& b, double v) { b.coefficients.beta = v; }},
      {"delta", delta, [](R& b, double v) { b.coefficients.delta = v; }},
  }});
  std::vector<api::Json> reports(in.broadcast().size());
  in.for_each(
      base,
      [&](std::size_t i, const R& request) {
        reports[i] = api::to_json(api::run_bounds(request), api::Detail::full);
      },
      check_signals_every_element);
  return report_columns(in.broadcast(), reports, {"representative", "optimized"});
}

// The control setup's keyword arguments of horizon() and simulate().
api::ControlRequest control_arguments(const py::object& lambda, const py::object& sigma_w2,
                                      const py::object& snr_db, const py::object& q,
                                      const py::object& r, const py::object& sigma_z2,
                                      const py::object& si_correlation) {
  return {real_argument("lambda_", lambda),
          real_argument("sigma_w2", sigma_w2),
          real_argument("snr_db", snr_db),
          real_argument("q", q),
          real_argument("r", r),
          optional_real("sigma_z2", sigma_z2),
          optional_real("si_correlation", si_correlation)};
}

py::object horizon(const py::object& horizon, const py::object& lambda, const py::object& sigma_w2,
                   const py::object& snr_db, const py::object& q, const py::object& r,
                   const py::object& sigma_z2, const py::object& si_correlation,
                   const py::object& representative, const py::object& schedule) {
  api::HorizonRequest request;
  request.control = control_arguments(lambda, sigma_w2, snr_db, q, r, sigma_z2, si_correlation);
  request.representative = representative_argument(representative);
  if (given(horizon)) request.horizon = integer_argument("horizon", horizon);
  request.schedule = api::parse_choice<optimize::CoefficientSchedule>(
      "schedule", text_argument("schedule", schedule));
  api::Json report;
  {
    py::gil_scoped_release release;
    report = api::to_json(api::run_horizon(request));
  }
  return to_python(report);
}

py::object run_without_gil(const api::SimulateRequest& request) {
  api::SimulationHooks hooks;
  hooks.progress = [](long, long) {  // Ctrl-C between blocks of runs
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  api::Json report;
  {
    py::gil_scoped_release release;
    report =
        api::to_json(api::run_simulation(api::plan_simulation(request), hooks), api::Detail::full);
  }
  return to_python(report);
}

// {name: value} -> the request's shortcut values as text (numbers in shortest round-trip form).
api::ShortcutValues shortcut_values(const py::object& given) {
  api::ShortcutValues values;
  if (given.is_none()) return values;
  if (!py::isinstance<py::dict>(given))
    throw invalid_parameter("shortcuts", py::str(py::repr(given)).cast<std::string>(),
                            "a dict {name: value}", "is not a dict");
  for (const auto& [key, value] : given.cast<py::dict>()) {
    const std::string name = py::str(key).cast<std::string>();
    values[name] = py::isinstance<py::str>(value) ? value.cast<std::string>()
                                                  : py::str(py::repr(value)).cast<std::string>();
  }
  return values;
}

py::object simulate_scheme(
    const py::object& scheme, const py::object& lambda, const py::object& sigma_w2,
    const py::object& snr_db, const py::object& q, const py::object& r, const py::object& sigma_z2,
    const py::object& si_correlation, const py::object& alpha, const py::object& beta,
    const py::object& delta, const py::object& representative, const py::object& normalize,
    const py::object& encoder, const py::object& scaling, const py::object& l_range,
    const py::object& control_weight_range, const py::object& reference, const py::object& r_range,
    const py::object& mse_update, const py::object& decoder_prior, const py::object& px_recursion,
    const py::object& shortcuts, const py::object& runs, const py::object& horizon,
    const py::object& seed, const py::object& target_stderr) {
  api::SimulateRequest request;
  request.scheme = optional_choice<simulate::Scheme>("scheme", scheme);
  request.control = control_arguments(lambda, sigma_w2, snr_db, q, r, sigma_z2, si_correlation);
  request.coefficients = {optional_real("alpha", alpha), optional_real("beta", beta),
                          optional_real("delta", delta), representative_argument(representative),
                          bool_argument("normalize", normalize)};
  request.encoder = optional_choice<simulate::SensorCode>("encoder", encoder);
  request.scaling = optional_choice<simulate::Scaling>("scaling", scaling);
  request.l_range = optional_range("l_range", l_range);
  request.control_weight_range = optional_range("control_weight_range", control_weight_range);
  request.reference = optional_real("reference", reference);
  request.r_range = optional_range("r_range", r_range);
  request.mse_update = optional_choice<simulate::MseUpdate>("mse_update", mse_update);
  request.decoder_prior = optional_choice<simulate::DecoderPrior>("decoder_prior", decoder_prior);
  request.px_recursion = optional_choice<simulate::PxRecursion>("px_recursion", px_recursion);
  request.shortcuts = shortcut_values(shortcuts);
  request.runs = integer_argument("runs", runs);
  request.horizon = integer_argument("horizon", horizon);
  request.seed = seed_argument(seed);
  request.target_stderr = optional_real("target_stderr", target_stderr);
  return run_without_gil(request);
}

}  // namespace

void init_control(py::module_& m) {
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
      "simulate", &simulate_scheme, "scheme"_a = py::none(), "lambda_"_a = 2.0, "sigma_w2"_a = 1.0,
      "snr_db"_a = 6.0, "q"_a = 5.0, "r"_a = 1.0, "sigma_z2"_a = py::none(),
      "si_correlation"_a = py::none(), "alpha"_a = py::none(), "beta"_a = py::none(),
      "delta"_a = py::none(), "representative"_a = "lattice", "normalize"_a = false,
      "encoder"_a = py::none(), "scaling"_a = py::none(), "l_range"_a = py::none(),
      "control_weight_range"_a = py::none(), "reference"_a = py::none(), "r_range"_a = py::none(),
      "mse_update"_a = py::none(), "decoder_prior"_a = py::none(), "px_recursion"_a = py::none(),
      "shortcuts"_a = py::none(), "runs"_a = 1024, "horizon"_a = 100, "seed"_a = 1,
      "target_stderr"_a = py::none(),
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
encoder         Schemes 4-5: "modulo" (default), "linear" or (tracking only) "two-sided"
scaling         Schemes 4-5 with the modulo or linear code: "worst" (default: L_t = L_min,
                R_t = R_max) or "random"
l_range         the same schemes: the sensor's range of L_t as factors (low, high) of the
                true L_t (or the CLI's text "1/3,3", the default)
control_weight_range
                the same schemes, instead of l_range: the sensor's gains lie between the LQR
                gains of the control weights r' = high (the worst case) and r' = low, as the
                authors' code for Figs. 4-5 derived them (e.g. (5/3, 15): r' in [q/3, 3q])
reference       Scheme 5: the reference R_t (10)
r_range         Scheme 5 with the modulo or linear code: the sensor's range of R_t as factors
                (low, high) (1/3, 3)
mse_update      Scheme 3's P_{t|t}: "sdr" (default) or "authors" (the linear MSE times
                10^(-1/20), i.e. lowered by 0.5 dB)
px_recursion    Schemes 4-5 with the modulo or linear code: the P_X the sensor scales by,
                "compound" (default: the paper's recursion from its own previous P_X),
                "current_step" (the assumed gain for this step only, from the true past) or
                "oracle" (the true E[X_t^2], a benchmark)
decoder_prior   Schemes 4-5 with the modulo or linear code: "prediction" (default) or
                "authors" (N(0, P_X))
shortcuts       the authors' shortcuts for Figs. 4-5 as a dict {name: value}, the names and
                values of the CLI's flags (`modjscc simulate --help`): first_state,
                si_noise, linear_mse_factor, modulo_mse, power_factor,
                reference_at_sensor, decoder_si, tracking_cost, eta_start, draw; e.g.
                {"si_noise": "state-power", "power_factor": 1.65}
                An option the scheme does not read raises ConflictingParameters.
runs, horizon   R in [2, 2^24] runs of T in [1, 100000] steps
seed            seed of all random streams
target_stderr   stop once the standard error of Jbar_T is at most this (> 0), checked every
                256 runs; runs is then the cap (the dict adds "max_runs", "target_stderr"
                and "target_met", and "runs" is the runs used)
Returns a dict: "t" (1..T), "cost_mean", "cost_stderr" (ndarrays), "predicted_cost" (ndarray,
or None where there is no deterministic prediction), "prediction" (what it is), and
"channel_power", "scheme", "runs", "horizon", "seed", "si_model", and the encoder's "alpha",
"beta", "delta", "representative" when the modulo code runs.
)doc");

  m.def("horizon", &horizon, "horizon"_a = py::none(), "lambda_"_a = 2.0, "sigma_w2"_a = 1.0,
        "snr_db"_a = 6.0, "q"_a = 5.0, "r"_a = 1.0, "sigma_z2"_a = py::none(),
        "si_correlation"_a = py::none(), "representative"_a = "lattice", "schedule"_a = "fixed",
        R"doc(Finite-horizon expected average costs Jbar_T, T = 1..horizon, of Schemes 1-3 from the
deterministic recursions (`modjscc horizon`, bit for bit), next to the steady-state levels.

horizon         the largest T, in [1, 20000] (required)
lambda_, sigma_w2, snr_db (dB), q, r, sigma_z2 | si_correlation, representative
                the control setup and SI model, as for bounds()
schedule        the modulo coefficients: "fixed" (the steady-state optimum) or "adaptive"
                (re-optimized for each step's SI ratio)
Returns a dict: "T" (1..horizon), "two_sided_cost", "linear_cost", "modulo_cost" (ndarrays),
"two_sided_steady_cost" and "linear_steady_cost" (J_inf, or None where there is none),
"si_model" and "description".
)doc");
}

}  // namespace modjscc::python
