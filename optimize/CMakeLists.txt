modjscc_add_library(optimize
  SOURCES src/encoder_search.cpp src/coefficient_table.cpp src/steady_state.cpp src/horizon.cpp
    src/scalar_mapping.cpp src/mapping_iteration.cpp src/map_fit.cpp src/odd_map.cpp
    src/map_polish.cpp src/sloped_family.cpp
  DEPENDS modjscc::quadrature NLopt::nlopt OpenMP::OpenMP_CXX)
# Where CoefficientTable::shipped() finds data/: the installed copy, then the source tree.
target_compile_definitions(modjscc_optimize PRIVATE
  MODJSCC_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/modjscc"
  MODJSCC_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
