#pragma once
// Pictures with gnuplot: the terminal for a .png or .svg path, and running a script so that the
// picture appears atomically (drawn to a temporary file, then renamed).

#include <string>

namespace modjscc::cli {

/// "set terminal ...\nset output '<temporary>'\n" for `path` ending in .png or .svg; throws
/// std::invalid_argument naming `flag` otherwise.
std::string gnuplot_preamble(const std::string& flag, const std::string& path);

/// Runs gnuplot on `script` (which starts with gnuplot_preamble(path)) and moves the picture to
/// `path`. Throws std::runtime_error when gnuplot is missing or fails.
void run_gnuplot(const std::string& script, const std::string& path);

}  // namespace modjscc::cli
