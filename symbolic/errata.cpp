#include "symbolic/errata.hpp"

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/error_coordinates.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

namespace etalon::symbolic {
namespace {

std::string name_of(const ex& step_symbol) { return GiNaC::ex_to<GiNaC::symbol>(step_symbol).get_name(); }

// "[name] expr; [name] expr" (ErrataEntry::printed, ::derived).
std::string labelled(const std::vector<std::pair<std::string, ex>>& parts) {
  std::ostringstream os;
  for (std::size_t i = 0; i < parts.size(); ++i) os << (i ? "; " : "") << "[" << parts[i].first << "] " << parts[i].second;
  return os.str();
}

// The law's named quantities (LawOutputs: ν*, the rate errors, the control, the stabilizing
// acceleration, ε_X, ṡ, ω̇0; ν, δω_ξ and Δω_X also where a print defines them) that a printed form keeps
// as symbols, except those of the equation `except` (the form's own): its helper steps are
// substituted.
GiNaC::lst named_quantities(const LawOutputs& out, const Program& prog, const std::string& except = "") {
  std::vector<ex> named;
  for (const ex& e : {out.nu_star.w, out.nu_star.v[0], out.nu_star.v[1], out.nu_star.v[2]}) named.push_back(e);
  for (const Vec3* v : {&out.rate_error, &out.stabilizing, &out.eps_x})
    for (int i = 0; i < 3; ++i) named.push_back((*v)[i]);
  for (const ex& e : out.state_rates) named.push_back(e);
  if (out.nu) for (int i = 0; i < 4; ++i) named.push_back((*out.nu)[i]);
  for (const std::optional<Vec3>* v : {&out.rate_error_xi, &out.control})
    if (*v)
      for (int i = 0; i < 3; ++i) named.push_back((**v)[i]);
  GiNaC::lst keep;
  for (const Step& s : prog.steps())
    if (s.equation != except && (s.name == "nu" || s.name == "delta_omega_xi" || s.name == "Delta_omega"))
      for (const auto& l : s.lhs) keep.append(l);
    else if (s.equation != except)
      for (const auto& l : s.lhs)
        for (const ex& n : named)
          if (n.is_equal(l)) keep.append(l);
  return keep;
}

}  // namespace

std::vector<ErrataEntry> compare_with_derivation(const Law& law,
                                                 const std::vector<Mutation>& mutations,
                                                 bool with_prints) {
  ControlledBody b(law.shape());
  Program prog(mutations, b);
  const LawOutputs out = law.build(b, prog);
  std::vector<ErrataEntry> entries;
  DerivedControl d;
  try {
    d = derive_control(b, law.reference_form());
  } catch (const DerivationFailure& failure) {
    entries.push_back({law.id(), law.equations(), "derivation", "", false, "differs", false,
                       std::string("the derivation fails: ") + failure.what(), "", "", "", ""});
    return entries;
  }

  // Both sides in error coordinates: the printed law through its ν* and rate-error steps.
  const ErrorCoordinates ec(b);
  const LawInErrorCoordinates printed = in_error_coordinates(out, prog, ec);
  // The derivation's forms: u of (L3) by components, named as the law's variant names it.
  const std::string u_name = ec.inertial() ? "delta_u_xi_" : "Delta_u_";
  std::vector<std::pair<std::string, ex>> derived_u;
  for (int i = 0; i < 3; ++i) derived_u.emplace_back(u_name + std::to_string(i), d.control[i]);
  std::vector<std::string> state_names;
  auto compare = [&](const std::string& quantity, const ex& step_symbol, const ex& printed_value,
                     const ex& derived, const std::string& derived_form) {
    ErrataEntry e{law.id(), law.equations(), quantity, "", false, "", false, "", "", "", "", derived_form};
    for (const Step& s : prog.steps())
      for (const auto& l : s.lhs)
        if (step_symbol.is_equal(l)) e.equation = s.equation;
    e.printed = labelled({{name_of(step_symbol),
                           prog.flatten_except(step_symbol, named_quantities(out, prog, e.equation))}});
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
    for (std::size_t i = 0; i < st->fields.size(); ++i) {
      state_names.push_back(st->fields[i].name + "_dot");
      compare(state_names.back(), out.state_rates.at(i), printed.state_rates.at(i), d.state_rates.at(i),
              labelled({{state_names.back(), d.state_rates.at(i)}}));
    }
  for (int i = 0; i < 3; ++i)
    compare("stabilizing[" + std::to_string(i) + "]", out.stabilizing[i], printed.stabilizing[i],
            d.stabilizing[i], labelled({derived_u[i]}));
  for (int i = 0; i < 3; ++i)
    compare("eps_x[" + std::to_string(i) + "]", out.eps_x[i], printed.eps_x[i], d.eps_x[i], "");
  std::map<std::string, std::string> readings;
  for (const auto& r : law.readings()) readings[r.first] = r.second;
  for (ErrataEntry& e : entries) {
    const auto it = readings.find(e.equation);
    if (it != readings.end()) e.reading = it->second;
  }
  if (!with_prints) return entries;

  // The law's other prints: one entry over its three components (a 4-D print: four, or two entries
  // when its scalar part is an equation of its own). The difference is taken against the law's own
  // steps (which agree with the derivation, or the entries above say otherwise) in error
  // coordinates (n: ν or ν*, d: the rate error, as in the derivation), simplified on the spheres.
  GiNaC::lst keep;
  for (int i = 0; i < 4; ++i) keep.append(out.nu_star[i]);
  for (int i = 0; i < 3; ++i) keep.append(out.rate_error[i]);
  const std::vector<ex> own_steps{out.stabilizing[0], out.stabilizing[1], out.stabilizing[2]};
  // four_d: a 4-D print, its difference in error coordinates; else in the printed quantities ν*,
  // the rate error (cheaper for the δ laws, whose error coordinates keep λ).
  auto compare_print = [&](ErrataEntry e, const std::vector<ex>& print, const std::vector<ex>& derived,
                           const std::vector<ex>& own, bool four_d) {
    // Printed and derived forms labelled as the law's own quantities: ω̇0 first for a 4-D print.
    std::vector<std::pair<std::string, ex>> as_printed, as_derived;
    const GiNaC::lst named = named_quantities(out, prog);   // with the steps the print defined
    for (std::size_t i = 0; i < print.size(); ++i) {
      const bool scalar = print.size() != 3 && i == 0;
      const std::size_t k = print.size() == 3 ? i : i - 1;
      as_printed.emplace_back(scalar ? name_of(out.state_rates.at(1)) : name_of(out.stabilizing[k]),
                              prog.flatten_except(print[i], named));
      if (scalar) as_derived.emplace_back(state_names.at(1), d.state_rates.at(1));
      else as_derived.push_back(derived_u.at(k));
    }
    e.printed = labelled(as_printed);
    e.derived = labelled(as_derived);
    std::vector<ex> print_ec;
    bool agrees = true;
    for (std::size_t i = 0; i < print.size(); ++i) {
      print_ec.push_back(in_error_coordinates(print[i], out, prog, ec));
      agrees = agrees && vanishes_on(print_ec[i] - derived[i], ec.constraints());
    }
    e.agrees = agrees;
    e.status = agrees ? "agrees" : "differs";
    if (!agrees) {
      std::ostringstream os;
      for (std::size_t i = 0; i < print.size(); ++i) {
        os << (i ? "; " : "") << "[" << i << "] ";
        if (four_d)
          os << simplify_on_spheres(print_ec[i] - own[i], ec.constraints());
        else
          os << GiNaC::expand(prog.flatten_except(print[i] - own_steps[i], keep));
      }
      e.difference = os.str();
    }
    entries.push_back(e);
  };
  const std::vector<ex> derived_v{d.stabilizing[0], d.stabilizing[1], d.stabilizing[2]};
  const std::vector<ex> own_v{printed.stabilizing[0], printed.stabilizing[1], printed.stabilizing[2]};
  for (const Print& p : law.prints()) {
    ErrataEntry e{law.id(), law.equations(), "stabilizing", p.equation, false, "", true, "",
                  p.reading, p.corrects, "", ""};
    if (!p.missing.empty() || !(p.build || p.build_4d)) {
      e.status = "not self-contained";
      for (const auto& m : p.missing) e.difference += (e.difference.empty() ? "lacks " : ", ") + m;
      entries.push_back(e);
      continue;
    }
    if (p.build) {
      const Vec3 v = p.build(b, prog, out);
      compare_print(e, {v[0], v[1], v[2]}, derived_v, own_v, false);
      continue;
    }
    if (out.state_rates.size() != 2)
      throw std::logic_error(law.id() + ": a four-dimensional print needs the states s, omega0");
    const Quat v = p.build_4d(b, prog, out);
    if (p.scalar_equation.empty()) {
      compare_print(e, {v.w, v.v[0], v.v[1], v.v[2]},
                    {d.state_rates[1], d.stabilizing[0], d.stabilizing[1], d.stabilizing[2]},
                    {printed.state_rates[1], own_v[0], own_v[1], own_v[2]}, true);
      continue;
    }
    ErrataEntry scalar = e;
    scalar.quantity = "omega0_dot";
    scalar.equation = p.scalar_equation;
    compare_print(scalar, {v.w}, {d.state_rates[1]}, {printed.state_rates[1]}, true);
    compare_print(e, {v.v[0], v.v[1], v.v[2]}, derived_v, own_v, true);
  }
  return entries;
}

}  // namespace etalon::symbolic
