#pragma once
// The provenance line at the top of every file the tool writes: version, git revision and the
// command that wrote it.

#include <string>

namespace modjscc::cli {

/// Remembers the command line (call once, from main).
void record_command_line(int argc, char** argv);
/// The recorded command line, arguments with spaces or quotes single-quoted.
std::string command_line();
/// "modjscc 0.1.0 (git <revision>) | <command line>".
std::string provenance_line();

}  // namespace modjscc::cli
