modjscc_add_library(quadrature
  SOURCES src/gauss_rules.cpp src/power.cpp src/kochman_zamir.cpp src/logistic_normal.cpp src/posterior.cpp src/piecewise_posterior.cpp src/piece_mixture.cpp src/piecewise_sdr.cpp src/sdr.cpp src/cell_confusion.cpp src/cell_pairs.cpp src/trapezoid.cpp
  DEPENDS modjscc::core Eigen3::Eigen OpenMP::OpenMP_CXX)
