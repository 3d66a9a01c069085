#include "plot_command.hpp"

#include <cstdio>
#include <exception>
#include <memory>
#include <sstream>

#include "gnuplot.hpp"
#include "grid_range.hpp"
#include "modjscc/core/closed_forms.hpp"
#include "modjscc/optimize/encoder_search.hpp"
#include "modjscc/quadrature/kochman_zamir.hpp"
#include "modjscc/quadrature/power.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "provenance.hpp"
#include "setting_flags.hpp"

namespace modjscc::cli {
namespace {

// The schemes of the paper's Fig. 2: Chen and Tuncel's tuple (Delta, alpha, beta) as a centroid
// encoder, and Kochman and Zamir's (delta, gamma).
constexpr double chen_tuncel_delta = 3.15, chen_tuncel_alpha = 0.8, chen_tuncel_beta = -1.15;
constexpr double kochman_zamir_delta = 2.25, kochman_zamir_gamma = 1.05;

struct PlotFlags {
  SettingFlags setting;
  std::string snr_db = "-10:40:1", out;
  bool quiet = false;
};

struct Curve {
  const char* column;
  const char* title;
};

const Curve curves[] = {
    {"no_si_db", "no SI: 1 + SNR"},
    {"linear_db", "linear, receiver SI"},
    {"optimized_lattice_db", "optimized modulo (lattice), MMSE decoder"},
    {"optimized_centroid_db", "optimized modulo (centroid), MMSE decoder"},
    {"chen_tuncel_db", "Chen-Tuncel (3.15, 0.8, -1.15), centroid, MMSE decoder"},
    {"kochman_zamir_mmse_db", "Kochman-Zamir (2.25, 1.05), MMSE decoder"},
    {"kochman_zamir_linear_db", "Kochman-Zamir (2.25, 1.05), modulo-then-linear decoder"},
    {"two_sided_db", "two-sided SI bound"},
};
constexpr std::size_t curve_count = sizeof curves / sizeof curves[0];

// All curves at one SNR, in the order of `curves`, in dB.
std::vector<double> sdr_row(const Setting& s) {
  optimize::EncoderSearchOptions search;
  search.parallel = false;  // the SNR points run in parallel instead
  auto optimized = [&](Representative representative) {
    search.representative = representative;
    return optimize::optimize_encoder(s, search).sdr;
  };
  const ModuloEncoder chen_tuncel(chen_tuncel_alpha, chen_tuncel_beta, chen_tuncel_delta,
                                  Representative::centroid);
  quadrature::SdrOptions serial;
  serial.parallel = false;
  const ModuloEncoder kochman_zamir =
      quadrature::kochman_zamir_encoder(kochman_zamir_delta, kochman_zamir_gamma);
  return {to_db(sdr_no_si(s)),
          to_db(sdr_linear(s)),
          to_db(optimized(Representative::lattice)),
          to_db(optimized(Representative::centroid)),
          to_db(quadrature::sdr_modulo(chen_tuncel, s, serial).sdr),
          to_db(quadrature::sdr_modulo(kochman_zamir, s, serial).sdr),
          to_db(quadrature::sdr_kochman_zamir_linear_decoder(kochman_zamir_delta,
                                                             kochman_zamir_gamma, s)),
          to_db(sdr_two_sided(s))};
}

void draw(const std::string& out, const std::string& title, const std::vector<double>& snrs,
          const std::vector<std::vector<double>>& rows) {
  std::ostringstream script;
  script.precision(17);
  script << gnuplot_preamble("--out", out);
  script << "set title \"" << title << "\" noenhanced\n"
         << "set xlabel 'SNR (dB)'\nset ylabel 'SDR (dB)'\nset grid\nset key top left noenhanced\n"
         << "$data << EOD\n";
  for (std::size_t i = 0; i < snrs.size(); ++i) {
    script << snrs[i];
    for (double v : rows[i]) script << ' ' << v;
    script << '\n';
  }
  script << "EOD\nplot ";
  const char* styles[curve_count] = {"lc rgb '#777777' dt 3",      "lc rgb '#1f77b4' dt 2",
                                     "lc rgb '#d62728' lw 2",      "lc rgb '#ff7f0e' lw 2",
                                     "lc rgb '#2ca02c' pt 6",      "lc rgb '#9467bd' pt 4",
                                     "lc rgb '#8c564b' pt 8 dt 4", "lc rgb '#000000' dt 1"};
  for (std::size_t c = 0; c < curve_count; ++c) {
    const bool points = c >= 4 && c <= 6;
    script << (c ? ", \\\n     " : "") << "$data using 1:" << c + 2 << " with "
           << (points ? "linespoints" : "lines") << " " << styles[c] << " title '"
           << curves[c].title << "'";
  }
  run_gnuplot(script.str(), out);
}

void run_plot(const PlotFlags& flags, const std::string& title_prefix) {
  gnuplot_preamble("--out", flags.out);  // checks the extension before any work
  const std::string extension = flags.out.substr(flags.out.rfind('.') + 1);
  const auto snrs = parse_grid("--snr-db", flags.snr_db, -300, 300);
  const Setting base(flags.setting.px, flags.setting.noise_power(), 1.0);
  std::vector<Setting> settings;
  for (double snr_db : snrs) settings.push_back(Setting::from_snr_db(base.px(), base.pz(), snr_db));

  std::vector<std::vector<double>> rows(snrs.size());
  Progress progress(snrs.size(), 0, flags.quiet);
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t i = 0; i < snrs.size(); ++i) {
    try {
      rows[i] = sdr_row(settings[i]);
    } catch (...) {
#pragma omp critical(modjscc_plot_error)
      if (!error) error = std::current_exception();
    }
#pragma omp critical(modjscc_plot_progress)
    progress.step();
  }
  progress.finish();
  if (error) std::rethrow_exception(error);

