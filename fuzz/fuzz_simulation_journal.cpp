// The checkpoint of `simulate --out` (tools/simulation_journal.hpp): the input is the journal
// file. Its first byte chooses how: bit 0 appends the checksum line the rest lacks (so that the
// fuzzer reaches the reader behind the checksum), bits 1-4 the horizon T (1 to 16) it is read
// with. A state loaded must have T steps in every summary and save and load to itself.

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "checksum.hpp"
#include "fuzz_check.hpp"
#include "simulation_journal.hpp"

namespace {

using modjscc::cli::checksum;
using modjscc::cli::SimulationJournal;
using modjscc::simulate::RunSummary;
using modjscc::simulate::SimulationCheckpoint;

const std::string signature = "modjscc simulate journal | fuzz";

// Equal to the bit but for NaN's payload (%a writes a NaN as "nan" or "-nan").
bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

bool same(const RunSummary& a, const RunSummary& b) {
  return a.runs == b.runs && same(a.power_total, b.power_total) &&
         same(a.power_squares, b.power_squares) && same(a.mean, b.mean) &&
         same(a.squares, b.squares);
}

bool same(const SimulationCheckpoint& a, const SimulationCheckpoint& b) {
  if (!same(a.folded, b.folded) || !same(a.current, b.current)) return false;
  if (a.blocks.size() != b.blocks.size()) return false;
  for (std::size_t i = 0; i < a.blocks.size(); ++i)
    if (!same(a.blocks[i], b.blocks[i])) return false;
  return true;
}

bool has_steps(const RunSummary& summary, int horizon) {
  const auto steps = static_cast<std::size_t>(horizon);
  return summary.mean.size() == steps && summary.squares.size() == steps;
}

bool ends_with_its_checksum(const std::string& text) {
  const std::size_t line = 9 + 16 + 1;  // "checksum " HEX "\n"
  return text.size() >= line &&
         text.substr(text.size() - line) ==
             "checksum " + checksum(text.substr(0, text.size() - line)) + "\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const modjscc::fuzz::ScratchFolder scratch;
  if (size == 0) return 0;
  std::string text = modjscc::fuzz::text_of(data + 1, size - 1);
  if (data[0] & 1) text += "checksum " + checksum(text) + "\n";
  const int horizon = 1 + (data[0] >> 1) % 16;
  const std::string path = scratch.file("simulate.csv.partial");
  modjscc::fuzz::write_file(path, text);
  std::optional<SimulationCheckpoint> state;
  try {
    state = SimulationJournal(path, signature).load(horizon);
  } catch (const std::invalid_argument&) {  // another job's
    FUZZ_CHECK(text.compare(0, signature.size() + 1, signature + "\n") != 0);
    return 0;
  } catch (const std::runtime_error&) {  // damaged
    return 0;
  }
  FUZZ_CHECK(state.has_value());  // the file exists
  FUZZ_CHECK(ends_with_its_checksum(text));
  FUZZ_CHECK(has_steps(state->folded, horizon) && has_steps(state->current, horizon));
  for (const RunSummary& block : state->blocks) FUZZ_CHECK(has_steps(block, horizon));
  // What is loaded saves and loads to itself, to the bit.
  const SimulationJournal copy(scratch.file("copy.partial"), signature);
  copy.save(*state);
  const std::optional<SimulationCheckpoint> again = copy.load(horizon);
  FUZZ_CHECK(again && same(*again, *state));
  copy.remove();
  return 0;
}
