#include "map_fit.hpp"

#include <algorithm>
#include <cmath>

namespace modjscc::optimize::detail {
namespace {

// A piece's samples must stay within this of its line (units of the unit-power map).
constexpr double fit_tolerance = 0.015;
constexpr int min_split_points = 6;
// Beyond this the prior holds 7e-6 of the mass and the iteration barely shapes the map: pieces
// starting there join the one before (the polish and the exact engine still see the tail).
constexpr double tail_start = 4.5;
// Pieces of fewer samples are the grid's noise at a fold: they join the piece before.
constexpr int min_piece_points = 4;

struct Line {
  double offset = 0, slope = 0;
};

// Prior-weighted least squares over samples [from, to] of (x, h).
Line fit_line(const std::vector<double>& x, const std::vector<double>& h, int from, int to) {
  double w_sum = 0, wx = 0, wh = 0, wxx = 0, wxh = 0;
  for (int i = from; i <= to; ++i) {
    const double w = std::exp(-0.5 * x[i] * x[i]) + 1e-12;  // tails still weigh a little
    w_sum += w, wx += w * x[i], wh += w * h[i], wxx += w * x[i] * x[i], wxh += w * x[i] * h[i];
  }
  const double mean_x = wx / w_sum, mean_h = wh / w_sum;
  const double spread = wxx / w_sum - mean_x * mean_x;
  Line line;
  line.slope = spread > 1e-300 ? (wxh / w_sum - mean_x * mean_h) / spread : 0.0;
  line.offset = mean_h - line.slope * mean_x;
  return line;
}

// Splits [from, to] where a line misses the samples by more than the tolerance, at the sample
// it misses most: recursively, so a fold becomes two pieces.
void split_segment(const std::vector<double>& x, const std::vector<double>& h, int from, int to,
                   std::vector<int>& starts) {
  if (to - from + 1 < 2 * min_split_points) return;
  const Line line = fit_line(x, h, from, to);
  int worst = from;
  double miss = 0;
  for (int i = from; i <= to; ++i) {
    // Misses weigh as the prior's square root: what the tails carry is little.
    const double e =
        std::abs(h[i] - line.offset - line.slope * x[i]) * std::exp(-0.25 * x[i] * x[i]);
    if (e > miss) miss = e, worst = i;
  }
  if (miss <= fit_tolerance) return;
  const int cut = std::clamp(worst, from + min_split_points, to - min_split_points + 1);
  split_segment(x, h, from, cut - 1, starts);
  starts.push_back(cut);
  split_segment(x, h, cut, to, starts);
}

}  // namespace

OddMap fit_odd_map(const GridMap& samples, int max_half_pieces) {
  const int n = static_cast<int>(samples.values.size()), center = n / 2;
  // The odd part on x >= 0.
  std::vector<double> x, h;
  for (int i = center; i < n; ++i) {
    x.push_back(samples.x(i));
    h.push_back(0.5 * (samples.values[i] - samples.values[n - 1 - i]));
  }
  const int m = static_cast<int>(x.size());
  // Jumps: steps well above the typical step of the central part.
  std::vector<double> steps;
  for (int i = 0; i + 1 < m && x[i] < 3; ++i) steps.push_back(std::abs(h[i + 1] - h[i]));
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double jump = std::max(0.05, 4 * steps[steps.size() / 2]);
  std::vector<int> starts{0};
  for (int i = 0; i + 1 < m; ++i)
    if (std::abs(h[i + 1] - h[i]) > jump) starts.push_back(i + 1);
  starts.push_back(m);
  std::vector<int> refined{0};
  for (std::size_t s = 0; s + 1 < starts.size(); ++s) {
    if (s > 0) refined.push_back(starts[s]);
    split_segment(x, h, starts[s], starts[s + 1] - 1, refined);
  }
  refined.push_back(m);

  // Segments between the cuts. Short ones are the grid's noise at a fold (a sample that
  // straddles a jump): their samples are left out and the cut goes to their middle. Segments
  // from tail_start on, or beyond max_half_pieces, are left to the last piece's line.
  OddMap map;
  {
    // The central piece passes through the origin: slope by least squares through 0.
    double wxh = 0, wxx = 0;
    for (int i = 1; i < refined[1]; ++i) {
      const double w = std::exp(-0.5 * x[i] * x[i]);
      wxh += w * x[i] * h[i], wxx += w * x[i] * x[i];
    }
    map.central_slope = wxx > 0 ? wxh / wxx : 0.0;
  }
  int last_end = refined[1];  // end of the samples fitted so far
  for (std::size_t s = 1; s + 1 < refined.size(); ++s) {
    const int from = refined[s], to = refined[s + 1];
    if (to - from < min_piece_points) continue;
    if (x[from] >= tail_start || static_cast<int>(map.pieces.size()) >= max_half_pieces) break;
    const Line line = fit_line(x, h, from, to - 1);
    map.pieces.push_back({0.5 * (x[last_end - 1] + x[from]), line.offset, line.slope});
    last_end = to;
  }
  return map;
}

OddMap odd_map_from_modulo(const ModuloEncoder& encoder, double support) {
  OddMap map;
  map.central_slope = encoder.beta();
  for (long k = 1; encoder.cell_lower(k) < support; ++k)
    map.pieces.push_back({encoder.cell_lower(k), encoder.offset(k), encoder.beta()});
  return map;
}

GridMap sampled(const PiecewiseAffineEncoder& map, GridMap grid) {
  for (std::size_t i = 0; i < grid.values.size(); ++i) grid.values[i] = map(grid.x(i));
  return grid;
}

}  // namespace modjscc::optimize::detail
