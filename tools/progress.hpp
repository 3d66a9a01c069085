#pragma once
// A progress bar with ETA on stderr, drawn only when stderr is a terminal.

#include <chrono>
#include <cstddef>

namespace modjscc::cli {

class Progress {
 public:
  /// `total` steps, of which `done` are finished already; silent when `quiet` or when stderr
  /// is not a terminal.
  Progress(std::size_t total, std::size_t done, bool quiet);
  /// One more step finished (call from one thread at a time).
  void step();
  /// `done` steps finished in all.
  void advance_to(std::size_t done);
  /// Ends the bar's line.
  void finish();

 private:
  void draw() const;
  std::size_t total_, done_, start_done_;
  bool enabled_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace modjscc::cli
