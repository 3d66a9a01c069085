cmake_minimum_required(VERSION 3.25)
project(modjscc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Optimized modulo JSCC encoders with receiver side information and LQG cost bounds")

set(MODJSCC_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(MODJSCC_BUILD_TESTS "Build the GoogleTest suite" ${MODJSCC_IS_TOP_LEVEL})
option(MODJSCC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${MODJSCC_IS_TOP_LEVEL})
option(MODJSCC_BUILD_TOOLS "Build the modjscc command-line tool" ${MODJSCC_IS_TOP_LEVEL})
option(MODJSCC_BUILD_EXAMPLES "Build the example programs" ${MODJSCC_IS_TOP_LEVEL})
option(MODJSCC_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh)"
       OFF)
if(MODJSCC_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MODJSCC_BUILD_FUZZERS needs clang (libFuzzer), not "
                      "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
option(MODJSCC_INSTALL "Generate the install rules (library, headers, CLI, CMake package)"
       ${MODJSCC_IS_TOP_LEVEL})
# The Python module, at top level when pybind11 is found, for an interpreter with numpy: the one
# given as -DPython_EXECUTABLE=..., else the first of `python3` on PATH and /usr/bin/python3
# (Debian's, which python3-numpy serves) that can import numpy.
set(MODJSCC_PYTHON_DEFAULT OFF)
if(MODJSCC_IS_TOP_LEVEL)
  if(DEFINED Python_EXECUTABLE)
    message(STATUS "Python module: ${Python_EXECUTABLE}, as given by Python_EXECUTABLE")
  else()
    find_program(python3_on_path python3 NO_CACHE NO_DEFAULT_PATH PATHS ENV PATH)
    set(python_candidates ${python3_on_path} /usr/bin/python3)
    list(REMOVE_DUPLICATES python_candidates)
    foreach(python_candidate IN LISTS python_candidates)
      execute_process(COMMAND ${python_candidate} -c "import numpy" RESULT_VARIABLE python_status
                      OUTPUT_QUIET ERROR_QUIET)
      if(python_status EQUAL 0)
        set(Python_EXECUTABLE ${python_candidate})
        message(STATUS "Python module: ${python_candidate}, the first that can import numpy")
        break()
      endif()
      message(STATUS "Python module: not ${python_candidate}, which cannot import numpy")
    endforeach()
  endif()
  if(DEFINED Python_EXECUTABLE)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
    set(MODJSCC_PYTHON_DEFAULT ${pybind11_FOUND})
    if(NOT pybind11_FOUND)
      message(STATUS "Python module off: pybind11 not found (Debian: pybind11-dev)")
    endif()
  else()
    message(STATUS "Python module off: no python3 on PATH nor /usr/bin/python3 can import numpy "
                   "(choose one with -DPython_EXECUTABLE=...)")
  endif()
endif()
option(MODJSCC_BUILD_PYTHON "Build the Python module (on at top level when pybind11 is found)"
       ${MODJSCC_PYTHON_DEFAULT})

if(MODJSCC_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The C++ standard comes from the libraries' compile feature (MODJSCC_CXX_STANDARD in
# cmake/ModjsccTarget.cmake) to every target that links one; without extensions it is -std=c++17
# (with them, GCC's default gnu++17 satisfies the feature and no flag is given).
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(NLopt 2.7 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(GNUInstallDirs)
include(cmake/ModjsccTarget.cmake)
include(cmake/ReadmeExampleTest.cmake)

add_subdirectory(core)
add_subdirectory(quadrature)
add_subdirectory(optimize)
add_subdirectory(simulate)
add_subdirectory(api)

# The umbrella target, with <modjscc/modjscc.hpp>. It lists each library after those it depends
# on: modjscc.pc links them in the reverse order.
add_library(modjscc INTERFACE)
add_library(modjscc::modjscc ALIAS modjscc)
set_target_properties(modjscc PROPERTIES EXPORT_NAME modjscc)
target_include_directories(modjscc INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(modjscc INTERFACE modjscc::core modjscc::quadrature modjscc::optimize
                      modjscc::simulate modjscc::api)
set_property(GLOBAL APPEND PROPERTY MODJSCC_PUBLIC_HEADERS
             ${PROJECT_SOURCE_DIR}/include/modjscc/modjscc.hpp)

if(MODJSCC_INSTALL)
  include(CMakePackageConfigHelpers)
  set(MODJSCC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/modjscc)
  install(TARGETS modjscc EXPORT modjsccTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT modjsccTargets NAMESPACE modjscc:: DESTINATION ${MODJSCC_CMAKE_DIR})
  configure_package_config_file(cmake/modjsccConfig.cmake.in
    ${PROJECT_BINARY_DIR}/modjsccConfig.cmake INSTALL_DESTINATION ${MODJSCC_CMAKE_DIR})
  # 0.x: a minor version may break the interface.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/modjsccConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/modjsccConfig.cmake
                ${PROJECT_BINARY_DIR}/modjsccConfigVersion.cmake
          DESTINATION ${MODJSCC_CMAKE_DIR})
  # pkg-config, relocatable: the prefix is found from where the .pc file lies. Cflags and Libs
  # are the umbrella's usage requirements, evaluated at generate time: the C++ standard, the
  # compile definitions and options (OpenMP's), the libraries in link order (the umbrella lists
  # each after those it depends on) and OpenMP's flag, which links its runtime.
  file(RELATIVE_PATH MODJSCC_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
  set(pc_definitions "$<TARGET_PROPERTY:modjscc,INTERFACE_COMPILE_DEFINITIONS>")
  set(pc_options "$<TARGET_PROPERTY:modjscc,INTERFACE_COMPILE_OPTIONS>")
  string(JOIN " " MODJSCC_PC_CFLAGS "${CMAKE_CXX${MODJSCC_CXX_STANDARD}_STANDARD_COMPILE_OPTION}"
         "$<$<BOOL:${pc_definitions}>:-D$<JOIN:${pc_definitions}, -D>>" "$<JOIN:${pc_options}, >")
  get_target_property(pc_libraries modjscc INTERFACE_LINK_LIBRARIES)
  list(REVERSE pc_libraries)
  list(TRANSFORM pc_libraries REPLACE "(.+)" "-l$<TARGET_FILE_BASE_NAME:\\1>")
  list(JOIN pc_libraries " " MODJSCC_PC_LIBS)
  string(APPEND MODJSCC_PC_LIBS " ${OpenMP_CXX_FLAGS}")
  configure_file(cmake/modjscc.pc.in ${PROJECT_BINARY_DIR}/modjscc.pc.configured @ONLY)
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/modjscc.pc
       INPUT ${PROJECT_BINARY_DIR}/modjscc.pc.configured)
  install(FILES ${PROJECT_BINARY_DIR}/modjscc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  # The shipped coefficient tables, where CoefficientTable::shipped() looks first.
  install(FILES data/optimum_lattice.csv data/optimum_centroid.csv data/README.md
          DESTINATION ${CMAKE_INSTALL_DATADIR}/modjscc)
endif()

if(MODJSCC_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(MODJSCC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MODJSCC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MODJSCC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MODJSCC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MODJSCC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
