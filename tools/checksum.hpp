#pragma once
// The checksum of the journals' lines: FNV-1a (64 bits) in hex, so that a line changed or
// damaged in the file no longer matches its sum.

#include <cstdint>
#include <cstdio>
#include <string>

namespace modjscc::cli {

inline std::string checksum(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ULL;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(hash));
  return out;
}

}  // namespace modjscc::cli
