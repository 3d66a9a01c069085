find_package(CLI11 REQUIRED)

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE MODJSCC_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR MODJSCC_GIT_REVISION STREQUAL "")
  set(MODJSCC_GIT_REVISION "unknown")
endif()
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

add_executable(modjscc_cli main.cpp request_flags.cpp bounds_command.cpp horizon_command.cpp
               gnuplot.cpp gap_figure.cpp sdr_command.cpp optimize_command.cpp ceiling_command.cpp table_command.cpp job_parts.cpp table_parts.cpp simulation_parts.cpp summary_text.cpp merge_command.cpp plot_command.cpp
               progress.cpp row_journal.cpp example_command.cpp output.cpp csv_document.cpp output_files.cpp provenance.cpp
               simulate_command.cpp control_figures.cpp simulation_journal.cpp sweep_output.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
set_target_properties(modjscc_cli PROPERTIES OUTPUT_NAME modjscc)
target_include_directories(modjscc_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(modjscc_cli PRIVATE modjscc::modjscc CLI11::CLI11)

# The bash completion and the man pages, generated from the built tool's --help (so they cannot
# drift from it); not when cross-compiling, as the tool cannot run here.
set(cli_help_scripts ${PROJECT_SOURCE_DIR}/cmake/CliHelp.cmake)
if(NOT CMAKE_CROSSCOMPILING)
  set(MODJSCC_BASH_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/modjscc.bash)
  add_custom_command(OUTPUT ${MODJSCC_BASH_COMPLETION}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:modjscc_cli> -DOUTPUT=${MODJSCC_BASH_COMPLETION}
            -P ${PROJECT_SOURCE_DIR}/cmake/BashCompletion.cmake
    DEPENDS modjscc_cli ${cli_help_scripts} ${PROJECT_SOURCE_DIR}/cmake/BashCompletion.cmake
            ${PROJECT_SOURCE_DIR}/cmake/modjscc.bash.in
    COMMENT "Generating the bash completion of modjscc from its --help" VERBATIM)
  add_custom_target(modjscc_bash_completion ALL DEPENDS ${MODJSCC_BASH_COMPLETION})
  # Where the tests (tests/CMakeLists.txt) find what a target generated.
  set_property(TARGET modjscc_bash_completion PROPERTY MODJSCC_OUTPUT ${MODJSCC_BASH_COMPLETION})

  find_program(HELP2MAN help2man)  # -DHELP2MAN=OFF builds no man pages
  if(HELP2MAN)
    set(MODJSCC_MAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/man)
    add_custom_command(OUTPUT ${MODJSCC_MAN_DIR}/modjscc.1
      COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:modjscc_cli> -DHELP2MAN=${HELP2MAN}
              -DOUTPUT_DIR=${MODJSCC_MAN_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/ManPages.cmake
      DEPENDS modjscc_cli ${cli_help_scripts} ${PROJECT_SOURCE_DIR}/cmake/ManPages.cmake
      COMMENT "Generating the man pages of modjscc from its --help (help2man)" VERBATIM)
    add_custom_target(modjscc_man_pages ALL DEPENDS ${MODJSCC_MAN_DIR}/modjscc.1)
    set_property(TARGET modjscc_man_pages PROPERTY MODJSCC_OUTPUT ${MODJSCC_MAN_DIR})
  elseif(HELP2MAN STREQUAL "OFF")
    message(STATUS "HELP2MAN=OFF: no man pages")
  else()
    message(WARNING "help2man not found (Debian: help2man): no man pages")
  endif()
endif()

if(MODJSCC_INSTALL)
  install(TARGETS modjscc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(TARGET modjscc_bash_completion)
    install(FILES ${MODJSCC_BASH_COMPLETION} RENAME modjscc
            DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  endif()
  if(TARGET modjscc_man_pages)
    install(DIRECTORY ${MODJSCC_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
            FILES_MATCHING PATTERN "*.1")
  endif()
endif()
