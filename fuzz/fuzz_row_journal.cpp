// The `table` command's resumable journal (tools/row_journal.hpp): the input is the journal
// file, opened for a job of eight rows. What it loads is checked against a reader written here
// from the format, then the journal it rewrote is appended to and opened again.

#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "checksum.hpp"
#include "fuzz_check.hpp"
#include "row_journal.hpp"

namespace {

using modjscc::cli::checksum;
using modjscc::cli::RowJournal;

const std::string signature = "modjscc table journal | fuzz";
const std::string fresh_header = "# fresh header";
constexpr std::size_t row_count = 8;

struct Journal {
  bool other_job = false;
  std::string header = fresh_header;
  std::vector<std::optional<std::string>> rows = std::vector<std::optional<std::string>>(row_count);
};

// The index of "DIGITS<TAB>...", if it has one below row_count.
std::optional<std::size_t> index_of(const std::string& line, std::size_t tab) {
  if (tab == 0 || tab == std::string::npos) return std::nullopt;
  std::size_t index = 0;
  for (std::size_t i = 0; i < tab; ++i) {
    if (line[i] < '0' || line[i] > '9') return std::nullopt;
    index = std::min(index * 10 + static_cast<std::size_t>(line[i] - '0'), row_count);
  }
  if (index >= row_count) return std::nullopt;
  return index;
}

// What the file holds: the whole lines (a torn last one is dropped); with fewer than two,
// nothing; else the signature, the header, and each index's first row whose checksum matches.
Journal expected(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t begin = 0, end; (end = text.find('\n', begin)) != std::string::npos;
       begin = end + 1)
    lines.push_back(text.substr(begin, end - begin));
  Journal journal;
  if (lines.size() < 2) return journal;
  journal.other_job = lines[0] != signature;
  journal.header = lines[1];
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const std::size_t tab = line.find('\t');
    const std::optional<std::size_t> index = index_of(line, tab);
    const std::size_t second = index ? line.find('\t', tab + 1) : std::string::npos;
    if (second == std::string::npos || journal.rows[*index]) continue;
    const std::string row = line.substr(second + 1);
    if (line.substr(tab + 1, second - tab - 1) == checksum(row)) journal.rows[*index] = row;
  }
  return journal;
}

// The journal as a clean file holds it: the rows in index order.
std::string clean_text(const Journal& journal) {
  std::string text = signature + "\n" + journal.header + "\n";
  for (std::size_t i = 0; i < row_count; ++i)
    if (journal.rows[i])
      text +=
          std::to_string(i) + "\t" + checksum(*journal.rows[i]) + "\t" + *journal.rows[i] + "\n";
  return text;
}

void check_loaded(const RowJournal& loaded, const Journal& want) {
  FUZZ_CHECK(loaded.header() == want.header);
  std::size_t finished = 0;
  for (std::size_t i = 0; i < row_count; ++i) {
    FUZZ_CHECK(loaded.has(i) == want.rows[i].has_value());
    if (!want.rows[i]) continue;
    FUZZ_CHECK(loaded.row(i) == *want.rows[i]);
    ++finished;
  }
  FUZZ_CHECK(loaded.finished_count() == finished);
}

bool exists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const modjscc::fuzz::ScratchFolder scratch;
  const std::string path = scratch.file("table.csv.partial");
  const std::string text = modjscc::fuzz::text_of(data, size);
  Journal want = expected(text);
  modjscc::fuzz::write_file(path, text);
  {
    std::optional<RowJournal> journal;
    try {
      journal.emplace(path, signature, fresh_header, row_count);
    } catch (const std::invalid_argument&) {  // another job's journal
      FUZZ_CHECK(want.other_job);
      return 0;
    } catch (const std::runtime_error&) {  // an I/O error
      return 0;
    }
    FUZZ_CHECK(!want.other_job);
    check_loaded(*journal, want);
    FUZZ_CHECK(modjscc::fuzz::read_file(path) == clean_text(want));  // rewritten clean
    // A row finished after the restart is there at the next one.
    for (std::size_t i = 0; i < row_count; ++i)
      if (!want.rows[i]) {
        want.rows[i] = "row " + std::to_string(i) + ",\t\"x\"";
        journal->append(i, *want.rows[i]);
        break;
      }
  }
  RowJournal again(path, signature, "# another header", row_count);
  check_loaded(again, want);
  again.remove();
  FUZZ_CHECK(!exists(path));
  return 0;
}
