# The test suite. Every test carries a CTest label, and the label says where it runs:
#   fast    the contributor suite, scripts/test.sh (ctest -L '^fast$'), run before each commit
#   slow    the long validations and campaigns (the independent-reference sweep, long Monte
#           Carlo runs, brute-force scans, shipped rows recomputed, the slow fuzz campaign)
#   slurm   the one-node Slurm cluster
# .ci/run runs every label other than fast as a step of its own (and any unlabelled test), so a
# new label needs no change there. A test that grows past the contributor's budget moves to a
# CI label; it is not made smaller.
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
modjscc_add_test(test_integrators fast SOURCES test_integrators.cpp)
modjscc_add_test(test_cell_confusion fast SOURCES test_cell_confusion.cpp)
modjscc_add_test(test_control_cost fast SOURCES test_control_cost.cpp)
modjscc_add_test(test_codecs fast SOURCES test_codecs.cpp)
modjscc_add_test(test_text_input fast SOURCES test_text_input.cpp)
modjscc_add_test(test_sensor_gain_range fast SOURCES test_sensor_gain_range.cpp)
modjscc_add_test(test_sensor_power_recursion fast SOURCES test_sensor_power_recursion.cpp)
modjscc_add_test(test_authors_shortcuts fast SOURCES test_authors_shortcuts.cpp)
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
modjscc_add_test_pair(test_piecewise_affine)
modjscc_add_test_pair(test_scalar_mapping)
modjscc_add_test(test_piecewise_codec fast SOURCES test_piecewise_codec.cpp)
# The search's private parts (grid iteration, fit) are tested directly.
foreach(target test_scalar_mapping test_scalar_mapping_slow)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/optimize/src)
  target_compile_definitions(${target} PRIVATE MODJSCC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()

# A clean clone's README, data/README.md and docs/ refer to nothing outside the repository
# (no private notes, no folder beside the clone, no relative link to a missing file).
add_test(NAME docs_self_contained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_self_contained PROPERTIES LABELS fast)
# ... and the check itself catches what it should, and only that.
add_test(NAME docs_self_contained_catches
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_self_contained_catches.sh)
set_tests_properties(docs_self_contained_catches PROPERTIES LABELS fast)

# The command-line tool, run as a user would (only when it is built).
if(TARGET modjscc_cli)
  foreach(name test_cli test_cli_search test_cli_simulate test_cli_hostile test_cli_sweep)
    modjscc_add_test(${name} fast SOURCES ${name}.cpp
      DEFINITIONS MODJSCC_CLI_PATH="$<TARGET_FILE:modjscc_cli>")
    add_dependencies(${name} modjscc_cli)
  endforeach()
  target_include_directories(test_cli_search PRIVATE ${PROJECT_SOURCE_DIR}/tools)
  # The README's command-line reference is what --help prints.
  add_test(NAME cli_reference_in_readme
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:modjscc_cli>
                   -DREADME=${PROJECT_SOURCE_DIR}/README.md -DMODE=check
                   -P ${PROJECT_SOURCE_DIR}/cmake/CliReference.cmake)
  set_tests_properties(cli_reference_in_readme PROPERTIES LABELS fast)
  # The bash completion and the man pages generated from --help (tools/CMakeLists.txt).
  if(TARGET modjscc_bash_completion)
    find_program(BASH bash)
    if(BASH)
      get_target_property(completion modjscc_bash_completion MODJSCC_OUTPUT)
      add_test(NAME cli_bash_completion
               COMMAND ${BASH} --norc --noprofile
                       ${CMAKE_CURRENT_SOURCE_DIR}/shell/check_bash_completion.sh ${completion})
      set_tests_properties(cli_bash_completion PROPERTIES LABELS fast)
    endif()
  endif()
  if(TARGET modjscc_man_pages)
    find_program(GROFF groff)
    if(GROFF)
      get_target_property(man_dir modjscc_man_pages MODJSCC_OUTPUT)
      add_test(NAME cli_man_pages
               COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:modjscc_cli> -DMAN_DIR=${man_dir}
                       -DGROFF=${GROFF} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/shell/check_man_pages.cmake)
      set_tests_properties(cli_man_pages PROPERTIES LABELS fast)
    else()
      message(STATUS "groff not found (Debian: groff-base): the man pages go untested")
    endif()
  endif()
  # Outputs that refactoring must leave byte-identical (README examples, table rows, figures' data).
  add_test(NAME cli_golden_outputs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.sh $<TARGET_FILE:modjscc_cli>)
  set_tests_properties(cli_golden_outputs PROPERTIES LABELS fast)
  # Rows of the shipped tables recomputed byte for byte: a 5 x 4 grid fast, a 13 x 11 one slow.
  add_test(NAME shipped_table_rows
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_shipped_rows.sh
                   $<TARGET_FILE:modjscc_cli> ${PROJECT_SOURCE_DIR}/data -10,0,13,27,40 -10,3,17,30)
  add_test(NAME slow.shipped_table_rows
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_shipped_rows.sh
                   $<TARGET_FILE:modjscc_cli> ${PROJECT_SOURCE_DIR}/data -10:40:4 -10:30:4)
  set_tests_properties(shipped_table_rows PROPERTIES LABELS fast)
  # Rows of the ceiling table: two cheap ones fast (weak SI, a few seconds), a spread slow.
  add_test(NAME shipped_ceiling_rows
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_shipped_rows.sh
                   $<TARGET_FILE:modjscc_cli> ${PROJECT_SOURCE_DIR}/data 10,40 0 ceiling)
  add_test(NAME slow.shipped_ceiling_rows
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_shipped_rows.sh
                   $<TARGET_FILE:modjscc_cli> ${PROJECT_SOURCE_DIR}/data 0,25 5,20 ceiling)
  set_tests_properties(shipped_ceiling_rows PROPERTIES LABELS fast)
  set_tests_properties(slow.shipped_ceiling_rows PROPERTIES LABELS slow)
  set_tests_properties(slow.shipped_table_rows PROPERTIES LABELS slow)
  # A one-node Slurm cluster runs scripts/slurm/'s recipes; the merged files must equal one
  # process's (root only: exit 77 skips it otherwise). Serial: it starts daemons and uses every core.
  add_test(NAME slurm_cluster
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run_slurm_test.sh
                   $<TARGET_FILE:modjscc_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_cluster PROPERTIES LABELS "slurm" SKIP_RETURN_CODE 77 TIMEOUT 300
                                                RUN_SERIAL TRUE)
  # A deterministic fuzz campaign of both faces (fuzz/fuzz_faces.py): random valid and invalid
  # invocations of every subcommand and every function of the module, each outcome judged. The
  # Python share runs when the module is built (the python/ folder comes after this one, hence
  # the option rather than the target). On the 2-core machine alone: 2000 cases 17 s, 10^5
  # cases 218 s (the slow campaign, a CI step).
  if(DEFINED Python_EXECUTABLE)
    set(fuzz_python ${Python_EXECUTABLE})
  else()
    find_package(Python3 QUIET COMPONENTS Interpreter)
    set(fuzz_python ${Python3_EXECUTABLE})
  endif()
  if(fuzz_python)
    # Every CSV writer's output loads with pandas and numpy in one line (Debian's python3-pandas).
    add_test(NAME csv_files_load COMMAND ${fuzz_python}
             ${CMAKE_CURRENT_SOURCE_DIR}/check_csv_loaders.py --cli $<TARGET_FILE:modjscc_cli>)
    set_tests_properties(csv_files_load PROPERTIES LABELS fast)
    set(fuzz_command ${fuzz_python} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_faces.py
        --cli $<TARGET_FILE:modjscc_cli> --seed 1)
    if(MODJSCC_BUILD_PYTHON)
      list(APPEND fuzz_command --python ${Python_EXECUTABLE}
           --python-path $<TARGET_FILE_DIR:modjscc_python>)
    endif()
    add_test(NAME fuzz_faces COMMAND ${fuzz_command} --cases 2000)
    add_test(NAME slow.fuzz_faces COMMAND ${fuzz_command} --cases 100000)
    set_tests_properties(fuzz_faces PROPERTIES LABELS fast TIMEOUT 300)
    # COST: the longest tests start first (a clean build has no timings of its own).
    set_tests_properties(slow.fuzz_faces PROPERTIES LABELS slow TIMEOUT 3600 COST 400)
  endif()
endif()

# The libFuzzer targets of fuzz/ need their own sanitized clang build of the libraries (several
# minutes on 2 cores): they run as a CI job of their own (.ci/run: scripts/fuzz.sh), not here.

# Every public header compiles on its own: one translation unit that includes just it.
get_property(public_headers GLOBAL PROPERTY MODJSCC_PUBLIC_HEADERS)
set(header_units "")
foreach(header IN LISTS public_headers)
  string(REGEX REPLACE ".*/include/" "" relative "${header}")
  string(MAKE_C_IDENTIFIER "${relative}" unit)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/header_units/${unit}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${relative}>\n")
  list(APPEND header_units ${source})
endforeach()
add_library(modjscc_header_units OBJECT ${header_units})
target_link_libraries(modjscc_header_units PRIVATE modjscc::modjscc)
target_compile_options(modjscc_header_units PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
add_test(NAME public_headers_compile_alone
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target modjscc_header_units)
set_tests_properties(public_headers_compile_alone PROPERTIES LABELS fast)

# A downstream project against the installed package, through pkg-config, and from the source
# tree (FetchContent; it builds the library again, hence slow).
if(MODJSCC_INSTALL)
  # Installed beside the library when built: the tool, its bash completion and its man pages.
  set(installed_files "")
  if(TARGET modjscc_cli)
    list(APPEND installed_files ${CMAKE_INSTALL_BINDIR}/modjscc)
  endif()
  if(TARGET modjscc_bash_completion)
    list(APPEND installed_files ${CMAKE_INSTALL_DATADIR}/bash-completion/completions/modjscc)
  endif()
  if(TARGET modjscc_man_pages)
    list(APPEND installed_files ${CMAKE_INSTALL_MANDIR}/man1/modjscc.1
         ${CMAKE_INSTALL_MANDIR}/man1/modjscc-bounds.1 ${CMAKE_INSTALL_MANDIR}/man1/modjscc-plot-sdr.1)
  endif()
  list(JOIN installed_files "," installed_files)  # a list would split the test's argument
  foreach(mode package pkg-config subdirectory)
    add_test(NAME consumer_${mode}
             COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${mode}
                     -DGENERATOR=${CMAKE_GENERATOR} -DINSTALLED_FILES=${installed_files}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
    set(label fast)
    if(mode STREQUAL "subdirectory")
      set(label slow)
    endif()
    set_tests_properties(consumer_${mode} PROPERTIES LABELS ${label})
  endforeach()
endif()
