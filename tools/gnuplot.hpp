#pragma once
// Pictures with gnuplot. No character of a user's path ever reaches gnuplot: it runs (without a
// shell) in a private temporary folder and writes a fixed file name there, which the tool then
// writes to the path (output_files.hpp); its messages are kept and reported on failure.

#include <string>

namespace modjscc::cli {

/// One picture to draw, .png or .svg.
class GnuplotPicture {
 public:
  /// Checks `path` before any work: it ends in .png or .svg and can be written. Throws
  /// invalid_parameter naming `field` (the flag's field, e.g. "plot").
  GnuplotPicture(const std::string& field, std::string path);

  /// "set terminal ...\nset output '<fixed name>'\n": the start of the picture's script.
  std::string preamble() const;

  /// Runs gnuplot on `script` (which starts with preamble()) and writes the picture to the path.
  /// Throws std::runtime_error with gnuplot's own message when it is missing or fails.
  void draw(const std::string& script) const;

  const std::string& path() const { return path_; }

 private:
  std::string path_, extension_;
};

/// `text` as a gnuplot double-quoted string: quotes and backslashes escaped, line breaks as \n.
std::string gnuplot_quoted(const std::string& text);

}  // namespace modjscc::cli
