#include "symbolic/reference_form_equivalence.hpp"

#include "symbolic/characteristic_polynomial.hpp"
#include "symbolic/reference_form.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

namespace etalon::symbolic {
namespace {

Quat quat_symbols(const std::string& stem) {
  Quat q;
  for (int i = 0; i < 4; ++i) q[i] = GiNaC::symbol(stem + std::to_string(i));
  return q;
}
Vec3 vec_symbols(const std::string& stem) {
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = GiNaC::symbol(stem + std::to_string(i + 1));
  return v;
}
std::vector<ex> components(const Quat& q) { return {q[0], q[1], q[2], q[3]}; }
std::vector<ex> components(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 same(const ex& k) { return Vec3{{k, k, k}}; }

// The anchors (1.1)-(1.4): the very forms the laws are proved against (reference_form.hpp), in
// μ = N − 1 (Ṅ = μ̇, N̈ = μ̈); (1.1), (1.2) at P0 = p0 E, Q0 = q0 E. A sec. 1 row then reads a helper
// of quaternion.hpp against the paper's own operators, and a wrong helper fails `verify` first.
std::vector<ex> form_1_3(const FormSymbols& f) {
  return ReferenceForm(ErrorVariable::N).residual(components(f.mu), components(f.mu_dot),
                                                  components(f.mu_ddot), FormGains{{}, {}, {}, {}, f.p, f.q});
}
std::vector<ex> form_1_4(const FormSymbols& f) {
  return ReferenceForm(ErrorVariable::N_star).residual(components(f.mu), components(f.mu_dot),
                                                       components(f.mu_ddot), FormGains{{}, {}, {}, {}, f.p, f.q});
}
std::vector<ex> form_1_1_scalar_diagonal(const FormSymbols& f) {
  return ReferenceForm(ErrorVariable::nu_v).residual(components(f.y), components(f.y_dot), components(f.y_ddot),
                                                     FormGains{same(f.p0), f.p_v, same(f.q0), f.q_v, {}, {}});
}
std::vector<ex> form_1_2_scalar_diagonal(const FormSymbols& f) {
  return ReferenceForm(ErrorVariable::nu_star_v).residual(components(f.y), components(f.y_dot),
                                                          components(f.y_ddot),
                                                          FormGains{same(f.p0), f.p_v, same(f.q0), f.q_v, {}, {}});
}

const char* const kOverdots = "overdots restored (the transcription lost them): ";

}  // namespace

FormSymbols::FormSymbols()
    : mu(quat_symbols("mu")), mu_dot(quat_symbols("mu_dot")), mu_ddot(quat_symbols("mu_ddot")),
      p(quat_symbols("p")), q(quat_symbols("q")), y(vec_symbols("y")), y_dot(vec_symbols("y_dot")),
      y_ddot(vec_symbols("y_ddot")), P0(vec_symbols("P0_")), p_v(vec_symbols("pv")),
      Q0(vec_symbols("Q0_")), q_v(vec_symbols("qv")), p0(GiNaC::symbol("p0")), q0(GiNaC::symbol("q0")) {}

// (1.13) as printed.
GiNaC::matrix m_matrix(const Quat& x) { return printed_matrix_1_13(x); }
GiNaC::matrix n_matrix(const Quat& x) {
  return GiNaC::matrix(4, 4, GiNaC::lst{x[0], -x[1], -x[2], -x[3],
                                        x[1], x[0], x[3], -x[2],
                                        x[2], -x[3], x[0], x[1],
                                        x[3], x[2], -x[1], x[0]});
}
Quat times(const GiNaC::matrix& m, const Quat& y) {
  Quat r;
  for (unsigned i = 0; i < 4; ++i) {
    ex acc = 0;
    for (unsigned j = 0; j < 4; ++j) acc += m(i, j) * y[static_cast<int>(j)];
    r[static_cast<int>(i)] = acc;
  }
  return r;
}

std::string reference_form_text(const std::string& form) {
  const std::map<std::string, ErrorVariable> variables{{"(1.1)", ErrorVariable::nu_v},
                                                       {"(1.2)", ErrorVariable::nu_star_v},
                                                       {"(1.3)", ErrorVariable::N},
                                                       {"(1.4)", ErrorVariable::N_star}};
  const auto it = variables.find(form);
  if (it == variables.end()) throw std::invalid_argument("reference_form_text: '" + form + "' is not (1.1)-(1.4)");
  const FormSymbols f;
  const FormGains gains{f.P0, f.p_v, f.Q0, f.q_v, f.p, f.q};
  const bool quaternion = form == "(1.3)" || form == "(1.4)";
  const std::vector<ex> side =
      quaternion ? ReferenceForm(it->second).residual(components(f.mu), components(f.mu_dot), components(f.mu_ddot), gains)
                 : ReferenceForm(it->second).residual(components(f.y), components(f.y_dot), components(f.y_ddot), gains);
  std::ostringstream os;
  for (std::size_t i = 0; i < side.size(); ++i) os << (i ? "; " : "") << "[" << i << "] " << side[i];
  return os.str();
}

std::vector<FormCheck> section1_form_checks() {
  std::vector<FormCheck> c;
  c.push_back({"(1.5)", "(1.1) with P0 = p0 E, Q0 = q0 E", std::string(kOverdots) + "the first y-dot read as y-ddot",
               [](const FormSymbols& f) {
                 return components(f.y_ddot + f.p0 * f.y_dot + cross(f.p_v, f.y_dot) + f.q0 * f.y +
                                   cross(f.q_v, f.y));
               },
               form_1_1_scalar_diagonal, "", nullptr});
  c.push_back({"(1.6)", "(1.2) with P0* = p0* E, Q0* = q0* E",
               std::string(kOverdots) + "the first z-dot read as z-ddot, z x p_v* as z-dot x p_v*",
               [](const FormSymbols& f) {
                 return components(f.y_ddot + f.p0 * f.y_dot + cross(f.y_dot, f.p_v) + f.q0 * f.y +
                                   cross(f.y, f.q_v));
               },
               form_1_2_scalar_diagonal, "", nullptr});
  c.push_back({"(1.7)", "(1.3) with mu = N - 1", "",
               [](const FormSymbols& f) { return components(f.mu_ddot + f.p * f.mu_dot + f.q * f.mu); },
               form_1_3, "", nullptr});
  c.push_back({"(1.8)", "(1.4) with mu* = N* - 1", "",
               [](const FormSymbols& f) { return components(f.mu_ddot + f.p * f.mu_dot + f.q * f.mu); },
               form_1_4, "mu*'' + mu*' o p* + mu* o q* = 0 (operand order of (1.4))",
               [](const FormSymbols& f) { return components(f.mu_ddot + f.mu_dot * f.p + f.mu * f.q); }});
  c.push_back({"(1.9)", "scalar part of (1.7)", "",
               [](const FormSymbols& f) {
                 return std::vector<ex>{f.mu_ddot.w + f.p.w * f.mu_dot.w - dot(f.p.v, f.mu_dot.v) +
                                        f.q.w * f.mu.w - dot(f.q.v, f.mu.v)};
               },
               [](const FormSymbols& f) {
                 return std::vector<ex>{(f.mu_ddot + f.p * f.mu_dot + f.q * f.mu).w};
               },
               "", nullptr});
  c.push_back({"(1.10)", "vector part of (1.7)", std::string(kOverdots) + "mu_0 p_v read as mu_0-dot p_v",
               [](const FormSymbols& f) {
                 return components(f.mu_ddot.v + f.p.w * f.mu_dot.v + f.mu_dot.w * f.p.v +
                                   cross(f.p.v, f.mu_dot.v) + f.q.w * f.mu.v + f.mu.w * f.q.v +
                                   cross(f.q.v, f.mu.v));
               },
               [](const FormSymbols& f) { return components((f.mu_ddot + f.p * f.mu_dot + f.q * f.mu).v); },
               "", nullptr});
  c.push_back({"(1.11)", "(1.3) with mu = N - 1, m(.) of (1.13)", "",
               [](const FormSymbols& f) {
                 return components(f.mu_ddot + times(m_matrix(f.p), f.mu_dot) + times(m_matrix(f.q), f.mu));
               },
               form_1_3, "", nullptr});
  c.push_back({"(1.12)", "(1.4) with mu* = N* - 1, n(.) of (1.13)", "",
               [](const FormSymbols& f) {
                 return components(f.mu_ddot + times(n_matrix(f.p), f.mu_dot) + times(n_matrix(f.q), f.mu));
               },
               form_1_4, "", nullptr});
  c.push_back({"(1.13)", "m(x) y = x o y and n(x) y = y o x", "",
               [](const FormSymbols& f) {
                 std::vector<ex> r = components(times(m_matrix(f.p), f.q));
                 for (const ex& e : components(times(n_matrix(f.p), f.q))) r.push_back(e);
                 return r;
               },
               [](const FormSymbols& f) {
                 std::vector<ex> r = components(f.p * f.q);
                 for (const ex& e : components(f.q * f.p)) r.push_back(e);
                 return r;
               },
               "", nullptr});
  c.push_back({"(1.14)", "m(x) = x0 E + m(x_v), n(x) = x0 E + n(x_v)", "",
               [](const FormSymbols& f) {
                 std::vector<ex> r = components(times(m_matrix(f.p), f.q));
                 for (const ex& e : components(times(n_matrix(f.p), f.q))) r.push_back(e);
                 return r;
               },
               [](const FormSymbols& f) {
                 const Quat pv = Quat::from_vector(f.p.v);
                 std::vector<ex> r = components(f.p.w * f.q + times(m_matrix(pv), f.q));
                 for (const ex& e : components(f.p.w * f.q + times(n_matrix(pv), f.q))) r.push_back(e);
                 return r;
               },
               "", nullptr});
  c.push_back({"(1.15)", "(1.11) by (1.14), so (1.3)",
               std::string(kOverdots) + "mu'' + p0 mu' + m(p_v) mu' + q0 mu + m(q_v) mu",
               [](const FormSymbols& f) {
                 return components(f.mu_ddot + f.p.w * f.mu_dot + times(m_matrix(Quat::from_vector(f.p.v)), f.mu_dot) +
                                   f.q.w * f.mu + times(m_matrix(Quat::from_vector(f.q.v)), f.mu));
               },
               form_1_3, "", nullptr});
  c.push_back({"(1.16)", "(1.12) by (1.14), so (1.4)",
               std::string(kOverdots) + "mu*'' + p0* mu*' + n(p_v*) mu*' + q0* mu* + n(q_v*) mu*",
               [](const FormSymbols& f) {
                 return components(f.mu_ddot + f.p.w * f.mu_dot + times(n_matrix(Quat::from_vector(f.p.v)), f.mu_dot) +
                                   f.q.w * f.mu + times(n_matrix(Quat::from_vector(f.q.v)), f.mu));
               },
               form_1_4, "", nullptr});
  return c;
}

FormCheckResult check_form(const FormCheck& check) {
  const FormSymbols f;
  FormCheckResult r{check.equation, check.claim, check.reading, check.correction, false, false, ""};
  auto difference = [&](const FormSide& side, std::string* text) {
    const std::vector<ex> a = side(f), b = check.anchor(f);
    if (a.size() != b.size()) {
      if (text) *text = "the forms have " + std::to_string(a.size()) + " and " +
                        std::to_string(b.size()) + " components";
      return false;
    }
    bool zero = true;
    std::ostringstream os;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const ex d = GiNaC::expand(a[i] - b[i]);
      if (!d.is_zero()) {
        zero = false;
        os << (os.tellp() > 0 ? "; " : "") << "[" << i << "] " << d;
      }
    }
    if (text) *text = os.str();
    return zero;
  };
  r.agrees = difference(check.printed, &r.difference);
  if (check.corrected) r.correction_agrees = difference(check.corrected, nullptr);
  auto components = [&](const FormSide& side) {
    std::ostringstream os;
    const std::vector<ex> v = side(f);
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? "; " : "") << "[" << i << "] " << v[i];
    return os.str();
  };
  r.printed = components(check.printed);
  if (check.corrected) r.corrected_form = components(check.corrected);
  return r;
}

}  // namespace etalon::symbolic
