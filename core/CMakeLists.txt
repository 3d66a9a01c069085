modjscc_add_library(core
  SOURCES src/normal.cpp src/encoder.cpp src/piecewise_affine.cpp src/setting.cpp src/closed_forms.cpp src/invalid_parameter.cpp
          src/riccati.cpp src/control_cost.cpp
  DEPENDS Boost::headers Eigen3::Eigen)
# Eigen must not spawn its own threads inside our OpenMP regions (results must not depend on them).
target_compile_definitions(modjscc_core PUBLIC EIGEN_DONT_PARALLELIZE)
