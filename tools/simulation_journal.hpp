#pragma once
// The checkpoint of a long `modjscc simulate --out FILE` job, kept at FILE.partial so that a
// killed run resumes where it stopped, to the same bytes.

#include <optional>
#include <string>

#include "modjscc/simulate/closed_loop.hpp"

namespace modjscc::cli {

/// A signature line naming the job, then the accumulated state in hexadecimal floating point
/// (exact). Rewritten atomically after each block of runs, so a kill leaves the last one whole.
class SimulationJournal {
 public:
  SimulationJournal(std::string path, std::string signature)
      : path_(std::move(path)), signature_(std::move(signature)) {}

  /// The saved state of this job, if there is one. Throws std::invalid_argument when the file
  /// belongs to another job (it is left alone), std::runtime_error when it is unreadable.
  std::optional<simulate::SimulationCheckpoint> load(int horizon) const;
  /// Saves `state` atomically (std::runtime_error on I/O errors).
  void save(const simulate::SimulationCheckpoint& state) const;
  /// Deletes the journal, once the complete output is in place.
  void remove() const;

 private:
  std::string path_, signature_;
};

}  // namespace modjscc::cli
