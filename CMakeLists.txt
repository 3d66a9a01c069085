cmake_minimum_required(VERSION 3.25)
project(modjscc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Optimized modulo JSCC encoders with receiver side information and LQG cost bounds")

set(MODJSCC_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(MODJSCC_BUILD_TESTS "Build the GoogleTest suite" ${MODJSCC_IS_TOP_LEVEL})
option(MODJSCC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${MODJSCC_IS_TOP_LEVEL})
option(MODJSCC_BUILD_TOOLS "Build the modjscc command-line tool" ${MODJSCC_IS_TOP_LEVEL})
option(MODJSCC_BUILD_EXAMPLES "Build the example programs" ${MODJSCC_IS_TOP_LEVEL})

if(MODJSCC_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(NLopt 2.7 REQUIRED)

include(cmake/ModjsccTarget.cmake)

add_subdirectory(core)
add_subdirectory(quadrature)
add_subdirectory(optimize)
add_subdirectory(simulate)

add_library(modjscc INTERFACE)
add_library(modjscc::modjscc ALIAS modjscc)
target_link_libraries(modjscc INTERFACE modjscc::core modjscc::quadrature modjscc::optimize modjscc::simulate)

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
if(MODJSCC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
