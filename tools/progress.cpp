#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>
#include <utility>

#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "request_flags.hpp"

namespace modjscc::cli {
namespace {

// "1h02m", "3m05s" or "12s".
std::string duration_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, s % 3600 / 60);
  else if (s >= 60)
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  return buffer;
}

}  // namespace

void add_progress_flags(CLI::App& command, ProgressOptions& options) {
  command.add_flag("--quiet", options.quiet, "no progress bar or status lines on stderr");
  add_parsed(
      command, "progress_interval", options.interval_seconds,
      [](const std::string& field, const std::string& text) {
        const double seconds = api::parse_number(field, text);
        if (!(seconds >= 0 && seconds <= 86400))
          throw invalid_parameter(field, seconds, "[0, 86400]");
        return seconds;
      },
      "when stderr is not a terminal (a log), a status line (done/total, rate, ETA) every SECONDS; "
      "0 turns it off")
      ->type_name("SECONDS")
      ->default_str("30");
}

Progress::Progress(std::size_t total, std::size_t done, const ProgressOptions& options,
                   std::string job, std::string unit)
    : total_(total),
      done_(done),
      start_done_(done),
      bar_(!options.quiet && ::isatty(STDERR_FILENO) == 1),
      log_(!options.quiet && !bar_ && options.interval_seconds > 0),
      interval_(options.interval_seconds),
      job_(std::move(job)),
      unit_(std::move(unit)),
      started_(std::chrono::steady_clock::now()),
      last_line_(started_) {
  if (bar_) draw();
}

void Progress::step() {
  ++done_;
  report();
}

void Progress::advance_to(std::size_t done) {
  done_ = done;
  report();
}

void Progress::report() {
  if (bar_) draw();
  if (!log_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_line_).count() < interval_) return;
  last_line_ = now;
  status_line(false);
}

void Progress::finish() {
  if (bar_) std::fputc('\n', stderr);
  if (log_ && wrote_line_) status_line(true);
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void Progress::status_line(bool final) {
  const double seconds = elapsed();
  const std::size_t fresh = done_ - start_done_;
  const double rate = seconds > 0 ? static_cast<double>(fresh) / seconds : 0;
  const double percent =
      total_ ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0;
  std::string tail;
  if (final)
    tail = "done in " + duration_text(seconds);
  else
    tail = rate > 0 ? "ETA " + duration_text(static_cast<double>(total_ - done_) / rate) : "ETA --";
  std::fprintf(stderr, "modjscc %s: %zu/%zu %s (%.1f%%), %.3g %s/s, %s\n", job_.c_str(), done_,
               total_, unit_.c_str(), percent, rate, unit_.c_str(), tail.c_str());
  std::fflush(stderr);
  wrote_line_ = true;
}

void Progress::draw() const {
  constexpr int width = 30;
  const double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(fraction * width);
  const std::size_t fresh = done_ - start_done_;
  std::string eta = "--";
  if (fresh > 0)
    eta =
        duration_text(elapsed() / static_cast<double>(fresh) * static_cast<double>(total_ - done_));
  std::fprintf(stderr, "\r[%s%s] %zu/%zu (%.1f%%) ETA %s  ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done_, total_, 100 * fraction,
               eta.c_str());
  std::fflush(stderr);
}

}  // namespace modjscc::cli
