#include "gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "modjscc/core/invalid_parameter.hpp"
#include "output_files.hpp"

extern char** environ;

namespace modjscc::cli {
namespace {

std::string extension_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(dot + 1);
}

std::string whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A private folder under $TMPDIR (or /tmp), removed with everything in it when done.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/modjscc-gnuplot-XXXXXX";
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot make a temporary folder for gnuplot: " +
                               std::string(std::strerror(errno)));
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Runs gnuplot in `folder` with `script` on its stdin and its output in gnuplot.log; returns
// its exit status (-1 when it could not start).
int run_in(const std::filesystem::path& folder, const std::string& script) {
  int input[2];
  if (::pipe(input) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, input[1]);
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "gnuplot.log",
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  char* argv[] = {const_cast<char*>("gnuplot"), nullptr};
  const int spawned = ::posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(input[0]);
  if (spawned != 0) {
    ::close(input[1]);
    return -1;
  }
  // gnuplot may stop reading early (an error): that must not kill the tool with SIGPIPE.
  void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
  for (std::size_t done = 0; done < script.size();) {
    const ssize_t n = ::write(input[1], script.data() + done, script.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(input[1]);
  std::signal(SIGPIPE, previous);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

GnuplotPicture::GnuplotPicture(const std::string& field, std::string path)
    : path_(std::move(path)), extension_(extension_of(path_)) {
  if (extension_ != "png" && extension_ != "svg")
    throw invalid_parameter(field, path_, "a .png or .svg file", "must end in .png or .svg");
  check_output_file(field, path_);
}

std::string GnuplotPicture::preamble() const {
  return std::string(extension_ == "svg"
                         ? "set terminal svg size 960,680 dynamic enhanced font 'Sans,12'\n"
                         : "set terminal pngcairo size 1200,850 enhanced font 'Sans,12'\n") +
         "set output 'picture." + extension_ + "'\n";
}

void GnuplotPicture::draw(const std::string& script) const {
  const TemporaryFolder folder;
  const int status = run_in(folder.path(), script + "\nset output\n");
  const std::filesystem::path picture = folder.path() / ("picture." + extension_);
  if (status == -1) throw std::runtime_error("cannot start gnuplot (is it installed?)");
  std::error_code missing;
  if (status != 0 || std::filesystem::file_size(picture, missing) == 0 || missing) {
    std::string log = whole_file(folder.path() / "gnuplot.log");
    std::string first;
    std::istringstream lines(log);
    for (std::string line; std::getline(lines, line);)
      if (line.find_first_not_of(" \t^") != std::string::npos)
        first += (first.empty() ? "" : " ") + line;
    throw std::runtime_error("gnuplot failed to draw '" + path_ + "'" +
                             (first.empty() ? "" : ": " + first.substr(0, 300)));
  }
  write_output(path_, whole_file(picture));
}

std::string gnuplot_quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\')
      out += std::string("\\") + c;
    else if (c == '\n')
      out += "\\n";
    else if (static_cast<unsigned char>(c) >= 0x20)
      out += c;
  }
  return out + "\"";
}

}  // namespace modjscc::cli
