# GoogleTest suite. Fast tests carry the CTest label "fast", the long validations "slow":
#   ctest -L fast        (the default check, about a minute)
#   ctest -L slow        (the independent-reference sweep and long Monte Carlo runs)
find_package(GTest REQUIRED)
include(GoogleTest)

function(modjscc_add_test name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEFINITIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE modjscc::modjscc GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${label})
endfunction()

modjscc_add_test(test_normal fast SOURCES test_normal.cpp)
modjscc_add_test(test_gauss_rules fast SOURCES test_gauss_rules.cpp)
modjscc_add_test(test_power fast SOURCES test_power.cpp)
modjscc_add_test(test_posterior fast SOURCES test_posterior.cpp)
modjscc_add_test(test_sdr_identities fast SOURCES test_sdr_identities.cpp)
modjscc_add_test(test_kochman_zamir fast SOURCES test_kochman_zamir.cpp)
modjscc_add_test(test_logistic_normal fast SOURCES test_logistic_normal.cpp)
modjscc_add_test(test_control_cost fast SOURCES test_control_cost.cpp)
# One source, two executables: the fast build runs a handful of reference points, the slow one
# (MODJSCC_SLOW_TESTS) the full sweep and the long Monte Carlo runs.
modjscc_add_test(test_sdr_reference fast SOURCES test_sdr_reference.cpp)
modjscc_add_test(test_sdr_reference_slow slow SOURCES test_sdr_reference.cpp
  DEFINITIONS MODJSCC_SLOW_TESTS=1)
modjscc_add_test(test_optimize fast SOURCES test_optimize.cpp)
modjscc_add_test(test_optimize_slow slow SOURCES test_optimize.cpp
  DEFINITIONS MODJSCC_SLOW_TESTS=1)
modjscc_add_test(test_coefficient_table fast SOURCES test_coefficient_table.cpp)
modjscc_add_test(test_coefficient_table_slow slow SOURCES test_coefficient_table.cpp
  DEFINITIONS MODJSCC_SLOW_TESTS=1)
modjscc_add_test(test_steady_state fast SOURCES test_steady_state.cpp)
modjscc_add_test(test_steady_state_slow slow SOURCES test_steady_state.cpp
  DEFINITIONS MODJSCC_SLOW_TESTS=1)

# The command-line tool, run as a user would (only when it is built).
if(TARGET modjscc_cli)
  modjscc_add_test(test_cli fast SOURCES test_cli.cpp
    DEFINITIONS MODJSCC_CLI_PATH="$<TARGET_FILE:modjscc_cli>")
  add_dependencies(test_cli modjscc_cli)
  modjscc_add_test(test_cli_search fast SOURCES test_cli_search.cpp
    DEFINITIONS MODJSCC_CLI_PATH="$<TARGET_FILE:modjscc_cli>")
  add_dependencies(test_cli_search modjscc_cli)
endif()
