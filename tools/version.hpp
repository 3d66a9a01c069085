#pragma once
#include <string>

namespace modjscc::cli {
/// "modjscc 0.1.0 (git <revision>)".
std::string version_line();
}  // namespace modjscc::cli
