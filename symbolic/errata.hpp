#pragma once
// The errata report: each printed formula of a law, flattened, against the law derived from its
// reference form (derivation.hpp) — ṡ, ω̇0 (regular laws), the stabilizing acceleration (derived ε_X less the
// program's share (2.7)/(2.8)) and ε_X; a difference that does not vanish on the unit spheres is an erratum.
#include "symbolic/law.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

struct ErrataEntry {
  std::string law_id, equations;
  std::string quantity;     // "s_dot", "omega0_dot", "stabilizing[0]", "eps_x[1]", ...
  std::string equation;     // the printed equation the quantity comes from, e.g. "(5.11)"
  bool agrees = false;
  std::string status;       // "agrees", "differs" or "not self-contained"
  bool other_print = false; // from Law::prints: a finding about the paper, not about the law's steps
  std::string difference;   // printed − derived, simplified on the spheres (empty when it agrees);
                            // for a print that is not self-contained, the symbols it lacks
  std::string reading;      // how the transcription was read (Print::reading, Law::readings)
  std::string corrects;     // a corrected formula: the label of the print it corrects
  // The formulas themselves, as GiNaC text "[name] expr; [name] expr", each component labelled by
  // its symbol (delta_eps_0, s_dot, …; latex_form.hpp renders them):
  std::string printed;      // the quantity as printed: its step, or the print, in the law's other
                            // steps' quantities (ν*, the rate error, …), its own equation's steps
                            // substituted
  std::string derived;      // the derivation's form of it: the control u of (L3) (δu_ξ or Δu_X, from
                            // which (2.5)/(2.6) give the stabilizing acceleration) or ṡ, ω̇0, in
                            // error coordinates n, d; empty for ε_X, which (2.7)/(2.8) give as printed
};

// The law's quantities, then each of its other prints (Law::prints) as quantity "stabilizing" (a
// four-dimensional print: "omega0_dot" and "stabilizing", labelled by its two equations if it has).
// `mutations` alter the printed law first (to show the comparison can fail).
// `with_prints` false: the law's own quantities only (what `etalon verify` needs).
std::vector<ErrataEntry> compare_with_derivation(const Law& law,
                                                 const std::vector<Mutation>& mutations = {},
                                                 bool with_prints = true);

}  // namespace etalon::symbolic
