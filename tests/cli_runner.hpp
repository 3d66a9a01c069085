#pragma once
// Runs the modjscc command-line tool as a user would (MODJSCC_CLI_PATH), for the CLI tests.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace modjscc::test {

struct CliRun {
  int status;
  std::string out, err;
};

// Runs the CLI with `arguments` (shell syntax), capturing stdout and stderr.
inline CliRun run_cli(const std::string& arguments, const std::string& environment = "") {
  const std::string err_file =
      testing::TempDir() + "modjscc_cli_stderr_" + std::to_string(::getpid()) + ".txt";
  const std::string command =
      environment + " " + MODJSCC_CLI_PATH + " " + arguments + " 2>" + err_file;
  CliRun result{};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "", "popen failed"};
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.out += buffer.data();
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  result.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  return result;
}

inline int lines(const std::string& text) {
  int count = 0;
  for (char c : text) count += c == '\n';
  return count;
}

/// Bad input: exit status 2 and one line on stderr that contains `expected`.
inline void expect_usage_error(const std::string& arguments, const std::string& expected) {
  const CliRun r = run_cli(arguments);
  EXPECT_EQ(r.status, 2) << arguments;
  EXPECT_EQ(lines(r.err), 1) << arguments << "\n" << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << arguments << "\n" << r.err;
}

/// Starts the CLI with `arguments` in the background and SIGKILLs it once the shell test
/// `ready` holds (e.g. "-s FILE": FILE is not empty), as a crash or a scheduler would.
/// Returns std::system's status (-1 when no shell ran).
inline int run_cli_until_killed(const std::string& arguments, const std::string& ready,
                                const std::string& environment = "") {
  const std::string script = "sh -c '" + environment + " " + MODJSCC_CLI_PATH + " " + arguments +
                             " & pid=$!; until [ " + ready +
                             " ]; do sleep 0.01; done; kill -9 $pid; wait $pid'";
  return std::system(script.c_str());
}

/// The shell test "FILE holds at least `count` lines", for run_cli_until_killed.
inline std::string has_lines(const std::string& file, int count) {
  return "$(cat " + file + " 2>/dev/null | wc -l) -ge " + std::to_string(count);
}

/// The whole file at `path` (empty when it is missing).
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// The keys of a one-line JSON object, in order, each followed by a comma.
inline std::string json_keys(const std::string& json) {
  std::string keys;
  for (std::size_t at = json.find('"'); at != std::string::npos;) {
    const std::size_t end = json.find('"', at + 1);
    if (json[end + 1] == ':') keys += json.substr(at + 1, end - at - 1) + ",";
    at = json.find('"', end + 1);
  }
  return keys;
}

}  // namespace modjscc::test
