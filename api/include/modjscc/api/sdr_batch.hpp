#pragma once
/// \file
/// `sdr --input`: a CSV file of SDR requests, one per row, every row validated before any
/// work, then evaluated in parallel over rows.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "modjscc/api/sdr_job.hpp"

namespace modjscc::api {

/// One request of a batch with the line of the file it came from.
struct SdrBatchRow {
  long line;
  SdrRequest request;
};

/// Reads a CSV batch: a header naming the columns snr_db, pz, alpha, beta, delta and
/// optionally px and representative (in any order; other columns are ignored; a UTF-8 byte
/// order mark and quoted fields are read), then one request per row. Columns the header lacks
/// take their value from `defaults` (px, representative), and so do normalize and the
/// tolerance. Refuses, naming the file and line: a missing or duplicated column, a line over 64
/// KiB, a row with the wrong number of fields or a bad value, and a file without rows.
std::vector<SdrBatchRow> read_sdr_batch(const std::string& path, const SdrRequest& defaults);
/// The same from a stream; `name` stands for the file in the messages.
std::vector<SdrBatchRow> read_sdr_batch(std::istream& in, const std::string& name,
                                        const SdrRequest& defaults);

/// Evaluates every row, in parallel over rows (each SDR single-threaded; the numbers do not
/// depend on the schedule), in row order. `progress` is called after each row, one call at a
/// time. An error names the file and line of its row.
std::vector<SdrReport> run_sdr_batch(const std::string& path, const std::vector<SdrBatchRow>& rows,
                                     const std::function<void()>& progress = {});

}  // namespace modjscc::api
