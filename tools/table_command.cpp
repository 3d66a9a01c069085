#include "table_command.hpp"

#include <cstdlib>
#include <ctime>
#include <exception>
#include <iostream>
#include <memory>

#include "grid_range.hpp"
#include "modjscc/core/closed_forms.hpp"
#include "modjscc/optimize/encoder_search.hpp"
#include "optimize_command.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "row_journal.hpp"
#include "setting_flags.hpp"
#include "version.hpp"

// Rows are computed in parallel over grid points, each optimization single-threaded (so the
// result of a point does not depend on the schedule), and journaled as they finish. The
// output is assembled in grid order (SNR major) from the journal at the end and moved into
// place atomically; a rerun after a kill reads the journal and computes only what is missing.

namespace modjscc::cli {
namespace {

struct TableFlags {
  std::string snr_db = "-10:40:1", px_over_pz_db = "-10:30:1", out, format = "csv",
              representative = "lattice";
  bool quiet = false;
};

struct GridPoint {
  double snr_db, px_over_pz_db;
};

Record table_record(const GridPoint& point, const optimize::EncoderSearchResult& r) {
  const Setting setting = Setting::from_snr_db(1.0, from_db(-point.px_over_pz_db), point.snr_db);
  const double px_over_pz = 1.0 / setting.si_noise_ratio();
  Record record{{"snr_db", point.snr_db},
                {"px_over_pz_db", point.px_over_pz_db},
                {"rho", px_over_pz / (1 + px_over_pz)}};
  const Record optimum = optimum_fields(r);
  record.insert(record.end(), optimum.begin(), optimum.end());
  record.insert(record.end(), {{"sdr_linear", sdr_linear(setting)},
                               {"sdr_two_sided", sdr_two_sided(setting)},
                               {"status", to_string(r.status)}});
  return record;
}

// The start time, or SOURCE_DATE_EPOCH when set (the reproducible-builds convention), so that
// two runs can produce byte-identical files.
std::string utc_now() {
  std::time_t now = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    if (*epoch && *end == '\0') now = static_cast<std::time_t>(seconds);
  }
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buffer;
}

void run_table(const TableFlags& flags) {
  // Everything is validated before any work starts.
  // +-300 dB keeps every power ratio a normal double.
  const auto snrs = parse_grid("--snr-db", flags.snr_db, -300, 300);
  const auto sis = parse_grid("--px-over-pz-db", flags.px_over_pz_db, -300, 300);
  optimize::EncoderSearchOptions options;
  options.representative = parse_representative(flags.representative);
  options.parallel = false;  // the points run in parallel instead
  std::vector<GridPoint> grid;
  for (double snr_db : snrs)
    for (double si_db : sis) grid.push_back({snr_db, si_db});
  const bool csv = flags.format == "csv";
  const std::string command = "modjscc table --snr-db " + flags.snr_db + " --px-over-pz-db " +
                              flags.px_over_pz_db + " --representative " + flags.representative +
                              " --format " + flags.format;
  const std::string signature = "modjscc table journal | " + version_line() + " | " + command;
  const std::string provenance =
      "# " + version_line() + " | " + command + " | started " + utc_now();
  RowJournal journal(flags.out + ".partial", signature, provenance, grid.size());

  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (!journal.has(i)) missing.push_back(i);
  Progress progress(grid.size(), grid.size() - missing.size(), flags.quiet);
  // Exceptions must not leave an OpenMP region: the first is kept, the other points skipped.
  std::exception_ptr error;
  bool failed = false;
  auto keep_error = [&] {
#pragma omp critical(modjscc_table_error)
    if (!error) error = std::current_exception();
#pragma omp atomic write
    failed = true;
  };
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t m = 0; m < missing.size(); ++m) {
    bool stop;
#pragma omp atomic read
    stop = failed;
    if (stop) continue;
    std::string row;
    try {
      const GridPoint& point = grid[missing[m]];
      const auto result = optimize::optimize_encoder(
          Setting::from_snr_db(1.0, from_db(-point.px_over_pz_db), point.snr_db), options);
      const Record record = table_record(point, result);
      row = csv ? csv_row(record) : to_json(record);
    } catch (...) {
      keep_error();
      continue;
    }
#pragma omp critical(modjscc_table_journal)
    try {
      journal.append(missing[m], row);
      progress.step();
    } catch (...) {
      keep_error();
    }
  }
  progress.finish();
  if (error) std::rethrow_exception(error);  // finished rows stay in the journal

  std::string text;
  if (csv) {
    const auto& header = table_record(grid[0], optimize::EncoderSearchResult{});
    text += journal.header() + "\n" + csv_header(header) + "\n";
  }
  for (std::size_t i = 0; i < grid.size(); ++i) text += journal.row(i) + "\n";
  write_file_atomically(flags.out, text);
  journal.remove();
}

}  // namespace

void add_table_command(CLI::App& app) {
  auto flags = std::make_shared<TableFlags>();
  CLI::App* command = app.add_subcommand(
      "table",
      "the optimum encoder at every point of an (SNR, P_X/P_Z) grid, in parallel; a killed run "
      "resumes where it stopped when rerun with the same arguments");
  command
      ->add_option("--snr-db", flags->snr_db,
                   "SNR grid in dB: START:STOP:STEP (inclusive) or a comma list")
      ->capture_default_str();
  command
      ->add_option("--px-over-pz-db", flags->px_over_pz_db,
                   "SI quality grid, P_X/P_Z in dB: START:STOP:STEP or a comma list")
      ->capture_default_str();
  command->add_option("--out", flags->out, "output file (written atomically at the end)")
      ->required();
  command->add_option("--format", flags->format, "csv (with a provenance line) or jsonl")
      ->check(CLI::IsMember({"csv", "jsonl"}))
      ->capture_default_str();
  add_representative_option(*command, flags->representative);
  command->add_flag("--quiet", flags->quiet, "no progress bar on stderr");
  command->callback([flags] { run_table(*flags); });
}

}  // namespace modjscc::cli
