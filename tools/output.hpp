#pragma once
// Output helpers shared by the subcommands: number formatting, reports as one-line JSON and CSV
// rows.

#include <string>

#include "modjscc/api/report.hpp"

namespace modjscc::cli {

/// A number with 17 significant digits (round-trips exactly).
std::string number17(double value);

/// A flat report as {"key": value, ...} on one line, numbers with 17 digits (non-finite: null).
std::string json17(const api::Json& report);
/// The header line "key1,key2,..." of a flat report.
std::string csv_header(const api::Json& report);
/// The values of a flat report as one CSV line.
std::string csv_row(const api::Json& report);

}  // namespace modjscc::cli
