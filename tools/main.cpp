// The modjscc command-line tool. Bad input: one line on stderr, exit 2.

#include <CLI/CLI.hpp>
#include <iostream>

#include "bounds_command.hpp"
#include "ceiling_command.hpp"
#include "control_figures.hpp"
#include "example_command.hpp"
#include "horizon_command.hpp"
#include "merge_command.hpp"
#include "optimize_command.hpp"
#include "output_files.hpp"
#include "plot_command.hpp"
#include "provenance.hpp"
#include "request_flags.hpp"
#include "sdr_command.hpp"
#include "simulate_command.hpp"
#include "table_command.hpp"
#include "version.hpp"

namespace {

// One line on stderr, with the message made one line (control characters escaped).
int fail(int status, const std::string& message) {
  std::string line;
  for (char c : message) line += c == '\n' ? std::string("\\n") : std::string(1, c);
  std::cerr << (status == 2 ? "modjscc: error: " : "modjscc: failed: ") << line << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "modjscc: optimized modulo JSCC encoders with receiver side information, and "
      "LQG control-cost bounds",
      "modjscc"};
  app.set_version_flag("--version", modjscc::cli::version_line());
  app.require_subcommand(0, 1);
  modjscc::cli::add_bounds_command(app);
  modjscc::cli::add_horizon_command(app);
  modjscc::cli::add_sdr_command(app);
  modjscc::cli::add_optimize_command(app);
  modjscc::cli::add_ceiling_command(app);
  modjscc::cli::add_table_command(app);
  modjscc::cli::add_merge_command(app);
  modjscc::cli::add_plot_commands(app);
  modjscc::cli::add_simulate_command(app);
  modjscc::cli::add_control_figure_commands(*app.get_subcommand("reproduce"));
  modjscc::cli::add_example_command(app);
  modjscc::cli::record_command_line(argc, argv);
  try {
    try {
      app.parse(argc, argv);
      if (app.get_subcommands().empty()) modjscc::cli::run_default_bounds();
    } catch (const CLI::Success& e) {  // --help, --help-all, --version
      app.exit(e);
    }
    modjscc::cli::flush_stdout();  // a lost output is a failure, not a success
  } catch (const CLI::ParseError& e) {
    return fail(2, std::string(e.what()) + " (see --help)");
  } catch (const modjscc::parameter_error& e) {  // bad values, named by the request layer
    return fail(2, modjscc::cli::flag_message(e));
  } catch (const std::invalid_argument& e) {  // bad values, named by the library
    return fail(2, e.what());
  } catch (const std::domain_error& e) {  // modjscc::outside_supported_range
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  return 0;
}
