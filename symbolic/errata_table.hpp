#pragma once
// The paper's errata: one table over every numbered formula of sections 1, 2 and 5 (paper_formulas),
// each row "agrees", "differs" (with the difference and, where one was found, the corrected formula
// that agrees) or "not self-contained" (with the missing Part 1 symbol), and the reading of the
// transcription it rests on (an overdot restored, a bar the transcription lost). Sources: every
// law's steps and other prints against its derivation (errata.hpp), the equivalences of sec. 1
// (reference_form_equivalence.hpp), the lemmas (L1)-(L3) and (2.21), (2.28) in error coordinates,
// the special cases (2.10) (special_case.hpp), and the program motions of sec. 4
// (program_equations.hpp).
#include <string>
#include <vector>

namespace etalon::symbolic {

struct ErrataRow {
  std::string equation;    // "(2.15)"
  std::string part;        // what of it, e.g. "right of the =", "s_dot, omega0_dot", "" (all of it)
  std::string source;      // the law it belongs to (id), or "sec. 1", "sec. 4", "lemma"
  std::string status;      // "agrees", "differs", "not self-contained"
  std::string difference;  // printed − derived (differs) or "lacks C(v)" (not self-contained)
  std::string corrected;   // for differs: the corrected formula that agrees, if there is one
  std::string reading;     // how the transcription was read ("" if as printed)
  std::string checked;     // against what it was checked
  // The formulas, as GiNaC text "[name] expr; …" (ErrataEntry::printed, ::derived); empty where the
  // row states an identity or lemma rather than a formula of its own (sec. 4, the lemmas):
  std::string printed = {};         // the formula as printed (its left-hand side for a form of sec. 1)
  std::string derived = {};         // the derivation's form of it: u of (L3) and ṡ, ω̇0, in n, d
  std::string corrected_form = {};  // the corrected formula (`corrected`), as printed is written
};

// Every row, ordered by equation number (section, then formula), then source.
std::vector<ErrataRow> errata_table();

// The numbered formulas of sections 1, 2 and 5 of Part 2: (1.1)-(1.16), (2.1)-(2.28), (5.1)-(5.16).
std::vector<std::string> paper_formulas();

// "(2.11)" from "(2.11), right of the =" (the first parenthesized number); "" if none.
std::string leading_equation(const std::string& label);

}  // namespace etalon::symbolic
