#include "modjscc/optimize/encoder_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <vector>

#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/power.hpp"
#include "modjscc/quadrature/sdr.hpp"

// How the optimum is searched
// ---------------------------
// The power constraint is active at the optimum (scaling (alpha, beta) up never lowers the
// SDR), and E[A^2] is a quadratic form in (alpha, beta) for fixed Delta. So the search runs on
// the unit-power surface: (alpha, beta) = r (cos theta, sin theta) with r = 1/sqrt(E[A^2] of the
// direction), theta in [0, pi] (sin theta >= 0 is the canonical beta >= 0; theta and
// theta + pi give the same SDR), and log Delta. That leaves a 2-D box with no constraint.
//  * Global stage, NLopt GN_DIRECT_L: the landscape has a few separated basins (pure modulo
//    near theta = pi/2, hybrids with alpha != 0, the linear ridge theta = pi/4 where Delta does
//    not matter); DIRECT's deterministic box subdivision finds them in a 2-D box without a
//    random seed, and its locally biased variant spends the budget near the best boxes. It
//    runs on a cheaper SDR (1e-6), which is plenty to rank basins.
//  * Local polish, NLopt LN_BOBYQA: the SDR is smooth in (theta, log Delta) inside a basin but
//    its gradient is not available; BOBYQA's quadratic models converge fast on such a function,
//    within the bounds of the box. It runs on the accurate SDR, from the best few distinct
//    points of the global stage.
// The objective keeps the best point it has seen (NLopt's returned x is not always its best)
// and traps every exception (NLopt 2.7 would turn it into a bare "nlopt failure").

namespace modjscc::optimize {

std::string to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::converged:
      return "converged";
    case SearchStatus::roundoff_limited:
      return "roundoff_limited";
    case SearchStatus::max_evaluations:
      return "max_evaluations";
    case SearchStatus::search_bound:
      return "search_bound";
    case SearchStatus::failed:
      break;
  }
  return "failed";
}

namespace {

constexpr double pi = 3.14159265358979323846;

struct Point {
  double theta, log_delta;
};

struct Evaluated {
  Point point;
  double log_sdr = -std::numeric_limits<double>::infinity();
};

// log SDR on the unit-power surface, with a record of every point and the best one.
class UnitPowerObjective {
 public:
  UnitPowerObjective(const Setting& setting, const EncoderSearchOptions& options)
      : setting_(setting), options_(options) {}

  const EncoderSearchOptions& options() const { return options_; }

  ModuloEncoder direction_at(Point p) const {
    return ModuloEncoder(std::cos(p.theta), std::sin(p.theta), std::exp(p.log_delta),
                         options_.representative);
  }

  double operator()(Point p, double tolerance) {
    quadrature::SdrOptions sdr_options;
    sdr_options.relative_tolerance = tolerance;
    sdr_options.parallel = options_.parallel;
    ++evaluations_;
    // A pure quantizer (beta = 0) whose central cell holds the whole source sends nothing at
    // any power: the decoder has the SI alone.
    // Directions of almost no power (needing a gain beyond the encoder's 1e6) send almost
    // nothing too: the SI alone is their value.
    const ModuloEncoder direction = direction_at(p);
    const double power = quadrature::encoder_power(direction);
    const double si_alone = std::log(1 + 1 / setting_.si_noise_ratio());
    double value = si_alone;
    if (power * ModuloEncoder::max_coefficient * ModuloEncoder::max_coefficient > 1) {
      try {
        value = std::log(
            quadrature::sdr_modulo(direction.scaled(1.0 / std::sqrt(power)), setting_, sdr_options)
                .sdr);
      } catch (const outside_supported_range&) {
        value = -1;  // more cells in play than the engine integrates: below any real SDR
      }
    }
    history_.push_back({p, value});
    if (value > best_.log_sdr) best_ = {p, value};
    return value;
  }

  long evaluations() const { return evaluations_; }
  const Evaluated& best() const { return best_; }
  void reset_best() { best_ = Evaluated{}; }
  const std::vector<Evaluated>& history() const { return history_; }

