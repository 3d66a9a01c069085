#pragma once
// The output of `table`, whole or as the part one shard of it writes, and the merge of parts
// back into exactly the file one unsharded run writes.
//
// A part: "modjscc table part | VERSION | COMMAND | format F | shard K/N | points P", the
// unsharded run's header (its provenance line), one "index<TAB>checksum<TAB>row" line per point
// of the share, then "checksum C" over everything before it.

#include <string>
#include <vector>

#include "modjscc/api/text_input.hpp"

namespace modjscc::cli {

/// The table file: the header line and the column line for CSV, then the rows in grid order.
std::string table_text(const std::string& header, bool csv, const std::vector<std::string>& rows);

/// The part of share `shard` of the job `command` (P = rows.size() points; only the share's
/// rows are read).
std::string table_part_text(const std::string& command, const std::string& format,
                            const std::string& header, const api::Shard& shard,
                            const std::vector<std::string>& rows);

/// The table file the parts at `paths` make up. Throws std::invalid_argument, naming the file,
/// for a part that is not one, is truncated or damaged, comes from another version or job, or
/// repeats a share, and naming the share for one that is missing.
std::string merge_table_parts(const std::vector<std::string>& paths);

}  // namespace modjscc::cli
