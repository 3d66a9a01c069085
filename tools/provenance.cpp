#include "provenance.hpp"

#include "version.hpp"

namespace modjscc::cli {
namespace {

std::string& recorded() {
  static std::string line = "modjscc";
  return line;
}

std::string quoted(const std::string& argument) {
  if (!argument.empty() && argument.find_first_of(" \t\"'\\$") == std::string::npos)
    return argument;
  std::string out = "'";
  for (char c : argument) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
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
