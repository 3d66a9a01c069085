modjscc_add_library(simulate
  SOURCES src/random_streams.cpp src/two_sided_codec.cpp src/linear_codec.cpp src/modulo_codec.cpp src/piecewise_codec.cpp
          src/expected_cost.cpp src/run_summary.cpp src/run_accumulator.cpp src/loop_model.cpp
          src/sdr_schedule.cpp src/loop_run.cpp src/closed_loop.cpp
  DEPENDS modjscc::core modjscc::quadrature Boost::headers OpenMP::OpenMP_CXX)
