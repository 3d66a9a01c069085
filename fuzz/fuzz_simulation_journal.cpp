// The checkpoint of `simulate --out` (tools/simulation_journal.hpp): the input is the journal
// file. Its first byte chooses how: bit 0 appends the checksum line the rest lacks (so that the
// fuzzer reaches the reader behind the checksum), bit 1 asks for one step more than the file's
// lines hold. A state loaded must have the horizon asked for and save and load to itself.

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
  // The signature, the runs and power, then one line per step, then the checksum.
  const long lines = static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  const int horizon = static_cast<int>(std::clamp(lines - 3, 1L, 1000L)) + (data[0] & 2 ? 1 : 0);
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
  FUZZ_CHECK(state->mean.size() == static_cast<std::size_t>(horizon));
  FUZZ_CHECK(state->squares.size() == static_cast<std::size_t>(horizon));
  // What is loaded saves and loads to itself, to the bit.
  const SimulationJournal copy(scratch.file("copy.partial"), signature);
  copy.save(*state);
  const std::optional<SimulationCheckpoint> again = copy.load(horizon);
  FUZZ_CHECK(again && again->runs_done == state->runs_done);
  FUZZ_CHECK(same(again->power_total, state->power_total));
  FUZZ_CHECK(same(again->mean, state->mean) && same(again->squares, state->squares));
  copy.remove();
  return 0;
}
