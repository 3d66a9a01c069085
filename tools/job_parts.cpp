#include "job_parts.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "checksum.hpp"
#include "version.hpp"

namespace modjscc::cli {
namespace {

const std::string mark = "modjscc ", kind_end = " part | ";

}  // namespace

void refuse_part(const std::string& path, const std::string& why) {
  throw std::invalid_argument("merge: '" + path + "' " + why);
}

std::string job_part_text(const std::string& kind, const std::string& job, const api::Shard& shard,
                          const std::string& lines) {
  const std::string text = mark + kind + kind_end + version_line() + " | shard " + shard.name() +
                           " | " + job + "\n" + lines;
  return text + "checksum " + checksum(text) + "\n";
}

JobPart read_job_part(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse_part(path, "cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t kind_size = text.find(kind_end);
  const std::size_t first_end = text.find('\n');
  if (text.rfind(mark, 0) != 0 || kind_size == std::string::npos || kind_size > first_end ||
      text.find(' ', mark.size()) != kind_size)
    refuse_part(path, "is not a part written by table or simulate --shard");
  const std::size_t last = text.rfind("checksum ");
  if (last == std::string::npos || last < first_end ||
      text.substr(last) != "checksum " + checksum(text.substr(0, last)) + "\n")
    refuse_part(path, "is truncated or damaged (its checksum does not match)");
  JobPart part{path, text.substr(mark.size(), kind_size - mark.size()), "", {}, {}};
  // VERSION | shard K/N | JOB
  const std::string first =
      text.substr(kind_size + kind_end.size(), first_end - kind_size - kind_end.size());
  const std::size_t version_end = first.find(" | shard ");
  const std::size_t shard_end = first.find(" | ", version_end + 9);
  if (version_end == std::string::npos || shard_end == std::string::npos)
    refuse_part(path, "has a damaged first line");
  const std::string version = first.substr(0, version_end);
  if (version != version_line())
    refuse_part(path, "comes from another version (" + version + ", this is " + version_line() +
                          "): merge it with that version");
  try {
    part.shard =
        api::parse_shard("shard", first.substr(version_end + 9, shard_end - version_end - 9));
  } catch (const std::exception&) {
    refuse_part(path, "has a damaged first line");
  }
  part.job = first.substr(shard_end + 3);
  std::istringstream lines(text.substr(first_end + 1, last - first_end - 1));
  for (std::string line; std::getline(lines, line);) part.lines.push_back(line);
  return part;
}

std::vector<const JobPart*> shares_in_order(const std::vector<JobPart>& parts) {
  const JobPart& first = parts.front();
  std::map<long, const JobPart*> shares;
  for (const JobPart& part : parts) {
    if (part.kind != first.kind || part.job != first.job || part.shard.count != first.shard.count)
      refuse_part(part.path, "is a part of another job than '" + first.path + "'");
    if (!shares.emplace(part.shard.index, &part).second)
      refuse_part(part.path, "repeats share " + part.shard.name() + " of '" +
                                 shares[part.shard.index]->path + "'");
  }
  std::vector<const JobPart*> ordered;
  for (long k = 1; k <= first.shard.count; ++k) {
    if (!shares.count(k))
      throw std::invalid_argument("merge: share " + api::Shard{k, first.shard.count}.name() +
                                  " of the job is missing");
    ordered.push_back(shares[k]);
  }
  return ordered;
}

}  // namespace modjscc::cli
