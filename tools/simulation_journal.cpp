#include "simulation_journal.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "output.hpp"

namespace modjscc::cli {
namespace {

std::string hex(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

}  // namespace

std::optional<simulate::SimulationCheckpoint> SimulationJournal::load(int horizon) const {
  std::ifstream in(path_);
  if (!in) return std::nullopt;
  std::string signature;
  std::getline(in, signature);
  if (signature != signature_)
    throw std::invalid_argument(path_ +
                                " is the journal of another job; remove it to start "
                                "this one");
  simulate::SimulationCheckpoint state;
  std::string line;
  std::getline(in, line);
  std::istringstream head(line);
  std::string power;
  head >> state.runs_done >> power;
  state.power_total = std::strtod(power.c_str(), nullptr);
  for (int t = 0; t < horizon && std::getline(in, line); ++t) {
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
  std::string text =
      signature_ + "\n" + std::to_string(state.runs_done) + " " + hex(state.power_total) + "\n";
  for (std::size_t t = 0; t < state.mean.size(); ++t)
    text += hex(state.mean[t]) + " " + hex(state.squares[t]) + "\n";
  write_file_atomically(path_, text);
}

void SimulationJournal::remove() const {
  std::remove(path_.c_str());
}

}  // namespace modjscc::cli
