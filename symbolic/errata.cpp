#include "symbolic/errata.hpp"

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/error_coordinates.hpp"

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
    entries.push_back({law.id(), law.equations(), "derivation", "", false, "differs", false,
                       std::string("the derivation fails: ") + failure.what()});
    return entries;
  }

  // Both sides in error coordinates: the printed law through its ν* and rate-error steps.
  const ErrorCoordinates ec(b);
  const LawInErrorCoordinates printed = in_error_coordinates(out, prog, ec);
  auto compare = [&](const std::string& quantity, const ex& step_symbol, const ex& printed_value,
                     const ex& derived) {
    ErrataEntry e{law.id(), law.equations(), quantity, "", false, "", false, ""};
    for (const Step& s : prog.steps())
      for (const auto& l : s.lhs)
        if (step_symbol.is_equal(l)) e.equation = s.equation;
    e.agrees = vanishes_on(printed_value - derived, ec.constraints());
    e.status = e.agrees ? "agrees" : "differs";
    if (!e.agrees) {   // only then the (costlier) simplified difference
      std::ostringstream os;
      os << simplify_on_spheres(printed_value - derived, ec.constraints());
      e.difference = os.str();
    }
    entries.push_back(e);
  };
  if (const KernelStruct* st = state_inputs(law.shape().states()))
    for (std::size_t i = 0; i < st->fields.size(); ++i)
      compare(st->fields[i].name + "_dot", out.state_rates.at(i), printed.state_rates.at(i),
              d.state_rates.at(i));
  for (int i = 0; i < 3; ++i)
    compare("stabilizing[" + std::to_string(i) + "]", out.stabilizing[i], printed.stabilizing[i],
            d.stabilizing[i]);
  for (int i = 0; i < 3; ++i)
    compare("eps_x[" + std::to_string(i) + "]", out.eps_x[i], printed.eps_x[i], d.eps_x[i]);
  // The law's other prints, each as one entry over its three components.
  for (const Print& p : law.prints()) {
    ErrataEntry e{law.id(), law.equations(), "stabilizing", p.equation, false, "", true, ""};
    if (!p.missing.empty() || !p.build) {
      e.status = "not self-contained";
      for (const auto& m : p.missing) e.difference += (e.difference.empty() ? "lacks " : ", ") + m;
      entries.push_back(e);
      continue;
    }
    const Vec3 v = p.build(b, prog, out);
    bool agrees = true;
    for (int i = 0; i < 3; ++i)
      agrees = agrees && vanishes_on(in_error_coordinates(v[i], out, prog, ec) - d.stabilizing[i],
                                     ec.constraints());
    e.agrees = agrees;
    e.status = agrees ? "agrees" : "differs";
    if (!agrees) {
      // Against the law's own steps (which agree with the derivation, or the entries above say
      // otherwise), in the quantities the paper prints: ν*, the rate error, ω_X, ω_Z°, the gains.
      GiNaC::lst keep;
      for (int i = 0; i < 4; ++i) keep.append(out.nu_star[i]);
      for (int i = 0; i < 3; ++i) keep.append(out.rate_error[i]);
      std::ostringstream os;
      for (int i = 0; i < 3; ++i)
        os << (i ? "; " : "") << "[" << i << "] "
           << GiNaC::expand(prog.flatten_except(v[i] - out.stabilizing[i], keep));
      e.difference = os.str();
    }
    entries.push_back(e);
  }
  return entries;
}

}  // namespace etalon::symbolic
