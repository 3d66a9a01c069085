#pragma once
// The posterior summary (quadrature::PosteriorMoments) as columns of a broadcast call.

#include "broadcast.hpp"
#include "modjscc/quadrature/posterior.hpp"

namespace modjscc::python {

/// Columns "mean", "variance", "log_evidence" and "cells" of the broadcast shape.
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

}  // namespace modjscc::python
