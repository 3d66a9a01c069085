#pragma once
// The part file one shard of a job writes (`table --shard`, `simulate --shard`), and the checks
// `merge` makes of a set of them before it reads their contents.
//
// A part: "modjscc KIND part | VERSION | shard K/N | JOB" (JOB: what identifies the whole job,
// the same in all its parts), the kind's lines, then "checksum C" over everything before it.

#include <string>
#include <vector>

#include "modjscc/api/text_input.hpp"

namespace modjscc::cli {

struct JobPart {
  std::string path, kind, job;
  api::Shard shard;
  std::vector<std::string> lines;  ///< between the first line and the checksum
};

/// The text of a part.
std::string job_part_text(const std::string& kind, const std::string& job, const api::Shard& shard,
                          const std::string& lines);

/// The part at `path`, its checksum and version checked. Throws std::invalid_argument naming
/// the file when it is unreadable, not a part, truncated, damaged or of another version.
JobPart read_job_part(const std::string& path);

/// The parts of one job, one per share, in share order. Throws std::invalid_argument naming the
/// file for a part of another kind or job or a repeated share, and the share for a missing one.
std::vector<const JobPart*> shares_in_order(const std::vector<JobPart>& parts);

/// Refuses a part: std::invalid_argument "merge: 'PATH' WHY".
[[noreturn]] void refuse_part(const std::string& path, const std::string& why);

}  // namespace modjscc::cli
