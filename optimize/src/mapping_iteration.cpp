#include "mapping_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/setting.hpp"

// How one iteration runs on the grids
// -----------------------------------
// Source grid x_i (step dx), SI grid y_j (step dy = r dx, r >= 1 so that the SI kernel keeps
// about eight nodes per sd), channel-output grid b_m (step about sd(N)/4). With p_i the prior
// weights and f_i the encoder:
//  * decoder: g(b_m, y_j) = sum_i p_i phi_Z(y_j - x_i) phi_N(b_m - f_i) x_i / (the same sum
//    without x_i), gathered per y_j over the x_i within 5 sd(Z) and the b_m within 5 sd(N) of
//    f_i; where nothing reaches, g is the mean given y alone, y / (1 + s2);
//  * distortion of sending a from x_i: D_i(a) = x_i^2 - 2 x_i E[G1(a, Y)] + E[G2(a, Y)], with
//    G1, G2 the channel-noise averages of g and g^2 along b and E over the SI given x_i;
//  * encoder: f_i = argmin_a D_i(a) + lambda a^2 over the b_m within max_amplitude, refined by
//    the parabola through the three nodes about the minimum; lambda is bisected (in log) so
//    that E[A^2] = sum_i p_i f_i^2 reaches 1, and the map is rescaled to exactly 1.
// Every loop over i or j writes its own entries, so OpenMP splits it without changing a bit.

namespace modjscc::optimize::detail {
namespace {

constexpr double kernel_reach = 5.0;

struct OutputGrid {
  double step = 0;
  int center = 0;     // node of b = 0
  int half_taps = 0;  // channel kernel half-width, in nodes
  int size() const { return 2 * center + 1; }
  int first_candidate() const { return half_taps; }
  int last_candidate() const { return size() - 1 - half_taps; }
  double b(int m) const { return (m - center) * step; }
};

OutputGrid output_grid(double sigma, const IterationOptions& options) {
  const double amplitude = options.max_amplitude;
  OutputGrid grid;
  grid.step =
      std::max(sigma / 4, 2 * (amplitude + kernel_reach * sigma) / (options.max_outputs - 1));
  grid.half_taps = static_cast<int>(std::ceil(kernel_reach * sigma / grid.step));
  grid.center = static_cast<int>(std::floor(amplitude / grid.step)) + grid.half_taps;
  return grid;
}

double prior_power(const std::vector<double>& prior, const std::vector<double>& f) {
  double power = 0;
  for (std::size_t i = 0; i < f.size(); ++i) power += prior[i] * f[i] * f[i];
  return power;
}

class Iteration {
 public:
  Iteration(const GridMap& start, double s2, const IterationOptions& options)
      : options_(options),
        dx_(start.dx),
        n_(static_cast<int>(start.values.size())),
        center_(n_ / 2),
        s2_(s2),
        sd_z_(std::sqrt(s2)) {
    ratio_ = std::max(1, static_cast<int>(std::floor(sd_z_ / (8 * dx_))));
    dy_ = ratio_ * dx_;
    taps_z_ = static_cast<int>(std::ceil(kernel_reach * sd_z_ / dy_)) + 1;
    y_center_ = center_ / ratio_ + 1 + taps_z_;
    prior_.resize(n_);
    double total = 0;
    for (int i = 0; i < n_; ++i) total += prior_[i] = std::exp(-0.5 * x(i) * x(i));
    for (double& p : prior_) p /= total;
    // SI weights per phase q of x_i, over the y nodes k = -taps..taps+1 about its base node.
    si_weights_.assign(ratio_, std::vector<double>(2 * taps_z_ + 2));
    for (int q = 0; q < ratio_; ++q) {
      double sum = 0;
      for (int k = -taps_z_; k <= taps_z_ + 1; ++k) {
        const double d = (k * ratio_ - q) * dx_;
        sum += si_weights_[q][k + taps_z_] = std::exp(-0.5 * d * d / s2_);
      }
      for (double& w : si_weights_[q]) w /= sum;
    }
  }

  const std::vector<double>& prior() const { return prior_; }

  /// One decoder and encoder update of `f` at channel sd `sigma`; returns the grid distortion
  /// of the encoder it was given, with the decoder built for it.
  double update(std::vector<double>& f, double sigma) {
    const OutputGrid grid = output_grid(sigma, options_);
    build_decoder(f, sigma, grid);
    average_over_channel(sigma, grid);
    return update_encoder(f, grid);
  }

