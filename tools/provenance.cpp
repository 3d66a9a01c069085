#include "provenance.hpp"

#include <algorithm>
#include <cstdio>

#include "version.hpp"

namespace modjscc::cli {
namespace {

bool is_control(char c) {
  return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
}

std::string& recorded() {
  static std::string line = "modjscc";
  return line;
}

// An argument as a shell reads it back, on one line: bare, in '...', or, with control characters
// (a newline in a file name would break the provenance line of a CSV), in $'...' with escapes.
std::string quoted(const std::string& argument) {
  if (std::none_of(argument.begin(), argument.end(), is_control)) {
    if (!argument.empty() && argument.find_first_of(" \"'\\$") == std::string::npos)
      return argument;
    std::string out = "'";
    for (char c : argument) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
  }
  std::string out = "$'";
  for (char c : argument) {
    if (c == '\'' || c == '\\') {
      out += std::string("\\") + c;
    } else if (is_control(c)) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned char>(c));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

void record_command_line(int argc, char** argv) {
  std::string line = "modjscc";
  for (int i = 1; i < argc; ++i) line += " " + quoted(argv[i]);
  recorded() = line;
}

std::string command_line() {
  return recorded();
}

std::string provenance_line() {
  return version_line() + " | " + command_line();
}

}  // namespace modjscc::cli
