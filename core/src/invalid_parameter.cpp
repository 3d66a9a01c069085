#include "modjscc/core/invalid_parameter.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace modjscc {
namespace {

// The marks around a parameter's name in a pattern: control characters, which quoted_text()
// keeps out of user text, so a value can never pass for a name.
constexpr char name_begin = '\x01', name_end = '\x02';

}  // namespace

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string parameter_name(const std::string& name) {
  return name_begin + name + name_end;
}

std::string quoted_text(const std::string& text) {
  // A value of a whole line or file (a 64 KiB CSV field) would drown the error: its head only.
  constexpr std::size_t longest = 200, head = 60;
  std::string shown = text;
  if (text.size() > longest) {
    std::size_t cut = head;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
    shown = text.substr(0, cut);
  }
  std::string out;
  for (unsigned char c : shown) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", c);
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (shown.size() < text.size())
    return "'" + out + "...' (" + std::to_string(text.size()) + " characters)";
  return "'" + out + "'";
}

parameter_error::parameter_error(std::string pattern)
    : std::invalid_argument(""), pattern_(std::move(pattern)) {
  add_context("");
}

void parameter_error::add_context(const std::string& prefix) {
  std::string context;  // user text (a path): never a name
  for (char c : prefix)
    if (c != name_begin && c != name_end) context += c;
  pattern_ = context + pattern_;
  plain_.clear();
  for (char c : pattern_)
    if (c != name_begin && c != name_end) plain_ += c;
}

std::string parameter_error::message(const ParameterSpelling& spelling) const {
  std::string out;
  for (std::size_t at = 0; at < pattern_.size();) {
    const std::size_t begin = pattern_.find(name_begin, at);
    if (begin == std::string::npos) {
      out += pattern_.substr(at);
      break;
    }
    const std::size_t end = pattern_.find(name_end, begin);
    out += pattern_.substr(at, begin - at) + spelling(pattern_.substr(begin + 1, end - begin - 1));
    at = end + 1;
  }
  return out;
}

std::vector<std::string> parameter_error::names() const {
  std::vector<std::string> out;
  for (std::size_t begin = pattern_.find(name_begin); begin != std::string::npos;
       begin = pattern_.find(name_begin, begin + 1))
    out.push_back(pattern_.substr(begin + 1, pattern_.find(name_end, begin) - begin - 1));
  return out;
}

invalid_parameter::invalid_parameter(std::string name, double value, std::string valid_range)
    : parameter_error(parameter_name(name) + " = " + format_number(value) +
                      " is outside the valid range " + valid_range),
      name_(std::move(name)),
      value_(value),
      value_text_(format_number(value)),
      valid_range_(std::move(valid_range)) {}

invalid_parameter::invalid_parameter(std::string name, const std::string& text,
                                     std::string valid_range, const std::string& reason)
    : parameter_error(parameter_name(name) + " = " + quoted_text(text) + " " + reason),
      name_(std::move(name)),
      value_(std::numeric_limits<double>::quiet_NaN()),
      value_text_(text),
      valid_range_(std::move(valid_range)) {}

invalid_parameter invalid_parameter::not_one_of(const std::string& name, const std::string& text,
                                                const std::vector<std::string>& choices) {
  std::string list;
  for (const std::string& choice : choices) list += (list.empty() ? "" : ", ") + choice;
  return invalid_parameter(name, text, "{" + list + "}", "is not one of: " + list);
}

double require_finite(const std::string& name, double value) {
  if (!std::isfinite(value)) throw invalid_parameter(name, value, "(-inf, inf), finite");
  return value;
}

double require_positive(const std::string& name, double value) {
  if (!(std::isfinite(value) && value > 0)) throw invalid_parameter(name, value, "(0, inf)");
  return value;
}

double require_non_negative(const std::string& name, double value) {
  if (!(std::isfinite(value) && value >= 0)) throw invalid_parameter(name, value, "[0, inf)");
  return value;
}

double require_open_interval(const std::string& name, double value, double low, double high) {
  if (!(std::isfinite(value) && value > low && value < high))
    throw invalid_parameter(name, value,
                            "(" + format_number(low) + ", " + format_number(high) + ")");
  return value;
}

double require_closed_interval(const std::string& name, double value, double low, double high) {
  if (!(std::isfinite(value) && value >= low && value <= high))
    throw invalid_parameter(name, value,
                            "[" + format_number(low) + ", " + format_number(high) + "]");
  return value;
}

long require_in_range(const std::string& name, long value, long low, long high) {
  if (value < low || value > high)
    throw invalid_parameter(name, static_cast<double>(value),
                            "[" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return value;
}

}  // namespace modjscc
