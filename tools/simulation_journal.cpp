#include "simulation_journal.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "checksum.hpp"
#include "output.hpp"
#include "output_files.hpp"

namespace modjscc::cli {
namespace {

std::string hex(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

}  // namespace

std::optional<simulate::SimulationCheckpoint> SimulationJournal::load(int horizon) const {
  std::ifstream in(path_, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.compare(0, signature_.size() + 1, signature_ + "\n") != 0)
    throw std::invalid_argument(path_ +
                                " is the journal of another job; remove it to start "
                                "this one");
  // The last line is the checksum of everything before it.
  const std::size_t last = text.rfind("checksum ");
  if (last == std::string::npos ||
      text.substr(last) != "checksum " + checksum(text.substr(0, last)) + "\n")
    throw std::runtime_error(path_ +
                             " is damaged (its checksum does not match); remove it to "
                             "start the job again");
  std::istringstream lines(text.substr(signature_.size() + 1, last - signature_.size() - 1));
  simulate::SimulationCheckpoint state;
  std::string line;
  std::getline(lines, line);
  std::istringstream head(line);
  std::string power, power_squares;
  head >> state.runs_done >> power >> power_squares;
  state.power_total = std::strtod(power.c_str(), nullptr);
  state.power_squares = std::strtod(power_squares.c_str(), nullptr);
  for (int t = 0; t < horizon && std::getline(lines, line); ++t) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) break;
    state.mean.push_back(std::strtod(line.substr(0, space).c_str(), nullptr));
    state.squares.push_back(std::strtod(line.substr(space + 1).c_str(), nullptr));
  }
  if (!head || state.mean.size() != static_cast<std::size_t>(horizon))
    throw std::runtime_error(path_ + " is damaged; remove it to start the job again");
  return state;
}

void SimulationJournal::save(const simulate::SimulationCheckpoint& state) const {
  std::string text = signature_ + "\n" + std::to_string(state.runs_done) + " " +
                     hex(state.power_total) + " " + hex(state.power_squares) + "\n";
  for (std::size_t t = 0; t < state.mean.size(); ++t)
    text += hex(state.mean[t]) + " " + hex(state.squares[t]) + "\n";
  write_output(path_, text + "checksum " + checksum(text) + "\n");
}

void SimulationJournal::remove() const {
  std::remove(path_.c_str());
}

}  // namespace modjscc::cli
