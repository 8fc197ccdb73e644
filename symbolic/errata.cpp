#include "symbolic/errata.hpp"

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/derivation.hpp"

#include <sstream>

namespace etalon::symbolic {

std::vector<ErrataEntry> compare_with_derivation(const Law& law,
                                                 const std::vector<Mutation>& mutations) {
  ControlledBody b(law.shape());
  Program prog(mutations, b);
  const LawOutputs out = law.build(b, prog);
  std::vector<ErrataEntry> entries;
  DerivedControl d;
  try {
    d = derive_control(b, law.reference_form());
  } catch (const DerivationFailure& failure) {
    entries.push_back({law.id(), law.equations(), "derivation", "", false,
                       std::string("the derivation fails: ") + failure.what()});
    return entries;
  }

  auto compare = [&](const std::string& quantity, const ex& printed_symbol, const ex& derived) {
    ErrataEntry e{law.id(), law.equations(), quantity, "", false, ""};
    for (const Step& s : prog.steps())
      for (const auto& l : s.lhs)
        if (printed_symbol.is_equal(l)) e.equation = s.equation;
    const ex diff = simplify_on_spheres(prog.flatten(printed_symbol) - derived, b);
    e.agrees = diff.is_zero();
    if (!e.agrees) {
      std::ostringstream os;
      os << diff;
      e.difference = os.str();
    }
    entries.push_back(e);
  };
  if (const KernelStruct* st = state_inputs(law.shape().states()))
    for (std::size_t i = 0; i < st->fields.size(); ++i)
      compare(st->fields[i].name + "_dot", out.state_rates.at(i), d.state_rates.at(i));
  const Vec3 program = law.reference_form().program_acceleration(b);
  for (int i = 0; i < 3; ++i)
    compare("stabilizing[" + std::to_string(i) + "]", out.stabilizing[i], d.eps_x[i] - program[i]);
  for (int i = 0; i < 3; ++i) compare("eps_x[" + std::to_string(i) + "]", out.eps_x[i], d.eps_x[i]);
  return entries;
}

}  // namespace etalon::symbolic
