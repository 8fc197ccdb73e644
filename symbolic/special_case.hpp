#pragma once
// The scalar-gain laws as special cases (2.10) of the quaternion-gain laws: a scalar law that names
// its general law (Law::special_case_of) must be that law at p = p0, q = q0 (p_v = q_v = 0) — its
// controller-state rates, ε_X and torque equal, flattened to the inputs, on the unit spheres. The
// paper says so for (2.26)+(2.27) and (2.22)+(2.23); proved here, the scalar laws need no
// mathematics of their own.
#include "symbolic/law.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

struct SpecialCaseReport {
  std::string law_id, equations;                  // the scalar law
  std::string general_id, general_equations;      // the quaternion-gain law it specializes
  bool holds = false;
  std::vector<std::string> differing;             // e.g. "omega0_dot", "eps_x[1]", "torque[2]"
  double seconds = 0;
};

// std::logic_error when `special` names no general law, or the shapes do not fit (the special law
// must have scalar gains, the general one quaternion gains, both the same error variable).
// `general_mutations` alter the general law's steps (to show the check can fail).
SpecialCaseReport prove_special_case(const Law& special,
                                     const std::vector<Mutation>& general_mutations = {});

// Every law of the catalogue that names a general law.
std::vector<SpecialCaseReport> prove_special_cases();

}  // namespace etalon::symbolic
