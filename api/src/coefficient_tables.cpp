#include "modjscc/api/coefficient_tables.hpp"

#include <map>
#include <mutex>

namespace modjscc::api {

std::shared_ptr<const optimize::CoefficientTable> coefficient_table(
    Representative representative, const std::optional<std::string>& path) {
  if (path)
    return std::make_shared<const optimize::CoefficientTable>(
        optimize::CoefficientTable::load(*path));
  static std::mutex mutex;
  static std::map<Representative, std::shared_ptr<const optimize::CoefficientTable>> shipped;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = shipped[representative];
  if (!slot)
    slot = std::make_shared<const optimize::CoefficientTable>(
        optimize::CoefficientTable::shipped(representative));
  return slot;
}

}  // namespace modjscc::api
