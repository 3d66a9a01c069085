#include "row_journal.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "checksum.hpp"
#include "output.hpp"
#include "output_files.hpp"

namespace modjscc::cli {
namespace {

std::string journal_line(std::size_t index, const std::string& row) {
  return std::to_string(index) + "\t" + checksum(row) + "\t" + row + "\n";
}

}  // namespace

RowJournal::RowJournal(std::string path, const std::string& signature, const std::string& header,
                       std::size_t rows)
    : path_(std::move(path)), header_(header), rows_(rows), finished_(rows, false) {
  if (path_.empty()) return;  // kept in memory only
  std::ifstream in(path_, std::ios::binary);
  std::vector<std::string> lines;
  if (in) {
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::size_t begin = 0;
    for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1)
      lines.push_back(text.substr(begin, end - begin));  // a torn last line has no '\n': dropped
  }
  if (lines.size() >= 2) {
    if (lines[0] != signature)
      throw std::invalid_argument("'" + path_ +
                                  "' holds the finished rows of a different job (other "
                                  "arguments or version): rerun with its arguments, or delete it");
    header_ = lines[1];
    std::size_t damaged = 0;
    for (std::size_t i = 2; i < lines.size(); ++i) {
      const std::size_t tab = lines[i].find('\t'), second = lines[i].find('\t', tab + 1);
      char* end = nullptr;
      const unsigned long index = std::strtoul(lines[i].c_str(), &end, 10);
      // The index is digits only: strtoul alone also takes " 1", "+1" and "-0".
      const bool digits = std::isdigit(static_cast<unsigned char>(lines[i][0]));
      if (!digits || second == std::string::npos || end != lines[i].c_str() + tab ||
          index >= rows || finished_[index] ||
          lines[i].substr(tab + 1, second - tab - 1) != checksum(lines[i].substr(second + 1))) {
        ++damaged;
        continue;
      }
      rows_[index] = lines[i].substr(second + 1);
      finished_[index] = true;
    }
    if (damaged > 0)
      std::fprintf(stderr,
                   "modjscc: note: %zu line(s) of '%s' were damaged (their checksums do not "
                   "match) and are computed again\n",
                   damaged, path_.c_str());
  }
  // Rewrite it clean (without a torn line), then append from there.
  std::string clean = signature + "\n" + header_ + "\n";
  for (std::size_t i = 0; i < rows; ++i)
    if (finished_[i]) clean += journal_line(i, rows_[i]);
  write_output(path_, clean);
  file_ = std::fopen(path_.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot append to '" + path_ + "'");
}

RowJournal::~RowJournal() {
  if (file_) std::fclose(file_);
}

std::size_t RowJournal::finished_count() const {
  return static_cast<std::size_t>(std::count(finished_.begin(), finished_.end(), true));
}

void RowJournal::append(std::size_t index, const std::string& row) {
  rows_[index] = row;
  finished_[index] = true;
  if (!file_) return;
  const std::string line = journal_line(index, row);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot append to '" + path_ + "'");
}

void RowJournal::remove() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!path_.empty()) std::remove(path_.c_str());
}

}  // namespace modjscc::cli
