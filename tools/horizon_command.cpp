#include "horizon_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "control_flags.hpp"
#include "gnuplot.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/optimize/horizon.hpp"
#include "output.hpp"
#include "provenance.hpp"

namespace modjscc::cli {
namespace {

struct HorizonFlags {
  ControlFlags control;
  int horizon = 0;
  std::string schedule = "fixed", out, plot;
};

void draw(const std::string& path, const std::string& title, const optimize::HorizonCosts& c,
          const SteadyState& both, const SteadyState& linear) {
  std::ostringstream script;
  script.precision(17);
  script << gnuplot_preamble("--plot", path) << "set title \"" << title << "\" noenhanced\n"
         << "set xlabel 'horizon T'\nset ylabel 'average cost (dB)'\nset grid\n"
         << "set key top right noenhanced\n$data << EOD\n";
  for (std::size_t t = 0; t < c.linear.size(); ++t)
    script << t + 1 << ' ' << to_db(c.two_sided[t]) << ' ' << to_db(c.linear[t]) << ' '
           << to_db(c.modulo[t]) << '\n';
  script << "EOD\nplot $data using 1:2 with lines lw 2 lc rgb '#000000' title 'Scheme 1, "
            "two-sided SI', \\\n     $data using 1:3 with lines lw 2 lc rgb '#1f77b4' title "
            "'Scheme 2, linear', \\\n     $data using 1:4 with lines lw 2 lc rgb '#d62728' "
            "title 'Scheme 3, modulo', \\\n     "
         << to_db(both.cost)
         << " with lines dt 2 lc rgb '#000000' title 'Theorem 2 bound', \\\n     "
         << to_db(linear.cost) << " with lines dt 2 lc rgb '#1f77b4' title 'linear, steady state'\n"
         << "\n";
  run_gnuplot(script.str(), path);
}

void run_horizon(const HorizonFlags& flags) {
  const ControlSetup setup = flags.control.setup();
  const SiModel si = flags.control.si();
  if (flags.horizon < 1 || flags.horizon > 20000)
    throw std::invalid_argument("--horizon = " + std::to_string(flags.horizon) +
                                " is outside the valid range [1, 20000]");
  if (!flags.plot.empty()) gnuplot_preamble("--plot", flags.plot);  // checked before any work
  optimize::EncoderSearchOptions options;
  options.representative = parse_representative(flags.control.representative);
  const auto schedule = flags.schedule == "adaptive" ? optimize::CoefficientSchedule::adaptive
                                                     : optimize::CoefficientSchedule::fixed;
  const auto costs = optimize::horizon_costs(setup, si, flags.horizon, schedule, options);
  std::ostringstream title;
  title.precision(6);
  title << "lambda = " << setup.lambda() << ", sigma_W^2 = " << setup.sigma_w2()
        << ", SNR = " << to_db(setup.snr()) << " dB, q = " << setup.q() << ", r = " << setup.r()
        << ", " << si.describe() << ", " << flags.schedule << " modulo coefficients";
  std::string csv = "# " + provenance_line() + " | " + title.str() +
                    "\nT,two_sided_cost,linear_cost,modulo_cost\n";
  for (std::size_t t = 0; t < costs.linear.size(); ++t)
    csv += std::to_string(t + 1) + "," + number17(costs.two_sided[t]) + "," +
           number17(costs.linear[t]) + "," + number17(costs.modulo[t]) + "\n";
  if (flags.out.empty())
    std::cout << csv;
  else
    write_file_atomically(flags.out, csv);
  if (!flags.plot.empty())
    draw(flags.plot, title.str(), costs, two_sided_steady_state(setup, si),
         linear_steady_state(setup, si));
}

}  // namespace

void add_horizon_command(CLI::App& app) {
  auto flags = std::make_shared<HorizonFlags>();
  CLI::App* command = app.add_subcommand(
      "horizon",
      "finite-horizon expected average cost Jbar_T, T = 1..horizon, of Schemes 1-3 (the "
      "deterministic counterpart of the paper's Fig. 3), as CSV");
  add_control_options(*command, flags->control);
  command->add_option("--horizon", flags->horizon, "largest horizon T, in [1, 20000]")->required();
  command
      ->add_option("--schedule", flags->schedule,
                   "modulo coefficients: fixed (the steady-state optimum) or adaptive "
                   "(re-optimized for each step's SI ratio)")
      ->check(CLI::IsMember({"fixed", "adaptive"}))
      ->capture_default_str();
  command->add_option("--out", flags->out, "write the CSV to FILE (atomically) instead of stdout");
  command->add_option("--plot", flags->plot, "draw the curves with gnuplot to FILE.png or .svg");
  command->callback([flags] { run_horizon(*flags); });
}

}  // namespace modjscc::cli