  std::ostringstream title;
  title.precision(6);
  title << title_prefix << "SDR vs SNR: P_X = " << base.px() << ", P_Z = " << base.pz()
        << " (P_X/P_Z = " << to_db(1 / base.si_noise_ratio()) << " dB)";
  std::string csv = "# " + provenance_line() + " | " + title.str() + "\nsnr_db";
  for (const Curve& c : curves) csv += std::string(",") + c.column;
  csv += "\n";
  for (std::size_t i = 0; i < snrs.size(); ++i) {
    csv += number17(snrs[i]);
    for (double v : rows[i]) csv += "," + number17(v);
    csv += "\n";
  }
  const std::string data_path = flags.out.substr(0, flags.out.size() - extension.size()) + "csv";
  write_file_atomically(data_path, csv);
  draw(flags.out, title.str(), snrs, rows);
  std::printf("wrote %s and %s\n", flags.out.c_str(), data_path.c_str());
}

// --out (the picture; its data go beside it) and --quiet.
void add_picture_options(CLI::App& command, PlotFlags& flags) {
  CLI::Option* out = command.add_option(
      "--out", flags.out, "picture, .png or .svg; its data go to the same name with .csv");
  if (flags.out.empty())
    out->required();
  else
    out->capture_default_str();
  command.add_flag("--quiet", flags.quiet, "no progress bar on stderr");
}

}  // namespace

void add_plot_commands(CLI::App& app) {
  CLI::App* plot = app.add_subcommand("plot", "draw a figure with gnuplot (and write its data)");
  plot->require_subcommand(1);
  auto flags = std::make_shared<PlotFlags>();
  CLI::App* sdr = plot->add_subcommand(
      "sdr",
      "SDR (dB) vs SNR (dB): no SI, linear, both optimized modulo families, Chen-Tuncel, "
      "Kochman-Zamir with the MMSE and with its own decoder, and the two-sided bound");
  add_setting_options(*sdr, flags->setting, false);
  sdr->add_option("--snr-db", flags->snr_db, "SNR grid in dB: START:STOP:STEP or a comma list")
      ->capture_default_str();
  add_picture_options(*sdr, *flags);
  sdr->callback([flags] {
    if (flags->setting.pz_option->count() + flags->setting.si_correlation_option->count() == 0)
      throw CLI::RequiredError("--pz or --si-correlation");
    run_plot(*flags, "");
  });

  CLI::App* reproduce =
      app.add_subcommand("reproduce", "redraw a figure of the paper at its actual setting");
  reproduce->require_subcommand(1);
  auto fig2 = std::make_shared<PlotFlags>();
  CLI::App* fig2_command = reproduce->add_subcommand(
      "fig2",
      "the paper's Fig. 2 at the setting of its published curves: rho_c = 0.9 "
      "(P_Z/P_X = 0.2346, though the caption says 1/9), SNR 7..16 dB");
  fig2->out = "fig2.png";
  fig2->snr_db = "7:16:0.5";
  add_picture_options(*fig2_command, *fig2);
  fig2_command->callback([fig2] {
    fig2->setting.px = 1.0;
    fig2->setting.si_correlation = 0.9;
    run_plot(*fig2, "Paper's Fig. 2 (rho_c = 0.9): ");
  });
}

}  // namespace modjscc::cli