 private:
  double x(int i) const { return (i - center_) * dx_; }
  double y(int j) const { return (j - y_center_) * dy_; }
  int y_size() const { return 2 * y_center_ + 1; }
  // x_i's base y node and phase: y(base + k) - x_i = (k r - phase) dx.
  std::pair<int, int> y_window(int i) const {
    const int t = i - center_;
    const int base = t >= 0 ? t / ratio_ : -((-t + ratio_ - 1) / ratio_);
    return {base + y_center_, t - base * ratio_};
  }

  void build_decoder(const std::vector<double>& f, double sigma, const OutputGrid& grid) {
    const int nb = grid.size(), ny = y_size();
    decoder_.assign(static_cast<std::size_t>(ny) * nb, 0.0);
    const double reach_x = kernel_reach * sd_z_ + dy_;
#pragma omp parallel
    {
      std::vector<double> numerator(nb), denominator(nb);
#pragma omp for schedule(static)
      for (int j = 0; j < ny; ++j) {
        std::fill(numerator.begin(), numerator.end(), 0.0);
        std::fill(denominator.begin(), denominator.end(), 0.0);
        const double yj = y(j);
        const int from = std::max(0, static_cast<int>(std::floor((yj - reach_x) / dx_)) + center_);
        const int to =
            std::min(n_ - 1, static_cast<int>(std::ceil((yj + reach_x) / dx_)) + center_);
        for (int i = from; i <= to; ++i) {
          const double d = yj - x(i);
          const double weight = prior_[i] * std::exp(-0.5 * d * d / s2_);
          if (!(weight > 0)) continue;
          const int middle = static_cast<int>(std::lround(f[i] / grid.step)) + grid.center;
          const int lo = std::max(0, middle - grid.half_taps - 1);
          const int hi = std::min(nb - 1, middle + grid.half_taps + 1);
          for (int m = lo; m <= hi; ++m) {
            const double e = (grid.b(m) - f[i]) / sigma;
            const double w = weight * std::exp(-0.5 * e * e);
            numerator[m] += w * x(i);
            denominator[m] += w;
          }
        }
        double* row = &decoder_[static_cast<std::size_t>(j) * nb];
        const double fallback = yj / (1 + s2_);
        for (int m = 0; m < nb; ++m)
          row[m] = denominator[m] > 0 ? numerator[m] / denominator[m] : fallback;
      }
    }
  }

  // G1(a, y) = E g(a + N, y) and G2(a, y) = E g(a + N, y)^2 at the candidate nodes.
  void average_over_channel(double sigma, const OutputGrid& grid) {
    const int nb = grid.size(), ny = y_size(), taps = grid.half_taps;
    std::vector<double> kernel(2 * taps + 1);
    double sum = 0;
    for (int m = -taps; m <= taps; ++m) {
      const double e = m * grid.step / sigma;
      sum += kernel[m + taps] = std::exp(-0.5 * e * e);
    }
    for (double& k : kernel) k /= sum;
    mean_.assign(static_cast<std::size_t>(ny) * nb, 0.0);
    square_.assign(static_cast<std::size_t>(ny) * nb, 0.0);
#pragma omp parallel for schedule(static)
    for (int j = 0; j < ny; ++j) {
      const double* g = &decoder_[static_cast<std::size_t>(j) * nb];
      double* g1 = &mean_[static_cast<std::size_t>(j) * nb];
      double* g2 = &square_[static_cast<std::size_t>(j) * nb];
      for (int a = grid.first_candidate(); a <= grid.last_candidate(); ++a) {
        double s1 = 0, s2 = 0;
        for (int m = -taps; m <= taps; ++m) {
          const double v = g[a + m];
          s1 += kernel[m + taps] * v;
          s2 += kernel[m + taps] * v * v;
        }
        g1[a] = s1;
        g2[a] = s2;
      }
    }
  }

  double update_encoder(std::vector<double>& f, const OutputGrid& grid) {
    const int nb = grid.size(), first = grid.first_candidate(), last = grid.last_candidate();
    const int candidates = last - first + 1;
    std::vector<double> cost(static_cast<std::size_t>(n_) * candidates);
    std::vector<double> current(n_);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n_; ++i) {
      double* d = &cost[static_cast<std::size_t>(i) * candidates];
      const double xi = x(i);
      std::fill(d, d + candidates, xi * xi);
      const auto [base, phase] = y_window(i);
      const std::vector<double>& w = si_weights_[phase];
      for (int k = -taps_z_; k <= taps_z_ + 1; ++k) {
        const int j = base + k;
        if (j < 0 || j >= y_size()) continue;
        const double wk = w[k + taps_z_];
        const double* g1 = &mean_[static_cast<std::size_t>(j) * nb + first];
        const double* g2 = &square_[static_cast<std::size_t>(j) * nb + first];
        for (int a = 0; a < candidates; ++a) d[a] += wk * (g2[a] - 2 * xi * g1[a]);
      }
      const double position = std::clamp((f[i] / grid.step) + grid.center - first, 0.0,
                                         static_cast<double>(candidates - 1));
      const int below = std::min(static_cast<int>(position), candidates - 2);
      const double t = position - below;
      current[i] = (1 - t) * d[below] + t * d[below + 1];
    }
    double distortion = 0;
    for (int i = 0; i < n_; ++i) distortion += prior_[i] * current[i];

