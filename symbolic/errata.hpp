#pragma once
// The errata report: each printed formula of a law, flattened, against the law derived from its
// reference form (derivation.hpp); a difference that does not vanish on the unit spheres is an erratum.
#include "symbolic/law.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

struct ErrataEntry {
  std::string law_id, equations;
  std::string quantity;     // "s_dot", "omega0_dot", "eps_x[1]", ...
  std::string equation;     // the printed equation the quantity comes from, e.g. "(5.11)"
  bool agrees = false;
  std::string difference;   // printed − derived, simplified on the spheres (empty when it agrees)
};

std::vector<ErrataEntry> compare_with_derivation(const Law& law);

}  // namespace etalon::symbolic
