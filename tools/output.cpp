#include "output.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace modjscc::cli {

std::string number17(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A value's text: numbers with 17 digits, strings quoted in JSON and bare in CSV.
std::string value_text(const api::Json& value, bool json) {
  if (value.is_number_float()) {
    const double v = value.get<double>();
    return json && !std::isfinite(v) ? "null" : number17(v);
  }
  if (value.is_number()) return value.dump();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_string()) return json ? quoted(value.get<std::string>()) : value.get<std::string>();
  return json ? "null" : "";
}

}  // namespace

std::string json17(const api::Json& report) {
  std::string out = "{";
  for (const auto& item : report.items())
    out +=
        (out.size() > 1 ? ", " : "") + quoted(item.key()) + ": " + value_text(item.value(), true);
  return out + "}";
}

std::string csv_header(const api::Json& report) {
  std::string out;
  for (const auto& item : report.items()) out += (out.empty() ? "" : ",") + item.key();
  return out;
}

std::string csv_row(const api::Json& report) {
  std::string out;
  bool first = true;
  for (const auto& item : report.items()) {
    out += (first ? "" : ",") + value_text(item.value(), false);
    first = false;
  }
  return out;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + temporary + "'");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write '" + temporary + "'");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot move '" + temporary + "' to '" + path + "'");
  }
}

}  // namespace modjscc::cli
