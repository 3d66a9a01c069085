#pragma once
// What the fuzz targets share: a broken invariant aborts, so that libFuzzer keeps the input
// as a crash; and a private scratch folder for the targets that read files.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace modjscc::fuzz {

[[noreturn]] inline void fail(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant broken: %s\n", file, line, condition);
  std::abort();
}

/// True when `body` throws an `Error`, the outcome its contract allows; anything else it
/// throws escapes (libFuzzer reports it).
template <class Error, class Body>
bool throws(Body&& body) {
  try {
    body();
  } catch (const Error&) {
    return true;
  }
  return false;
}

/// The fuzz input as text.
inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes `text` to `path`, replacing it.
inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) fail("the scratch file can be written", __FILE__, __LINE__);
}

/// The bytes of the file at `path`.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A folder of this process in the temporary folder ($TMPDIR), removed with its files at exit:
/// journals are files, and fuzzers run side by side must not share them.
class ScratchFolder {
 public:
  ScratchFolder() : path_(std::filesystem::temp_directory_path() / folder_name()) {
    std::filesystem::remove_all(path_);  // left by a killed process of the same id
    std::filesystem::create_directory(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  static std::string folder_name() { return "modjscc-fuzz-" + std::to_string(::getpid()); }
  std::filesystem::path path_;
};

}  // namespace modjscc::fuzz

#define FUZZ_CHECK(condition) \
  ((condition) ? static_cast<void>(0) : ::modjscc::fuzz::fail(#condition, __FILE__, __LINE__))
