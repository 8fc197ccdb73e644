#include "symbolic/special_case.hpp"

#include "symbolic/error_coordinates.hpp"

#include <chrono>
#include <stdexcept>

namespace etalon::symbolic {

SpecialCaseReport prove_special_case(const Law& special, const std::vector<Mutation>& general_mutations) {
  const auto start = std::chrono::steady_clock::now();
  if (special.special_case_of().empty())
    throw std::logic_error(special.id() + " names no general law");
  const Law& general = find_law(special.special_case_of());
  if (special.shape().gains != GainStructure::scalar || general.shape().gains != GainStructure::quaternion ||
      special.shape().variable != general.shape().variable)
    throw std::logic_error(special.id() + " cannot be the special case (2.10) of " + general.id() +
                           ": scalar gains, quaternion gains and one error variable needed");
  SpecialCaseReport r{special.id(), special.equations(), general.id(), general.equations(), false, {}, 0};

  const ControlledBody bs(special.shape()), bq(general.shape());
  Program ps, pq(general_mutations, bq);
  const LawOutputs os = special.build(bs, ps);
  const LawOutputs oq = general.build(bq, pq);
  if (!pq.unused_mutations().empty())
    throw std::logic_error("mutation of an unknown step: " + pq.unused_mutations().front());

  // The general law's inputs as the special law's: same names, and (2.10) p = p0, q = q0.
  GiNaC::exmap to_special;
  for (const Input& in : bq.inputs()) {
    const std::string& c = in.c_name;
    if (c == "gains.p[0]") to_special[in.symbol] = bs.sym("gains.p0");
    else if (c == "gains.q[0]") to_special[in.symbol] = bs.sym("gains.q0");
    else if (c.rfind("gains.", 0) == 0) to_special[in.symbol] = 0;
    else to_special[in.symbol] = bs.sym(c);
  }
  const auto constraints = bs.unit_constraints();
  bool holds = true;
  auto compare = [&](const std::string& name, const ex& scalar_law, const ex& quaternion_law) {
    const ex diff = ps.flatten(scalar_law) - pq.flatten(quaternion_law).subs(to_special);
    if (!vanishes_on(diff, constraints)) holds = false, r.differing.push_back(name);
  };
  static const char* const state_names[] = {"s_dot", "omega0_dot"};
  if (os.state_rates.size() != oq.state_rates.size())
    throw std::logic_error(special.id() + " and " + general.id() + " have different controller states");
  for (std::size_t i = 0; i < os.state_rates.size(); ++i)
    compare(state_names[i], os.state_rates[i], oq.state_rates[i]);
  for (int i = 0; i < 3; ++i) compare("eps_x[" + std::to_string(i) + "]", os.eps_x[i], oq.eps_x[i]);
  for (int i = 0; i < 3; ++i) compare("torque[" + std::to_string(i) + "]", os.torque[i], oq.torque[i]);
  r.holds = holds;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<SpecialCaseReport> prove_special_cases() {
  std::vector<SpecialCaseReport> out;
  for (const Law* l : law_catalogue())
    if (!l->special_case_of().empty()) out.push_back(prove_special_case(*l));
  return out;
}

}  // namespace etalon::symbolic
