#include "simulation_parts.hpp"

#include <cstdio>
#include <stdexcept>

#include "modjscc/core/invalid_parameter.hpp"
#include "provenance.hpp"
#include "summary_text.hpp"

namespace modjscc::cli {
namespace {

const std::string kind = "simulate";

// The job's runs and horizon, from its first clauses "runs R | horizon T | ".
void job_size(const JobPart& part, long& runs, int& horizon, std::string& signature) {
  int consumed = 0;
  if (std::sscanf(part.job.c_str(), "runs %ld | horizon %d | %n", &runs, &horizon, &consumed) !=
          2 ||
      consumed == 0 || runs < 2 || horizon < 1 || horizon > 100000)
    refuse_part(part.path, "has a damaged first line");
  signature = part.job.substr(static_cast<std::size_t>(consumed));
}

std::vector<std::string> read_arguments(const JobPart& part) {
  const std::string mark = "arguments ";
  if (part.lines.empty() || part.lines[0].rfind(mark, 0) != 0)
    refuse_part(part.path, "has no arguments line");
  std::vector<std::string> arguments;
  try {
    arguments = api::Json::parse(part.lines[0].substr(mark.size())).get<std::vector<std::string>>();
  } catch (const std::exception&) {
    refuse_part(part.path, "has a damaged arguments line");
  }
  // The job only: where the merged output goes is merge's to say.
  if (arguments.empty() || arguments.front() != "simulate" ||
      without_output_flags(arguments) != arguments)
    refuse_part(part.path, "has arguments that are not those of a simulate job");
  return arguments;
}

// The summaries of the share's blocks, each checked to be its block of the job.
std::vector<simulate::RunSummary> read_blocks(const JobPart& part, long runs, int horizon) {
  std::vector<simulate::RunSummary> blocks;
  std::size_t at = 1;
  const long count = simulate::block_count(runs);
  for (long b = part.shard.index - 1; b < count; b += part.shard.count) {
    const std::string where = "block " + std::to_string(b);
    if (at >= part.lines.size() || part.lines[at] != where)
      refuse_part(part.path, "lacks " + where + " of its share");
    ++at;
    try {
      blocks.push_back(read_summary(part.lines, at, horizon));
    } catch (const std::runtime_error& error) {
      refuse_part(part.path, "has a damaged " + where + " (" + error.what() + ")");
    }
    if (blocks.back().runs != simulate::block_runs(runs, b))
      refuse_part(part.path, "has " + where + " of " + std::to_string(blocks.back().runs) +
                                 " runs, not " + std::to_string(simulate::block_runs(runs, b)));
  }
  if (at != part.lines.size()) refuse_part(part.path, "has lines after its share's blocks");
  return blocks;
}

}  // namespace

std::string simulation_part_text(const std::vector<std::string>& arguments,
                                 const std::string& signature, long runs, int horizon,
                                 const api::Shard& shard,
                                 const std::vector<simulate::RunSummary>& blocks) {
  std::string lines = "arguments " + api::Json(arguments).dump() + "\n";
  long b = shard.index - 1;
  for (const simulate::RunSummary& block : blocks) {
    lines += "block " + std::to_string(b) + "\n" + summary_text(block);
    b += shard.count;
  }
  return job_part_text(
      kind,
      "runs " + std::to_string(runs) + " | horizon " + std::to_string(horizon) + " | " + signature,
      shard, lines);
}

bool is_simulation_part(const JobPart& part) {
  return part.kind == kind;
}

MergedSimulation merge_simulation_parts(const std::vector<JobPart>& parts) {
  const std::vector<const JobPart*> shares = shares_in_order(parts);
  MergedSimulation merged;
  long runs = 0;
  int horizon = 0;
  job_size(*shares.front(), runs, horizon, merged.signature);
  merged.arguments = read_arguments(*shares.front());
  if (shares.front()->shard.count > simulate::block_count(runs))
    refuse_part(shares.front()->path, "is a share of more shares than the job has blocks");
  std::vector<std::vector<simulate::RunSummary>> share_blocks;
  for (const JobPart* part : shares) {
    if (read_arguments(*part) != merged.arguments)
      refuse_part(part->path, "was written by other arguments than '" + shares.front()->path + "'");
    share_blocks.push_back(read_blocks(*part, runs, horizon));
  }
  // Block b is share (b mod N)'s (b / N)-th.
  std::vector<simulate::RunSummary> blocks;
  const std::size_t count = shares.size();
  for (long b = 0; b < simulate::block_count(runs); ++b)
    blocks.push_back(std::move(
        share_blocks[static_cast<std::size_t>(b) % count][static_cast<std::size_t>(b) / count]));
  merged.complete = simulate::merge_shares(runs, horizon, blocks);
  return merged;
}

}  // namespace modjscc::cli
