#include "symbolic/law.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace etalon::symbolic {
namespace {

struct Registered {
  std::unique_ptr<const Law> law;
  std::string file;
};

std::vector<Registered>& registry() {
  static std::vector<Registered> laws;
  return laws;
}

void check_shape(const Law& l) {
  const LawShape s = l.shape();
  const int dim = error_dimension(s.variable);
  if (s.gains == GainStructure::matrix && dim != 3)
    throw std::logic_error(l.id() + ": matrix gains need reference form (1.1) or (1.2), not " +
                           reference_form_number(s.variable));
  if (s.gains == GainStructure::quaternion && dim != 4)
    throw std::logic_error(l.id() + ": quaternion gains need reference form (1.3) or (1.4), not " +
                           reference_form_number(s.variable));
}

}  // namespace

std::vector<int> equation_numbers(const std::string& equations) {
  std::vector<int> out;
  for (std::size_t i = 0; i < equations.size();) {
    if (!std::isdigit(static_cast<unsigned char>(equations[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < equations.size() && std::isdigit(static_cast<unsigned char>(equations[j]))) ++j;
    out.push_back(std::stoi(equations.substr(i, j - i)));
    i = j;
  }
  return out;
}

std::string law_id(const std::string& equations) {
  const auto n = equation_numbers(equations);
  if (n.empty()) throw std::logic_error("law equations '" + equations + "' hold no number");
  std::string id = "law";
  for (int x : n) id += "_" + std::to_string(x);
  return id;
}

std::string Law::id() const { return law_id(equations()); }

bool register_law(std::unique_ptr<const Law> law, const std::string& source_file) {
  registry().push_back({std::move(law), source_file});
  return true;
}

std::string law_source_file(const Law& law) {
  for (const auto& r : registry())
    if (r.law.get() == &law) return r.file;
  return law.id() + ".cpp";   // not registered (a test's probe)
}

std::vector<const Law*> law_catalogue() {
  std::vector<const Law*> out;
  std::map<std::string, std::string> seen;   // id -> file
  for (const auto& r : registry()) {
    const std::string id = r.law->id();
    const std::string stem = std::filesystem::path(r.file).stem().string();
    if (stem != id)
      throw std::logic_error("law " + r.law->equations() + " has id " + id + " but is defined in " +
                             r.file + " (name the file " + id + ".cpp)");
    if (const auto it = seen.find(id); it != seen.end())
      throw std::logic_error("two laws with id " + id + ": " + it->second + " and " + r.file);
    seen[id] = r.file;
    check_shape(*r.law);
    out.push_back(r.law.get());
  }
  std::sort(out.begin(), out.end(), [](const Law* a, const Law* b) {
    return equation_numbers(a->equations()) < equation_numbers(b->equations());
  });
  return out;
}

const Law& find_law(const std::string& key) {
  std::string known;
  for (const Law* l : law_catalogue()) {
    if (l->id() == key || l->equations() == key) return *l;
    known += (known.empty() ? "" : ", ") + l->id();
  }
  throw std::invalid_argument("unknown law '" + key + "' (the catalogue has " + known + ")");
}

}  // namespace etalon::symbolic
