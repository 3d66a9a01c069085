#pragma once
// The finished rows of a long job, kept beside its output so that a killed run resumes.

#include <cstdio>
#include <string>
#include <vector>

namespace modjscc::cli {

/// A journal "FILE.partial": a signature line (what job it belongs to), a header line, then
/// one "index<TAB>checksum<TAB>row" line per finished row, appended and flushed as each row
/// finishes. A run killed at any moment leaves at most a torn last line, which the next run drops.
class RowJournal {
 public:
  /// Opens the journal at `path` for the job `signature` with `rows` rows, or starts one with
  /// `header`. An existing journal keeps its own header (the first run's provenance). Throws
  /// std::invalid_argument when it belongs to another job, std::runtime_error on I/O errors.
  /// An empty `path` keeps the rows in memory only.
  RowJournal(std::string path, const std::string& signature, const std::string& header,
             std::size_t rows);
  ~RowJournal();
  RowJournal(const RowJournal&) = delete;
  RowJournal& operator=(const RowJournal&) = delete;

  const std::string& header() const { return header_; }
  bool has(std::size_t index) const { return finished_[index]; }
  const std::string& row(std::size_t index) const { return rows_[index]; }
  std::size_t finished_count() const;

  /// Records a finished row and flushes it to the file (call from one thread at a time).
  void append(std::size_t index, const std::string& row);
  /// Deletes the journal file, once the complete output is in place.
  void remove();

 private:
  std::string path_, header_;
  std::vector<std::string> rows_;
  std::vector<bool> finished_;
  std::FILE* file_ = nullptr;
};

}  // namespace modjscc::cli
