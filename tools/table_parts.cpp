#include "table_parts.hpp"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "checksum.hpp"
#include "modjscc/api/table_job.hpp"
#include "version.hpp"

namespace modjscc::cli {
namespace {

const std::string part_mark = "modjscc table part | ";

struct Part {
  std::string path, job, header;  // job: version, command, format and points
  api::Shard shard;
  std::size_t points = 0;
  std::map<std::size_t, std::string> rows;
};

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::invalid_argument("merge: '" + path + "' " + why);
}

std::vector<std::string> split(const std::string& text, const std::string& separator) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find(separator, begin)) != std::string::npos;
       begin = end + separator.size())
    out.push_back(text.substr(begin, end - begin));
  out.push_back(text.substr(begin));
  return out;
}

Part read_part(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse(path, "cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.rfind(part_mark, 0) != 0) refuse(path, "is not a part written by table --shard");
  const std::size_t last = text.rfind("checksum ");
  if (last == std::string::npos ||
      text.substr(last) != "checksum " + checksum(text.substr(0, last)) + "\n")
    refuse(path, "is truncated or damaged (its checksum does not match)");
  std::vector<std::string> lines = split(text.substr(0, last), "\n");
  lines.pop_back();  // after the last '\n'
  if (lines.size() < 2) refuse(path, "is truncated or damaged");
  const std::vector<std::string> fields = split(lines[0], " | ");
  if (fields.size() != 6 || fields[4].rfind("shard ", 0) != 0 || fields[5].rfind("points ", 0) != 0)
    refuse(path, "has a damaged first line");
  if (fields[1] != version_line())
    refuse(path, "comes from another version (" + fields[1] + ", this is " + version_line() +
                     "): merge it with that version");
  Part part{path, fields[1] + " | " + fields[2] + " | " + fields[3] + " | " + fields[5], lines[1]};
  part.shard = api::parse_shard("shard", fields[4].substr(6));
  part.points =
      static_cast<std::size_t>(api::parse_integer("points", fields[5].substr(7), 0, 1L << 40));
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const std::vector<std::string> cells = split(lines[i], "\t");
    if (cells.size() < 3) refuse(path, "has a damaged row (line " + std::to_string(i + 1) + ")");
    const std::string row = lines[i].substr(cells[0].size() + cells[1].size() + 2);
    const auto index = static_cast<std::size_t>(api::parse_integer("index", cells[0], 0, 1L << 40));
    if (cells[1] != checksum(row) || index >= part.points || !part.shard.holds(index) ||
        part.rows.count(index))
      refuse(path, "has a damaged row (line " + std::to_string(i + 1) + ")");
    part.rows[index] = row;
  }
  std::size_t expected = 0;
  for (std::size_t i = 0; i < part.points; ++i) expected += part.shard.holds(i);
  if (part.rows.size() != expected)
    refuse(path, "holds " + std::to_string(part.rows.size()) + " of its share's " +
                     std::to_string(expected) + " rows");
  return part;
}

}  // namespace

std::string table_text(const std::string& header, bool csv, const std::vector<std::string>& rows) {
  std::string text;
  if (csv) {
    text += header + "\n";
    for (const std::string& column : api::table_columns())
      text += (text.back() == '\n' ? "" : ",") + column;
    text += "\n";
  }
  for (const std::string& row : rows) text += row + "\n";
  return text;
}

std::string table_part_text(const std::string& command, const std::string& format,
                            const std::string& header, const api::Shard& shard,
                            const std::vector<std::string>& rows) {
  std::string text = part_mark + version_line() + " | " + command + " | format " + format +
                     " | shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                     " | points " + std::to_string(rows.size()) + "\n" + header + "\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (shard.holds(i))
      text += std::to_string(i) + "\t" + checksum(rows[i]) + "\t" + rows[i] + "\n";
  return text + "checksum " + checksum(text) + "\n";
}

std::string merge_table_parts(const std::vector<std::string>& paths) {
  std::vector<Part> parts;
  for (const std::string& path : paths) parts.push_back(read_part(path));
  const Part& first = parts.front();
  std::map<long, const Part*> shares;
  for (const Part& part : parts) {
    if (part.job != first.job || part.shard.count != first.shard.count)
      refuse(part.path, "is a part of another job than '" + first.path + "'");
    if (!shares.emplace(part.shard.index, &part).second)
      refuse(part.path, "repeats share " + std::to_string(part.shard.index) + "/" +
                            std::to_string(part.shard.count) + " of '" +
                            shares[part.shard.index]->path + "'");
  }
  for (long k = 1; k <= first.shard.count; ++k)
    if (!shares.count(k))
      throw std::invalid_argument("merge: share " + std::to_string(k) + "/" +
                                  std::to_string(first.shard.count) + " of the job is missing");
  std::vector<std::string> rows(first.points);
  for (const Part& part : parts)
    for (const auto& [index, row] : part.rows) rows[index] = row;
  // The header of share 1: with SOURCE_DATE_EPOCH set, every share's is the same.
  return table_text(shares.at(1)->header, first.job.find(" | format csv | ") != std::string::npos,
                    rows);
}

}  // namespace modjscc::cli
