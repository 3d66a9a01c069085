# libFuzzer targets for the readers of user text and files (scripts/fuzz.sh builds and runs
# them). Clang only. The libraries they link must be sanitized too: configure with
#   -DCMAKE_CXX_COMPILER=clang++ -DMODJSCC_BUILD_FUZZERS=ON
#   -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer"
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  message(FATAL_ERROR "MODJSCC_BUILD_FUZZERS: the libraries must be built with the sanitizers "
                      "too: add -DCMAKE_CXX_FLAGS=\"-fsanitize=address,undefined "
                      "-fno-omit-frame-pointer\" (see scripts/fuzz.sh)")
endif()

set(fuzz_sanitizers -fsanitize=fuzzer,address,undefined)
# The libraries the targets link, with libFuzzer's coverage, so that it steers by their code.
foreach(library modjscc_core modjscc_quadrature modjscc_optimize modjscc_simulate modjscc_api)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# modjscc_add_fuzzer(NAME SOURCES...): a fuzz target NAME linked with the request layer.
function(modjscc_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE modjscc::api)
  target_compile_options(${name} PRIVATE ${fuzz_sanitizers} -Wall -Wextra)
  target_link_options(${name} PRIVATE ${fuzz_sanitizers})
endfunction()

modjscc_add_fuzzer(fuzz_sdr_batch fuzz_sdr_batch.cpp)
modjscc_add_fuzzer(fuzz_text_input fuzz_text_input.cpp)
# The command-line tool's journals, from its sources (checksum.hpp is header-only).
set(tools ${PROJECT_SOURCE_DIR}/tools)
modjscc_add_fuzzer(fuzz_row_journal fuzz_row_journal.cpp ${tools}/row_journal.cpp
                   ${tools}/output_files.cpp)
modjscc_add_fuzzer(fuzz_simulation_journal fuzz_simulation_journal.cpp
                   ${tools}/simulation_journal.cpp ${tools}/summary_text.cpp
                   ${tools}/output_files.cpp)
foreach(name fuzz_row_journal fuzz_simulation_journal)
  target_include_directories(${name} PRIVATE ${tools})
endforeach()
