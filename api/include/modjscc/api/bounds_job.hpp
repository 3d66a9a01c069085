#pragma once
/// \file
/// The `bounds` job: steady-state LQG costs of Scheme 1 (two-sided SI: Theorem 2's
/// impossibility bound), Scheme 2 (linear) and Scheme 3 (modulo: Theorem 1's cost, a Gaussian
/// approximation of the loop's estimation error, docs/control.md; with given coefficients or
/// coefficients optimized jointly with their fixed point).

#include "modjscc/api/control_sweep.hpp"
#include "modjscc/api/report.hpp"
#include "modjscc/api/setting_request.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/optimize/steady_state.hpp"

namespace modjscc::api {

struct BoundsRequest {
  ControlRequest control;
  CoefficientRequest coefficients;  ///< none given: optimized; its representative either way

  void validate() const;
};

struct BoundsReport {
  ControlSetup setup;
  SiModel si;
  RiccatiSolution riccati;
  SteadyState two_sided, linear;
  optimize::ModuloSteadyState modulo;
  bool optimized;  ///< the modulo coefficients were optimized (not given)
};

/// Validates and solves. Throws no_steady_state when a scheme has no finite cost.
BoundsReport run_bounds(const BoundsRequest& request);

/// The modulo coefficients of Scheme 3 at its steady state: given ones, or the optimum jointly
/// solved with the fixed point they produce.
optimize::ModuloSteadyState modulo_steady_state(const ControlSetup& setup, const SiModel& si,
                                                const CoefficientRequest& coefficients);

/// S, L, two_sided, linear, modulo (each with P, rho, sdr, cost; modulo also alpha, beta,
/// delta, power), impossibility, achievable. Full adds to modulo its representative,
/// optimized_for_P, coupling_gap, optimizations and message, and si_model and optimized at the
/// end.
Json to_json(const BoundsReport& report, Detail detail = Detail::standard);

/// The rows of a sweep of the request's control setup, one per point in point order: the
/// point's control_coordinates(), then flattened(to_json(run_bounds(point))) ("S", "L",
/// "two_sided.P", ..., "achievable"). Every point is validated before any work.
std::vector<Json> run_bounds_sweep(const BoundsRequest& request, const ControlSweep& sweep);

}  // namespace modjscc::api
