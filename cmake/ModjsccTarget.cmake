# modjscc_add_library(NAME SOURCES... [DEPENDS targets...])
# One static library per folder, exported as modjscc::NAME, headers under <folder>/include.
# The C++ standard the libraries ask of every target that links them (and of modjscc.pc's users).
set(MODJSCC_CXX_STANDARD 17)
function(modjscc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(modjscc_${name} ${ARG_SOURCES})
  add_library(modjscc::${name} ALIAS modjscc_${name})
  set_target_properties(modjscc_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME modjscc_${name})
  target_include_directories(modjscc_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(modjscc_${name} PUBLIC cxx_std_${MODJSCC_CXX_STANDARD})
  target_compile_options(modjscc_${name} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
  target_link_libraries(modjscc_${name} PUBLIC ${ARG_DEPENDS})
  if(MODJSCC_INSTALL)
    install(TARGETS modjscc_${name} EXPORT modjsccTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  # Every public header must compile on its own: one translation unit per header, built with
  # the tests (see tests/CMakeLists.txt).
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp)
  set_property(GLOBAL APPEND PROPERTY MODJSCC_PUBLIC_HEADERS ${headers})
endfunction()
