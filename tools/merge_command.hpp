#pragma once

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// `modjscc merge PART... --out FILE`: the parts of a sharded job into the file one run writes.
void add_merge_command(CLI::App& app);

}  // namespace modjscc::cli
