#pragma once
// The part one shard of `simulate --shard K/N` writes, and the merge of the parts back into the
// complete checkpoint of the job (from which `simulate` writes exactly its unsharded file).
//
// A simulation part (job_parts.hpp) of job "runs R | horizon T | SIGNATURE": the line
// "arguments [JSON list]" (the job's command-line arguments, without --out and --shard), then
// for each block b of the share, in order, "block b" and its summary (summary_text.hpp).

#include <string>
#include <vector>

#include "job_parts.hpp"
#include "modjscc/api/simulate_job.hpp"

namespace modjscc::cli {

/// The part of `shard` of the job with `signature` (api::signature), `runs` runs of `horizon`
/// steps, and the summaries of the share's blocks.
std::string simulation_part_text(const std::vector<std::string>& arguments,
                                 const std::string& signature, long runs, int horizon,
                                 const api::Shard& shard,
                                 const std::vector<simulate::RunSummary>& blocks);

/// Whether a part is a simulation's.
bool is_simulation_part(const JobPart& part);

/// What the parts of a job hold together.
struct MergedSimulation {
  std::vector<std::string> arguments;       ///< the job's arguments
  std::string signature;                    ///< its api::signature
  simulate::SimulationCheckpoint complete;  ///< every block, folded in block order
};

/// The parts' job and its complete checkpoint. Throws std::invalid_argument as
/// shares_in_order() does, and naming the file for a part whose blocks are damaged, missing,
/// repeated or of the wrong size.
MergedSimulation merge_simulation_parts(const std::vector<JobPart>& parts);

}  // namespace modjscc::cli
