#pragma once
// Running log-domain sums of a mixture of truncated Gaussians: total mass, and first and second
// moments about a fixed pivot (which keeps the variance free of cancellation).

#include <cmath>
#include <limits>

namespace modjscc::quadrature::detail {

struct MixtureSum {
  double log_max = -std::numeric_limits<double>::infinity();
  double mass = 0, first = 0, second = 0;  // scaled by exp(-log_max)
  double pivot = 0;

  void add(double log_mass, double mean, double variance) {
    if (log_mass > log_max) {
      const double rescale = std::exp(log_max - log_mass);
      mass *= rescale;
      first *= rescale;
      second *= rescale;
      log_max = log_mass;
    }
    const double weight = std::exp(log_mass - log_max);
    const double offset = mean - pivot;
    mass += weight;
    first += weight * offset;
    second += weight * (variance + offset * offset);
  }
};

}  // namespace modjscc::quadrature::detail
