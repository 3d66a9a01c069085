# modjscc_add_library(NAME SOURCES... [DEPENDS targets...])
# One static library per folder, exported as modjscc::NAME, headers under <folder>/include.
function(modjscc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(modjscc_${name} ${ARG_SOURCES})
  add_library(modjscc::${name} ALIAS modjscc_${name})
  set_target_properties(modjscc_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME modjscc_${name})
  target_include_directories(modjscc_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(modjscc_${name} PUBLIC cxx_std_17)
  target_compile_options(modjscc_${name} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
  target_link_libraries(modjscc_${name} PUBLIC ${ARG_DEPENDS})
endfunction()