 private:
  Setting setting_;
  EncoderSearchOptions options_;
  long evaluations_ = 0;
  Evaluated best_;
  std::vector<Evaluated> history_;
};

// One NLopt run over the box, maximizing the objective at `tolerance`. Exceptions from the
// objective are kept and NLopt is stopped; its own failures become the returned status.
struct StageOutcome {
  SearchStatus status = SearchStatus::converged;
  std::string message;
};

StageOutcome run_stage(nlopt::algorithm algorithm, UnitPowerObjective& objective, Point start,
                       double tolerance, int evaluations, const EncoderSearchOptions& options) {
  nlopt::opt opt(algorithm, 2);
  opt.set_lower_bounds({0.0, std::log(objective.options().min_delta)});
  opt.set_upper_bounds({pi, std::log(options.max_delta)});
  opt.set_maxeval(evaluations);
  struct Context {
    UnitPowerObjective* objective;
    double tolerance;
    std::exception_ptr error;
    nlopt::opt* opt;
  } context{&objective, tolerance, nullptr, &opt};
  opt.set_max_objective(
      [](unsigned, const double* x, double*, void* data) {
        auto* c = static_cast<Context*>(data);
        try {
          return (*c->objective)({x[0], x[1]}, c->tolerance);
        } catch (...) {
          c->error = std::current_exception();
          c->opt->force_stop();
          return 0.0;
        }
      },
      &context);
  if (algorithm == nlopt::GN_DIRECT_L) {
    opt.set_ftol_abs(tolerance);
  } else {
    // log SDR is accurate to ~tolerance, so steps that gain less are noise; near the optimum
    // log SDR is quadratic in x, so x to 1e-6 leaves it within ~1e-12 of the peak.
    opt.set_ftol_abs(tolerance);
    opt.set_xtol_abs({1e-6, 1e-6});
    opt.set_initial_step({0.01, 0.02});  // the leaders lie close to their peaks
  }
  std::vector<double> x{start.theta, start.log_delta};
  double value = 0;
  StageOutcome outcome;
  try {
    const nlopt::result result = opt.optimize(x, value);
    if (result == nlopt::MAXEVAL_REACHED) {
      outcome.status = SearchStatus::max_evaluations;
      outcome.message = "the evaluation budget of a stage ran out";
    }
  } catch (const nlopt::roundoff_limited&) {
    outcome.status = SearchStatus::roundoff_limited;
    outcome.message = "the polish stopped on roundoff at its best point";
  } catch (const std::exception& e) {
    outcome.status = SearchStatus::failed;
    outcome.message = std::string("NLopt: ") + e.what();
  }
  if (context.error) {
    outcome.status = SearchStatus::failed;
    try {
      std::rethrow_exception(context.error);
    } catch (const std::exception& e) {
      outcome.message = std::string("SDR evaluation failed: ") + e.what();
    } catch (...) {
      outcome.message = "SDR evaluation failed";
    }
  }
  return outcome;
}

// The best points of the global stage that lie in different places of the box, best first.
std::vector<Point> distinct_leaders(std::vector<Evaluated> history, std::size_t count) {
  std::stable_sort(history.begin(), history.end(),
                   [](const Evaluated& a, const Evaluated& b) { return a.log_sdr > b.log_sdr; });
  std::vector<Point> leaders;
  for (const Evaluated& e : history) {
    bool distinct = true;
    for (const Point& p : leaders)
      distinct = distinct && (std::abs(e.point.theta - p.theta) > 0.02 ||
                              std::abs(e.point.log_delta - p.log_delta) > 0.05);
    if (distinct) leaders.push_back(e.point);
    if (leaders.size() == count) break;
  }
  return leaders;
}

void validate(const EncoderSearchOptions& options) {
  if (!std::isnan(options.min_delta)) require_positive("min_delta", options.min_delta);
  require_open_interval("max_delta", options.max_delta,
                        std::isnan(options.min_delta) ? 0.1 : options.min_delta, 1e6);
  if (options.global_evaluations < 10)
    throw invalid_parameter("global_evaluations", options.global_evaluations, "[10, inf)");
  if (options.polish_starts < 1)
    throw invalid_parameter("polish_starts", options.polish_starts, "[1, inf)");
  if (options.local_evaluations < 10)
    throw invalid_parameter("local_evaluations", options.local_evaluations, "[10, inf)");
  require_open_interval("search_tolerance", options.search_tolerance, 1e-13, 1e-2);
  require_open_interval("polish_tolerance", options.polish_tolerance, 1e-13, 1e-2);
  require_open_interval("final_tolerance", options.final_tolerance, 1e-13, 1e-2);
}

// The global stage ranked points on a cheaper SDR: polishes the leaders on the accurate one.
// Returns the outcome of the polish that found the best point (or the first that failed).
StageOutcome polish_leaders(UnitPowerObjective& objective, const EncoderSearchOptions& options) {
  const std::vector<Evaluated> global = objective.history();
  objective.reset_best();
  StageOutcome best_outcome;
  const std::vector<Point> leaders =
      distinct_leaders(global, static_cast<std::size_t>(options.polish_starts));
  // Near pure modulo (theta = pi/2) the SDR has two ridges, alpha > 0 and alpha < 0, whose
  // peaks differ by up to 1e-4 at high SNR and sit nearly mirrored in alpha: once the
  // leaders are polished, the mirror of the best point starts one more polish.
  for (std::size_t k = 0; k <= leaders.size(); ++k) {
    const Point best = objective.best().point;
    if (k == leaders.size() && std::abs(pi - 2 * best.theta) < 1e-3) break;  // its own mirror
    const Point start = k < leaders.size() ? leaders[k] : Point{pi - best.theta, best.log_delta};
    const double before = objective.best().log_sdr;
    const StageOutcome polish =
        run_stage(nlopt::LN_BOBYQA, objective, start, options.polish_tolerance,
                  options.local_evaluations, options);
    if (polish.status == SearchStatus::failed) return polish;
    if (objective.best().log_sdr > before) best_outcome = polish;  // its status is the result's
  }
  return best_outcome;
}

// The best point found, at unit power with beta >= 0, and its SDR to the final tolerance.
void report_best(const UnitPowerObjective& objective, const Setting& setting,
                 const EncoderSearchOptions& options, EncoderSearchResult& result) {
  const ModuloEncoder encoder =
      quadrature::scaled_to_unit_power(objective.direction_at(objective.best().point));
  const bool flip = encoder.beta() < 0 || (encoder.beta() == 0 && encoder.alpha() < 0);
  result.alpha = flip ? -encoder.alpha() : encoder.alpha();
  result.beta = flip ? -encoder.beta() : encoder.beta();
  result.delta = encoder.delta();
  result.power = quadrature::encoder_power(encoder);
  quadrature::SdrOptions accurate;
  accurate.relative_tolerance = options.final_tolerance;
  accurate.parallel = options.parallel;
  const auto sdr = quadrature::sdr_modulo(result.encoder(), setting, accurate);
  result.sdr = sdr.sdr;
  result.sdr_error_estimate = sdr.error_estimate;
}

// Where no modulo encoder beats the linear scheme by more than the SDR's accuracy (weak SI or
// low SNR: the search ends on the ridge alpha = beta or at a cell wider than the source), the
// result is the linear scheme itself, stated plainly rather than as an odd-looking Delta.
void prefer_linear_when_no_better(const Setting& setting, const EncoderSearchOptions& options,
                                  EncoderSearchResult& result) {
  const double linear = sdr_linear(setting);
  if (result.status == SearchStatus::failed ||
      result.sdr > linear * (1 + options.final_tolerance) + result.sdr_error_estimate)
    return;
  result.alpha = result.beta = 1.0;
  result.delta = options.max_delta;
  result.power = quadrature::encoder_power(result.encoder());
  result.sdr = linear;
  result.sdr_error_estimate = 0;
  result.message = "no modulo encoder beats the linear scheme here: it is the optimum";
}

// A best point on the lower Delta bound may have a better one beyond it: the status says so.
void flag_search_bound(const EncoderSearchOptions& options, EncoderSearchResult& result) {
  if (result.status == SearchStatus::failed || result.alpha == result.beta ||
      result.delta > options.min_delta * (1 + 1e-6))
    return;
  result.status = SearchStatus::search_bound;
  result.message = "the best point lies on the search's lower bound Delta = " +
                   format_number(options.min_delta) +
                   ": a smaller Delta may do better (set EncoderSearchOptions::min_delta)";
}

}  // namespace

