#include "summary_text.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace modjscc::cli {
namespace {

std::string hex(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

// The number a whole field holds (std::runtime_error unless it is one).
double read_hex(const std::string& field) {
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || *end != '\0') throw std::runtime_error("not a number: " + field);
  return value;
}

}  // namespace

std::string summary_text(const simulate::RunSummary& summary) {
  std::string text = "summary " + std::to_string(summary.runs) + " " + hex(summary.power_total) +
                     " " + hex(summary.power_squares) + "\n";
  for (std::size_t t = 0; t < summary.mean.size(); ++t)
    text += hex(summary.mean[t]) + " " + hex(summary.squares[t]) + "\n";
  return text;
}

simulate::RunSummary read_summary(const std::vector<std::string>& lines, std::size_t& at,
                                  int horizon) {
  if (at + static_cast<std::size_t>(horizon) >= lines.size())
    throw std::runtime_error("a summary is cut short");
  std::istringstream head(lines[at]);
  std::string word, power, power_squares;
  simulate::RunSummary summary;
  if (!(head >> word >> summary.runs >> power >> power_squares) || word != "summary" ||
      summary.runs < 0)
    throw std::runtime_error("a summary's first line is damaged");
  summary.power_total = read_hex(power);
  summary.power_squares = read_hex(power_squares);
  for (int t = 1; t <= horizon; ++t) {
    const std::string& line = lines[at + static_cast<std::size_t>(t)];
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) throw std::runtime_error("a summary line is damaged");
    summary.mean.push_back(read_hex(line.substr(0, space)));
    summary.squares.push_back(read_hex(line.substr(space + 1)));
  }
  at += static_cast<std::size_t>(horizon) + 1;
  return summary;
}

}  // namespace modjscc::cli
