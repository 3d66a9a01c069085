# A downstream project, as a user would write it: the installed package by default, or the
# source tree through FetchContent when MODJSCC_SOURCE_DIR is given.
cmake_minimum_required(VERSION 3.25)
project(modjscc_consumer LANGUAGES CXX)

if(MODJSCC_SOURCE_DIR)
  include(FetchContent)
  FetchContent_Declare(modjscc SOURCE_DIR ${MODJSCC_SOURCE_DIR})
  FetchContent_MakeAvailable(modjscc)
else()
  find_package(modjscc 0.1 REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE modjscc::modjscc)
