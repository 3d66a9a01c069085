# GoogleTest suite. Fast tests carry the CTest label "fast", the long validations "slow":
#   ctest -L fast        (the default check, about a minute)
#   ctest -L slow        (the independent-reference sweep and long Monte Carlo runs)
find_package(GTest REQUIRED)
include(GoogleTest)

function(modjscc_add_test name label)
  cmake_parse_arguments(ARG "" "PREFIX" "SOURCES;DEFINITIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE modjscc::modjscc GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    TEST_PREFIX "${ARG_PREFIX}"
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
modjscc_add_test(test_codecs fast SOURCES test_codecs.cpp)
# One source, two executables: the fast build runs a subset (a handful of reference points,
# settings or setups), the slow one (MODJSCC_SLOW_TESTS) the full validation.
function(modjscc_add_test_pair name)
  modjscc_add_test(${name} fast SOURCES ${name}.cpp)
  # The prefix keeps the two copies' CTest names (and so their labels) apart.
  modjscc_add_test(${name}_slow slow SOURCES ${name}.cpp DEFINITIONS MODJSCC_SLOW_TESTS=1
    PREFIX "slow.")
endfunction()
modjscc_add_test_pair(test_sdr_reference)
modjscc_add_test_pair(test_optimize)
modjscc_add_test_pair(test_coefficient_table)
modjscc_add_test_pair(test_steady_state)
modjscc_add_test_pair(test_closed_loop)

# The command-line tool, run as a user would (only when it is built).
if(TARGET modjscc_cli)
  foreach(name test_cli test_cli_search test_cli_simulate)
    modjscc_add_test(${name} fast SOURCES ${name}.cpp
      DEFINITIONS MODJSCC_CLI_PATH="$<TARGET_FILE:modjscc_cli>")
    add_dependencies(${name} modjscc_cli)
  endforeach()
endif()
