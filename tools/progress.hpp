#pragma once
// How a long job reports on stderr: a bar with ETA on a terminal; in a log (stderr not a
// terminal, e.g. a Slurm job's), a one-line status every --progress-interval seconds.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstddef>
#include <string>

namespace modjscc::cli {

struct ProgressOptions {
  bool quiet = false;            ///< neither bar nor status lines
  double interval_seconds = 30;  ///< between status lines in a log; 0: none
};

/// --quiet and --progress-interval SECONDS (in [0, 86400]) on `command`.
void add_progress_flags(CLI::App& command, ProgressOptions& options);

class Progress {
 public:
  /// `total` steps of `unit` ("points", "runs") for the job `job` ("table"), of which `done`
  /// are finished already.
  Progress(std::size_t total, std::size_t done, const ProgressOptions& options, std::string job,
           std::string unit);
  /// One more step finished (call from one thread at a time).
  void step();
  /// `done` steps finished in all.
  void advance_to(std::size_t done);
  /// Ends the bar's line; in a log that had status lines, one last line with the time taken.
  void finish();

 private:
  void report();
  void draw() const;
  void status_line(bool final);
  double elapsed() const;
  std::size_t total_, done_, start_done_;
  bool bar_, log_;
  double interval_;
  std::string job_, unit_;
  std::chrono::steady_clock::time_point started_, last_line_;
  bool wrote_line_ = false;
};

}  // namespace modjscc::cli
