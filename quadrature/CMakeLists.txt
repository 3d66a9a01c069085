modjscc_add_library(quadrature
  SOURCES src/gauss_rules.cpp src/power.cpp src/kochman_zamir.cpp src/logistic_normal.cpp src/posterior.cpp src/sdr.cpp src/cell_confusion.cpp src/trapezoid.cpp
  DEPENDS modjscc::core Eigen3::Eigen OpenMP::OpenMP_CXX)
# Eigen must not spawn its own threads inside our OpenMP regions (results must not depend on them).
target_compile_definitions(modjscc_quadrature PUBLIC EIGEN_DONT_PARALLELIZE)
