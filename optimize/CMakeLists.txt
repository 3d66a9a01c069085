modjscc_add_library(optimize
  SOURCES src/encoder_search.cpp
  DEPENDS modjscc::quadrature NLopt::nlopt OpenMP::OpenMP_CXX)