    std::vector<double> next(n_);
    auto encode = [&](double lambda) {
#pragma omp parallel for schedule(static)
      for (int i = 0; i < n_; ++i) {
        const double* d = &cost[static_cast<std::size_t>(i) * candidates];
        int best = 0;
        double best_cost = std::numeric_limits<double>::infinity();
        for (int a = 0; a < candidates; ++a) {
          const double b = grid.b(a + first);
          const double c = d[a] + lambda * b * b;
          if (c < best_cost) best_cost = c, best = a;
        }
        double shift = 0;
        if (best > 0 && best < candidates - 1) {
          const double b0 = grid.b(best + first - 1), b2 = grid.b(best + first + 1);
          const double c0 = d[best - 1] + lambda * b0 * b0, c2 = d[best + 1] + lambda * b2 * b2;
          const double curvature = c0 - 2 * best_cost + c2;
          if (curvature > 0) shift = std::clamp(0.5 * (c0 - c2) / curvature, -0.5, 0.5);
        }
        next[i] = grid.b(best + first) + shift * grid.step;
      }
      return prior_power(prior_, next);
    };
    // E[A^2] falls as lambda grows: bracket 1, then bisect in log lambda.
    double lambda = 0;
    if (encode(0.0) > 1) {
      double low = 0, high = 1e-6;
      while (encode(high) > 1 && high < 1e12) low = high, high *= 4;
      for (int step = 0; step < 40; ++step) {
        const double middle = low > 0 ? std::sqrt(low * high) : 0.5 * high;
        (encode(middle) > 1 ? low : high) = middle;
      }
      lambda = high;
    }
    const double power = encode(lambda);
    const double scale = power > 0 ? 1 / std::sqrt(power) : 1.0;
    for (int i = 0; i < n_; ++i) f[i] = next[i] * scale;
    return distortion;
  }

  const IterationOptions& options_;
  double dx_;
  int n_, center_;
  double s2_, sd_z_;
  int ratio_ = 1;
  double dy_ = 0;
  int taps_z_ = 0, y_center_ = 0;
  std::vector<double> prior_;
  std::vector<std::vector<double>> si_weights_;
  std::vector<double> decoder_, mean_, square_;  // [y][b]
};

}  // namespace

GridMap source_grid(double s2, const IterationOptions& options) {
  const double reach = options.reach;
  double dx = std::min(options.max_step, std::sqrt(s2) / 4);
  dx = std::max(dx, 2 * reach / (options.max_points - 1));
  const int half = static_cast<int>(std::ceil(reach / dx));
  GridMap grid;
  grid.dx = dx;
  grid.values.assign(2 * half + 1, 0.0);
  return grid;
}

IterationResult iterate_mapping(const GridMap& start, double s2, double snr,
                                const IterationOptions& options) {
  if (start.values.size() % 2 != 1 || start.values.size() < 3 || !(start.dx > 0))
    throw invalid_parameter("start", static_cast<double>(start.values.size()),
                            "an odd number of samples, at least 3, on a positive step");
  Iteration iteration(start, s2, options);
  IterationResult result{start, 0, 0};
  std::vector<double>& f = result.map.values;
  const double start_power = prior_power(iteration.prior(), f);
  if (start_power > 0)
    for (double& v : f) v /= std::sqrt(start_power);
  const double target_db = to_db(snr);
  std::vector<double> stages;
  if (options.relaxation_db > 0 && options.relaxation_step_db > 0)
    for (double db = target_db - options.relaxation_db; db < target_db - 1e-9;
         db += options.relaxation_step_db)
      stages.push_back(db);
  stages.push_back(target_db);
  for (double db : stages) {
    const double sigma = std::sqrt(1 / from_db(db));
    double previous = std::numeric_limits<double>::infinity();
    for (int k = 0; k < options.iterations_per_snr; ++k) {
      const double distortion = iteration.update(f, sigma);
      ++result.iterations;
      result.distortion = distortion;
      if (std::abs(previous - distortion) <= options.tolerance * distortion) break;
      previous = distortion;
    }
  }
  return result;
}

}  // namespace modjscc::optimize::detail
