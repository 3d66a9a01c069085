#pragma once
/// \file
/// Numbers, ranges and grids from text, as the command line and CSV files give them. Strict:
/// decimal numbers only (no hex, no empty text, nothing trailing), each error an
/// invalid_parameter naming the field.

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "modjscc/core/shard.hpp"
#include "modjscc/simulate/factor_range.hpp"

namespace modjscc::api {

/// A decimal number ("-1.5e3"), or inf/nan (which the request's validation then refuses with
/// the valid range).
double parse_number(const std::string& field, const std::string& text);

/// A decimal integer in [low, high].
long parse_integer(const std::string& field, const std::string& text, long low, long high);

/// A decimal integer in [0, 2^64 - 1] (a seed; "-1" is refused, not wrapped).
std::uint64_t parse_unsigned(const std::string& field, const std::string& text);

/// "LOW,HIGH", each a number or a fraction ("1/3,3"), with 0 < LOW <= HIGH.
simulate::FactorRange parse_factor_range(const std::string& field, const std::string& text);
/// The same checks for a range given as numbers.
void require_factor_range(const std::string& field, const simulate::FactorRange& range);

/// Share K of N of a job (modjscc::Shard).
using modjscc::Shard;
/// "K/N" with 1 <= K <= N <= 100000.
Shard parse_shard(const std::string& field, const std::string& text);

/// A grid: "START:STOP:STEP" (inclusive of STOP up to rounding) or a comma list "a,b,c". Range
/// values are start + i*step rounded to 12 significant digits (so 0.1 steps print as 0.3, not
/// 0.30000000000000004). Every value must be finite and lie in [lowest, highest]; at most a
/// million values.
std::vector<double> parse_grid(const std::string& field, const std::string& text, double lowest,
                               double highest);

/// The `separator`-separated fields of a text, each trimmed of blanks (a trailing separator
/// gives a last empty field).
std::vector<std::string> split_fields(const std::string& line, char separator = ',');

/// The fields of one CSV line as RFC 4180 has them within a line: "quoted" fields may hold
/// commas and "" for a quote; each field is unquoted and trimmed of blanks. Throws
/// parameter_error for an unterminated quote.
std::vector<std::string> csv_fields(const std::string& line);

/// Reads one line (without its "\n" or "\r\n") of at most `longest` bytes into `line`; false at
/// the end of the input. Throws parameter_error for a longer line, before reading it all (so a
/// stream without line ends, such as /dev/zero, costs nothing).
bool read_line(std::istream& in, std::string& line, std::size_t longest);

}  // namespace modjscc::api
