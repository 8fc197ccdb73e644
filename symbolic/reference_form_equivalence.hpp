#pragma once
// The equivalent reference forms of sec. 1, as symbolic identities in the forms' variables and gains
// at one instant (the forms are linear in x, ẋ, ẍ, so equivalence is an identity of their left-hand
// sides): (1.3) ⇔ (1.7) ⇔ (1.11) ⇔ (1.15) with μ = N − 1 and the matrices m(·), n(·) of (1.13),
// (1.14); (1.4) ⇔ (1.8) ⇔ (1.12) ⇔ (1.16); (1.7) ⇔ (1.9)+(1.10); (1.1) ⇔ (1.5) and (1.2) ⇔ (1.6)
// where the paper says they hold (P0 = p0 E, Q0 = q0 E). Each printed form is transcribed as
// printed, with the reading of the transcription recorded; a form that is equivalent only after a
// correction is reported with it.
#include "symbolic/quaternion.hpp"

#include <functional>
#include <string>
#include <vector>

namespace etalon::symbolic {

// The symbols the forms are written in: the quaternion variable μ (or N = 1 + μ) and its rates,
// the 3-vector variable y (or z) and its rates, quaternion gains p, q, matrix gains diag(P0) + K(p_v),
// diag(Q0) + K(q_v), and scalar gains p0, q0 (the vector forms (1.5), (1.6)).
struct FormSymbols {
  FormSymbols();
  Quat mu, mu_dot, mu_ddot, p, q;
  Vec3 y, y_dot, y_ddot, P0, p_v, Q0, q_v;
  ex p0, q0;
};

// m(x), n(x) of (1.13) as printed (scalar first): m(x) y = x∘y, n(x) y = y∘x. m(x) is the one
// transcription printed_matrix_1_13 (characteristic_polynomial.hpp) also uses.
GiNaC::matrix m_matrix(const Quat& x);
GiNaC::matrix n_matrix(const Quat& x);
Quat times(const GiNaC::matrix& m, const Quat& y);

using FormSide = std::function<std::vector<ex>(const FormSymbols&)>;

struct FormCheck {
  std::string equation;    // "(1.8)"
  std::string claim;       // what it must equal, e.g. "(1.4) with mu* = N* - 1"
  std::string reading;     // how the transcription was read ("" if as printed)
  FormSide printed;        // the printed form (with the reading applied)
  FormSide anchor;         // the form it is claimed equivalent to
  std::string correction;  // the corrected form, for a form that is not equivalent as printed
  FormSide corrected;      // that corrected form (empty without one)
};

struct FormCheckResult {
  std::string equation, claim, reading, correction;
  bool agrees = false;              // printed ≡ anchor
  bool correction_agrees = false;   // corrected ≡ anchor (false without a correction)
  std::string difference;           // printed − anchor, expanded, per component (empty if it agrees)
  std::string printed = {};         // the printed left-hand side, "[0] expr; [1] expr; …"
  std::string corrected_form = {};  // the corrected one (empty without a correction)
};

// The left-hand side of the reference form "(1.1)"-"(1.4)" with general gains (matrix gains
// diag(P0) ± K(p_v), quaternion gains p, q; (1.2)'s z written y), as "[0] expr; [1] expr; …";
// std::invalid_argument naming any other.
std::string reference_form_text(const std::string& form);

// Every check of sec. 1 in equation order ((1.1)-(1.4) themselves are the anchors).
std::vector<FormCheck> section1_form_checks();
FormCheckResult check_form(const FormCheck& check);

}  // namespace etalon::symbolic