double search_min_delta(const Setting& setting, const EncoderSearchOptions& options) {
  if (!std::isnan(options.min_delta)) return options.min_delta;
  return std::max(1e-4, std::min(0.1, 4 * std::sqrt(setting.si_noise_ratio())));
}

namespace {

EncoderSearchResult search(const Setting& setting, const EncoderSearchOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  nlopt::srand(20261213);  // DIRECT-L and BOBYQA draw no random numbers; seeded all the same

  UnitPowerObjective objective(setting, options);
  const Point centre{0.5 * pi, 0.5 * (std::log(options.min_delta) + std::log(options.max_delta))};
  StageOutcome outcome = run_stage(nlopt::GN_DIRECT_L, objective, centre, options.search_tolerance,
                                   options.global_evaluations, options);
  if (outcome.status != SearchStatus::failed) outcome = polish_leaders(objective, options);
  EncoderSearchResult result;
  result.representative = options.representative;
  result.status = outcome.status;
  result.message = outcome.message;
  if (std::isfinite(objective.best().log_sdr)) {
    report_best(objective, setting, options, result);
  } else if (result.status != SearchStatus::failed) {
    result.status = SearchStatus::failed;
    result.message = "no point was evaluated";
  }
  prefer_linear_when_no_better(setting, options, result);
  flag_search_bound(options, result);
  if (result.message.empty()) result.message = "the local polish met its tolerances";
  result.evaluations = objective.evaluations() + 1;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace

EncoderSearchResult optimize_encoder(const Setting& setting, const EncoderSearchOptions& options) {
  validate(options);
  EncoderSearchOptions resolved = options;
  resolved.min_delta = search_min_delta(setting, options);
  if (!(resolved.min_delta < resolved.max_delta))
    throw invalid_parameter("min_delta", resolved.min_delta,
                            "(0, " + format_number(resolved.max_delta) + ")");
  return search(setting, resolved);
}

}  // namespace modjscc::optimize
