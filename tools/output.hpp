#pragma once
// Output helpers shared by the subcommands: number formatting, one-object JSON, CSV rows,
// and files written atomically.

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace modjscc::cli {

/// A number with 17 significant digits (round-trips exactly).
std::string number17(double value);

/// An ordered record: the keys of a JSON object or the columns of a CSV row.
using Field = std::pair<std::string, std::variant<double, long, bool, std::string>>;
using Record = std::vector<Field>;

/// {"key": value, ...} on one line, keys in record order.
std::string to_json(const Record& record);
/// The header line "key1,key2,..." of a record.
std::string csv_header(const Record& record);
/// The values of a record as one CSV line.
std::string csv_row(const Record& record);

/// Writes `text` to `path` through a temporary file in the same folder, renamed into place, so
/// a failure never leaves a half-written file where a good one was. Throws std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace modjscc::cli
