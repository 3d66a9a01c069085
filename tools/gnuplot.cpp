#include "gnuplot.hpp"

#include <cstdio>
#include <stdexcept>

namespace modjscc::cli {
namespace {

std::string extension_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(dot + 1);
}

std::string temporary_for(const std::string& path) {
  return path + ".tmp." + extension_of(path);
}

}  // namespace

std::string gnuplot_preamble(const std::string& flag, const std::string& path) {
  const std::string extension = extension_of(path);
  if (extension != "png" && extension != "svg")
    throw std::invalid_argument(flag + " = '" + path + "' must end in .png or .svg");
  return std::string(extension == "svg"
                         ? "set terminal svg size 960,680 dynamic enhanced font 'Sans,12'\n"
                         : "set terminal pngcairo size 1200,850 enhanced font 'Sans,12'\n") +
         "set output '" + temporary_for(path) + "'\n";
}

void run_gnuplot(const std::string& script, const std::string& path) {
  const std::string temporary = temporary_for(path);
  FILE* gnuplot = popen("gnuplot 2>&1", "w");
  if (!gnuplot) throw std::runtime_error("cannot start gnuplot (is it installed?)");
  const std::string text = script + "\nset output\n";
  std::fwrite(text.data(), 1, text.size(), gnuplot);
  if (pclose(gnuplot) != 0 || std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("gnuplot failed to draw '" + path + "' (is gnuplot installed?)");
  }
}

}  // namespace modjscc::cli
