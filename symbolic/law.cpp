#include "symbolic/law.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace etalon::symbolic {
namespace {
std::vector<std::unique_ptr<const Law>>& registry() {
  static std::vector<std::unique_ptr<const Law>> laws;
  return laws;
}
}  // namespace

bool register_law(const Law* law) {
  registry().emplace_back(law);
  return true;
}

std::vector<const Law*> law_catalogue() {
  std::vector<const Law*> out;
  for (const auto& l : registry()) out.push_back(l.get());
  std::sort(out.begin(), out.end(), [](const Law* a, const Law* b) { return a->id() < b->id(); });
  return out;
}

const Law& find_law(const std::string& key) {
  for (const Law* l : law_catalogue())
    if (l->id() == key || l->equations() == key) return *l;
  throw std::invalid_argument("unknown law '" + key + "'");
}

}  // namespace etalon::symbolic
