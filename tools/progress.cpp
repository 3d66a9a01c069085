#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace modjscc::cli {

Progress::Progress(std::size_t total, std::size_t done, bool quiet)
    : total_(total),
      done_(done),
      start_done_(done),
      enabled_(!quiet && ::isatty(STDERR_FILENO) == 1),
      started_(std::chrono::steady_clock::now()) {
  if (enabled_) draw();
}

void Progress::step() {
  ++done_;
  if (enabled_) draw();
}

void Progress::advance_to(std::size_t done) {
  done_ = done;
  if (enabled_) draw();
}

void Progress::finish() {
  if (enabled_) std::fputc('\n', stderr);
}

void Progress::draw() const {
  constexpr int width = 30;
  const double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(fraction * width);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const std::size_t fresh = done_ - start_done_;
  std::string eta = "--";
  if (fresh > 0) {
    const double seconds =
        elapsed / static_cast<double>(fresh) * static_cast<double>(total_ - done_);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", static_cast<long>(seconds) / 60,
                  static_cast<long>(seconds) % 60);
    eta = buffer;
  }
  std::fprintf(stderr, "\r[%s%s] %zu/%zu (%.1f%%) ETA %s  ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done_, total_, 100 * fraction,
               eta.c_str());
  std::fflush(stderr);
}

}  // namespace modjscc::cli
