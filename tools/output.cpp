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

struct ValueText {
  bool json;
  std::string operator()(double v) const {
    if (json && !std::isfinite(v)) return "null";
    return number17(v);
  }
  std::string operator()(long v) const { return std::to_string(v); }
  std::string operator()(bool v) const { return v ? "true" : "false"; }
  std::string operator()(const std::string& v) const { return json ? quoted(v) : v; }
};

}  // namespace

std::string to_json(const Record& record) {
  std::string out = "{";
  for (std::size_t i = 0; i < record.size(); ++i) {
    if (i) out += ", ";
    out += quoted(record[i].first) + ": " + std::visit(ValueText{true}, record[i].second);
  }
  return out + "}";
}

std::string csv_header(const Record& record) {
  std::string out;
  for (std::size_t i = 0; i < record.size(); ++i) out += (i ? "," : "") + record[i].first;
  return out;
}

std::string csv_row(const Record& record) {
  std::string out;
  for (std::size_t i = 0; i < record.size(); ++i)
    out += (i ? "," : "") + std::visit(ValueText{false}, record[i].second);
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
