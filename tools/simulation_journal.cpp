#include "simulation_journal.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "checksum.hpp"
#include "output.hpp"
#include "output_files.hpp"
#include "summary_text.hpp"

namespace modjscc::cli {

// The journal: the signature, the folded summary, "blocks N" and a share's N completed blocks,
// the block in progress, then the checksum of everything before it.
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
  const std::size_t last = text.rfind("checksum ");
  if (last == std::string::npos ||
      text.substr(last) != "checksum " + checksum(text.substr(0, last)) + "\n")
    throw std::runtime_error(path_ +
                             " is damaged (its checksum does not match); remove it to "
                             "start the job again");
  std::vector<std::string> lines;
  std::istringstream body(text.substr(signature_.size() + 1, last - signature_.size() - 1));
  for (std::string line; std::getline(body, line);) lines.push_back(line);
  try {
    simulate::SimulationCheckpoint state;
    std::size_t at = 0;
    state.folded = read_summary(lines, at, horizon);
    long blocks = -1;
    if (at >= lines.size() || std::sscanf(lines[at].c_str(), "blocks %ld", &blocks) != 1 ||
        blocks < 0)
      throw std::runtime_error("no block count");
    ++at;
    for (long b = 0; b < blocks; ++b) state.blocks.push_back(read_summary(lines, at, horizon));
    state.current = read_summary(lines, at, horizon);
    if (at != lines.size()) throw std::runtime_error("lines left over");
    return state;
  } catch (const std::runtime_error&) {
    throw std::runtime_error(path_ + " is damaged; remove it to start the job again");
  }
}

void SimulationJournal::save(const simulate::SimulationCheckpoint& state) const {
  std::string text = signature_ + "\n" + summary_text(state.folded) + "blocks " +
                     std::to_string(state.blocks.size()) + "\n";
  for (const simulate::RunSummary& block : state.blocks) text += summary_text(block);
  text += summary_text(state.current);
  write_output(path_, text + "checksum " + checksum(text) + "\n");
}

void SimulationJournal::remove() const {
  std::remove(path_.c_str());
}

}  // namespace modjscc::cli
