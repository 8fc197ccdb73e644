#include "symbolic/latex_form.hpp"

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/law.hpp"

#include <ginac/parser.h>

#include <algorithm>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace etalon::symbolic {
namespace {

using GiNaC::symbol;

std::string index_plus(const std::string& digits, int shift) {
  return std::to_string(std::stoi(digits) + shift);
}

// A name's TeX when it is none of the project's: upright, underscores escaped.
std::string upright(const std::string& name) {
  std::string out = "\\mathrm{";
  for (char c : name) {
    if (c == '_') out += "\\_";
    else if (std::isalnum(static_cast<unsigned char>(c))) out += c;
  }
  return out + "}";
}

const std::set<std::string>& greek() {
  static const std::set<std::string> g{"alpha", "beta", "gamma", "delta", "Delta", "epsilon", "theta", "Theta",
                                       "lambda", "Lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "phi",
                                       "psi", "omega", "Omega", "eta", "zeta", "chi", "kappa"};
  return g;
}

// Unit quaternions whose scalar part is fixed by ‖·‖ = 1 (stem of the scalar-first components).
const std::vector<std::string>& unit_stems() {
  static const std::vector<std::string> s{"lambda", "lambdap", "nu_star_", "nu_", "n"};
  return s;
}

// Symbols whose monomials head a collected group: the rate errors, the body rate, μ̇.
bool rate_symbol(const std::string& name) {
  static const std::regex r(R"((d[1-3])|(omegaz?[1-3])|((delta|Delta)_omega(_xi)?_[0-2])|(mu_dot[0-3]))");
  return std::regex_match(name, r);
}

// The text a difference was printed in: GiNaC's syntax over identifiers, numbers and + - * / ^ ( ),
// integer exponents of at most two digits (no huge number is ever computed from a file).
bool plain_formula(const std::string& text) {
  static const std::regex allowed(R"([A-Za-z0-9_+\-*/^() .]*)");
  static const std::regex big_power(R"(\^\(?-?\d{3,})");
  return text.size() <= kLongestFormulaText && std::regex_match(text, allowed) && !std::regex_search(text, big_power) &&
         text.find_first_not_of(" ") != std::string::npos;
}

// A sum of LaTeX terms, each with its own sign, in the order of their text (GiNaC's own order
// follows its hashes, which differ from run to run; the documents must not).
std::string join_terms(std::vector<std::string> terms) {
  auto unsigned_text = [](const std::string& t) { return t.rfind("-", 0) == 0 ? t.substr(1) : t; };
  std::sort(terms.begin(), terms.end(), [&](const std::string& a, const std::string& b) {
    return std::make_pair(unsigned_text(a), a) < std::make_pair(unsigned_text(b), b);
  });
  std::string out;
  for (const std::string& t : terms) {
    if (out.empty()) out = t;
    else out += (t.rfind("-", 0) == 0 ? " " : " + ") + t;
  }
  return out.empty() ? "0" : out;
}

std::string print(const ex& e, ErrorFrame frame);

std::string digits(const GiNaC::numeric& n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

std::string print_number(const GiNaC::numeric& n) {
  if (n.is_integer()) return digits(n);
  if (n.is_rational()) {
    const std::string sign = n.is_negative() ? "-" : "";
    return sign + "\\frac{" + digits(GiNaC::abs(n.numer())) + "}{" + digits(n.denom()) + "}";
  }
  std::ostringstream os;
  os << GiNaC::latex << ex(n);
  return os.str();
}

// A factor of a product: a sum in parentheses.
std::string factor_text(const ex& f, ErrorFrame frame) {
  const std::string t = print(f, frame);
  return GiNaC::is_a<GiNaC::add>(f) ? "\\left(" + t + "\\right)" : t;
}

std::string print_power(const ex& base, const ex& exponent, ErrorFrame frame) {
  const bool simple =
      GiNaC::is_a<symbol>(base) || (GiNaC::is_a<GiNaC::numeric>(base) && !base.info(GiNaC::info_flags::negative));
  const std::string b = simple ? print(base, frame) : "\\left(" + print(base, frame) + "\\right)";
  return "{" + b + "}^{" + print(exponent, frame) + "}";
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& t : v) out += (out.empty() ? "" : " ") + t;
  return out;
}

// A product (or one factor): its numeric coefficient first, the factors with negative integer
// exponents under a fraction bar, each side in the order of its text.
std::string print_product(const std::vector<ex>& given, ErrorFrame frame) {
  GiNaC::numeric coefficient = 1;
  std::vector<std::string> numer, denom;
  // Each sum (or integer power of one) written with its first term (in text order) positive: the
  // sign GiNaC's hash order gave it changes from run to run, the document must not.
  std::vector<ex> factors;
  for (const ex& f : given) {
    const bool powered = GiNaC::is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::integer);
    const ex base = powered ? f.op(0) : f;
    if (!GiNaC::is_a<GiNaC::add>(base) || print(base, frame).rfind("-", 0) != 0) {
      factors.push_back(f);
      continue;
    }
    ex negated = 0;
    for (const ex& t : base) negated += -t;
    const bool odd = !powered || GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_odd();
    if (odd) coefficient = -coefficient;
    factors.push_back(powered ? GiNaC::pow(negated, f.op(1)) : negated);
  }
  for (const ex& f : factors) {
    if (GiNaC::is_a<GiNaC::numeric>(f)) {
      coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
    } else if (GiNaC::is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::negint)) {
      const ex k = -f.op(1);
      denom.push_back(k.is_equal(1) ? factor_text(f.op(0), frame) : print_power(f.op(0), k, frame));
    } else {
      numer.push_back(factor_text(f, frame));
    }
  }
  std::sort(numer.begin(), numer.end());
  std::sort(denom.begin(), denom.end());
  const std::string sign = coefficient.is_negative() ? "-" : "";
  const GiNaC::numeric c = GiNaC::abs(coefficient);
  const std::string num = joined(numer);
  if (!denom.empty()) {   // c = a/b: a over the fraction bar, b under it
    const std::string a = digits(c.numer()), b = c.denom().is_equal(1) ? "" : digits(c.denom()) + " ";
    const std::string top = num.empty() ? a : (a == "1" ? "" : a + " ") + num;
    return sign + "\\frac{" + top + "}{" + b + joined(denom) + "}";
  }
  if (num.empty()) return sign + print_number(c);
  return sign + (c.is_equal(1) ? "" : print_number(c) + " ") + num;
}

std::string print(const ex& e, ErrorFrame frame) {
  if (GiNaC::is_a<symbol>(e)) return "{" + tex_name(GiNaC::ex_to<symbol>(e).get_name(), frame) + "}";
  if (GiNaC::is_a<GiNaC::numeric>(e)) return print_number(GiNaC::ex_to<GiNaC::numeric>(e));
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::vector<std::string> terms;
    for (const ex& t : e) terms.push_back(print(t, frame));
    return join_terms(terms);
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) return print_product(std::vector<ex>(e.begin(), e.end()), frame);
  if (GiNaC::is_a<GiNaC::power>(e)) {
    if (e.op(1).info(GiNaC::info_flags::negint)) return print_product({e}, frame);
    return print_power(e.op(0), e.op(1), frame);
  }
  // Anything else (a function, a constant): GiNaC's LaTeX printer, its symbols given their TeX.
  GiNaC::exmap m;
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<symbol>(*it) && !m.count(*it)) {
      const std::string name = GiNaC::ex_to<symbol>(*it).get_name();
      m[*it] = symbol(name, "{" + tex_name(name, frame) + "}");
    }
  std::ostringstream os;
  os << GiNaC::latex << e.subs(m);
  return os.str();
}

// e reduced on the unit spheres of the quaternions it holds (their scalar parts squared written
// as 1 minus the vector parts squared), then expanded.
ex on_spheres(const ex& e, GiNaC::symtab& syms) {
  std::vector<std::pair<symbol, ex>> constraints;
  for (const std::string& stem : unit_stems()) {
    const auto w = syms.find(stem + "0");
    if (w == syms.end()) continue;
    ex rest = 1;
    for (int i = 1; i <= 3; ++i) {
      const std::string name = stem + std::to_string(i);
      if (!syms.count(name)) syms[name] = symbol(name);
      rest -= GiNaC::pow(syms[name], 2);
    }
    constraints.emplace_back(GiNaC::ex_to<symbol>(w->second), rest);
  }
  return GiNaC::expand(constraints.empty() ? GiNaC::normal(e) : simplify_on_spheres(e, constraints));
}

// e grouped by its monomials in the rate symbols, each coefficient factored; the terms free of
// them last.
std::string collected(const ex& e, ErrorFrame frame) {
  const ex x = GiNaC::expand(e);
  std::vector<ex> terms;
  if (GiNaC::is_a<GiNaC::add>(x))
    for (std::size_t i = 0; i < x.nops(); ++i) terms.push_back(x.op(i));
  else
    terms.push_back(x);
  std::map<ex, ex, GiNaC::ex_is_less> groups;   // rate monomial -> coefficient
  ex free = 0;
  for (const ex& t : terms) {
    ex rate = 1, coefficient = 1;
    const std::vector<ex> factors =
        GiNaC::is_a<GiNaC::mul>(t) ? std::vector<ex>(t.begin(), t.end()) : std::vector<ex>{t};
    for (const ex& f : factors) {
      const ex base = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
      if (GiNaC::is_a<symbol>(base) && rate_symbol(GiNaC::ex_to<symbol>(base).get_name()))
        rate *= f;
      else
        coefficient *= f;
    }
    if (rate.is_equal(1)) free += coefficient;
    else groups[rate] += coefficient;
  }
  std::vector<std::string> out;
  auto term = [&](const ex& coefficient, const ex& rate) {
    const ex c = GiNaC::factor(GiNaC::normal(coefficient));
    if (c.is_zero()) return;
    // Each factor that is a sum written with its first term (in text order) positive, so the
    // sign factor() chose does not change the document.
    std::vector<ex> factors;
    GiNaC::numeric sign = 1;
    for (const ex& f : GiNaC::is_a<GiNaC::mul>(c) ? std::vector<ex>(c.begin(), c.end()) : std::vector<ex>{c}) {
      if (GiNaC::is_a<GiNaC::add>(f) && print(f, frame).rfind("-", 0) == 0) {
        factors.push_back(GiNaC::expand(-f));
        sign = -sign;
      } else {
        factors.push_back(f);
      }
    }
    factors.push_back(sign);
    for (const ex& r : GiNaC::is_a<GiNaC::mul>(rate) ? std::vector<ex>(rate.begin(), rate.end()) : std::vector<ex>{rate})
      if (!r.is_equal(1)) factors.push_back(r);
    out.push_back(print_product(factors, frame));
  };
  for (const auto& [rate, coefficient] : groups) term(coefficient, rate);
  if (!free.is_zero()) term(free, 1);
  return join_terms(out);
}

}  // namespace

std::string tex_name(const std::string& name, ErrorFrame frame) {
  static const std::vector<std::pair<std::regex, std::string>> fixed = {
      {std::regex(R"(lambdap([0-3]))"), "\\lambda^{\\circ}_{$1}"},
      {std::regex(R"(lambda([0-3]))"), "\\lambda_{$1}"},
      {std::regex(R"(omegaz([1-3]))"), "\\omega^{\\circ}_{Z$1}"},
      {std::regex(R"(epsz([1-3]))"), "\\varepsilon^{\\circ}_{Z$1}"},
      {std::regex(R"(omega([0-3]))"), "\\omega_{$1}"},
      {std::regex(R"(J([1-3])([1-3]))"), "J_{$1$2}"},
      {std::regex(R"(M([1-3]))"), "M_{$1}"},
      {std::regex(R"(P0_?([1-3]))"), "P_{0,$1}"},
      {std::regex(R"(Q0_?([1-3]))"), "Q_{0,$1}"},
      {std::regex(R"(pv([1-3]))"), "p_{v$1}"},
      {std::regex(R"(qv([1-3]))"), "q_{v$1}"},
      {std::regex(R"(([pqsu])([0-3]?))"), "$1_{$2}"},
      {std::regex(R"(nu_star_([0-3]))"), "\\nu^{*}_{$1}"},
      {std::regex(R"(nu_([0-3]))"), "\\nu_{$1}"},
      {std::regex(R"(mu_dot([0-3]))"), "\\dot{\\mu}_{$1}"},
      {std::regex(R"(mu_ddot([0-3]))"), "\\ddot{\\mu}_{$1}"},
      {std::regex(R"(mu([0-3]))"), "\\mu_{$1}"},
      {std::regex(R"(y_dot([1-3]))"), "\\dot{y}_{$1}"},
      {std::regex(R"(y_ddot([1-3]))"), "\\ddot{y}_{$1}"},
      {std::regex(R"(y([1-3]))"), "y_{$1}"},
  };
  if (name == "s") return "s";
  if (name == "omega0") return "\\omega_{0}";
  if (name == "s_dot") return "\\dot{s}";
  if (name == "omega0_dot") return "\\dot{\\omega}_{0}";
  std::smatch m;
  // Error coordinates (error_coordinates.hpp): n, d by the law's frame.
  static const std::regex n_re(R"(n([0-3]))"), d_re(R"(d([1-3]))");
  if (std::regex_match(name, m, n_re))
    return (frame == ErrorFrame::delta ? "\\nu_{" : frame == ErrorFrame::Delta ? "\\nu^{*}_{" : "n_{") + m.str(1) + "}";
  if (std::regex_match(name, m, d_re))
    return (frame == ErrorFrame::delta ? "\\delta\\omega_{\\xi" : frame == ErrorFrame::Delta ? "\\Delta\\omega_{X" : "d_{") +
           m.str(1) + "}";
  // The law steps' 3-vectors (straight_line_program.hpp), components 0..2 for the paper's 1..3.
  static const std::regex step_vec(R"((delta|Delta)_(omega|u|eps)(_xi)?_([0-2]))");
  if (std::regex_match(name, m, step_vec)) {
    const std::string letter = m.str(2) == "eps" ? "\\varepsilon" : m.str(2) == "omega" ? "\\omega" : "u";
    return "\\" + m.str(1) + (letter == "u" ? " u" : letter) + "_{" + (m.str(3).empty() ? "X" : "\\xi") +
           index_plus(m.str(4), 1) + "}";
  }
  static const std::regex two_nu_v(R"(two_nu_v_([0-2]))");
  if (std::regex_match(name, m, two_nu_v)) return "(2\\nu^{*}_{v})_{" + index_plus(m.str(1), 1) + "}";
  static const std::regex eps_x(R"(eps_x_([0-2]))");
  if (std::regex_match(name, m, eps_x)) return "\\varepsilon_{X" + index_plus(m.str(1), 1) + "}";
  for (const auto& [re, tex] : fixed)
    if (std::regex_match(name, m, re)) return m.format(tex);
  if (greek().count(name)) return "\\" + name;
  return upright(name);
}

std::string latex_form(const ex& e, ErrorFrame frame) { return print(e, frame); }

std::optional<std::vector<LatexComponent>> latex_components(const std::string& text, ErrorFrame frame,
                                                            std::size_t readable_above) {
  // "[i] expr; [j] expr", "[name] expr; …" or one expression.
  std::vector<std::pair<std::string, std::string>> parts;
  static const std::regex component(R"(\s*\[([A-Za-z0-9_]{1,40})\]\s*([^;]*))");
  if (text.find('[') != std::string::npos) {
    std::size_t at = 0;
    while (at <= text.size()) {
      const std::size_t end = std::min(text.find(';', at), text.size());
      std::smatch m;
      const std::string piece = text.substr(at, end - at);
      if (!std::regex_match(piece, m, component)) return std::nullopt;
      parts.emplace_back(m.str(1), m.str(2));
      at = end + 1;
    }
  } else {
    parts.emplace_back("", text);
  }
  // A three-vector's components [0]..[2] are the paper's 1..3 (a quaternion's stay 0..3).
  if (parts.size() == 3 && parts[0].first == "0" && parts[2].first == "2")
    for (auto& p : parts) p.first = std::to_string(std::stoi(p.first) + 1);
  GiNaC::parser reader(GiNaC::symtab(), false, GiNaC::prototype_table());   // no functions
  std::vector<LatexComponent> out;
  for (const auto& [label, formula] : parts) {
    if (!plain_formula(formula)) return std::nullopt;
    ex e;
    try {
      e = reader(formula);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    const bool numbered = label.find_first_not_of("0123456789") == std::string::npos;
    LatexComponent c{label, latex_form(e, frame), "",
                     label.empty() ? "" : numbered ? "[" + label + "]\\;" : tex_name(label, frame) + " = "};
    c.readable = c.full.size() > readable_above ? collected(on_spheres(e, reader.get_syms()), frame) : c.full;
    out.push_back(c);
  }
  return out;
}

bool too_long_to_read(const std::vector<LatexComponent>& components) {
  for (const auto& c : components)
    if (c.readable != c.full) return true;
  return false;
}

std::vector<ProsePiece> prose_pieces(const std::string& prose) {
  // A math token: an optional δ/Δ prefix word, a Greek name or a single letter, optional _sub,
  // optional *, optional primes; or a symbol applied to one, like C(v*).
  static const std::string greek_names =
      "alpha|beta|gamma|delta|Delta|epsilon|eps|theta|Theta|lambda|Lambda|mu|nu|xi|rho|sigma|phi|psi|omega|Omega";
  static const std::regex token(
      "((?:\\b(?:delta|Delta) )?\\b(?:" + greek_names +
      R"()(?:\d+|_[A-Za-z0-9]+)?\*?(?:_[A-Za-z0-9]+)?'*(?:\^-?\d+|\^\*)?)" +   // omega*_Z, lambda_0^*
      R"(|(?:\b(?:delta|Delta) )[A-Z](?:_[A-Za-z0-9]+)?)" +                      // δU_ξ
      R"(|\b[A-Za-z]\d?(?:_[A-Za-z0-9]+)?(?:\*'*|'+))" +                          // p*, P0*, s', z''
      R"(|\b[A-Z]_[A-Za-z0-9]+)" +                                                // E_X
      R"(|\b[a-z]_dot)" +                                                         // s_dot
      R"(|\b[a-z]\^-?\d+)" +                                                      // r^-2
      R"(|\b[A-Za-z]\(\w+\*?\)))" +                                               // C(v*), K(p_v*)
      R"((?![A-Za-z0-9(]))");
  auto symbol_tex = [](const std::string& base) {
    if (base == "eps" || base == "epsilon") return std::string("\\varepsilon");
    const std::size_t digit = base.find_first_of("0123456789");   // omega0 -> \omega_{0}
    if (digit != std::string::npos && digit > 0 && greek().count(base.substr(0, digit)) &&
        base.find_first_not_of("0123456789", digit) == std::string::npos)
      return "\\" + base.substr(0, digit) + "_{" + base.substr(digit) + "}";
    return greek().count(base) ? "\\" + base : base;
  };
  std::function<std::string(std::string)> tex_token = [&](std::string t) -> std::string {
    const std::string dot = "_dot";   // omega0_dot -> \dot{\omega}_{0}
    if (t.size() > dot.size() && t.compare(t.size() - dot.size(), dot.size(), dot) == 0) {
      const std::string inner = tex_token(t.substr(0, t.size() - dot.size()));
      const std::size_t sub = inner.find("_{");
      return sub == std::string::npos ? "\\dot{" + inner + "}" : "\\dot{" + inner.substr(0, sub) + "}" + inner.substr(sub);
    }
    std::string prefix;
    if (t.rfind("delta ", 0) == 0 || t.rfind("Delta ", 0) == 0) prefix = "\\" + t.substr(0, 5), t = t.substr(6);
    const auto paren = t.find('(');
    if (paren != std::string::npos) {   // C(v*)
      std::string arg = t.substr(paren + 1, t.size() - paren - 2);
      const bool starred = !arg.empty() && arg.back() == '*';
      if (starred) arg.pop_back();
      return prefix + t.substr(0, paren) + "(" + symbol_tex(arg) + (starred ? "^{*}" : "") + ")";
    }
    std::string power;
    const auto caret = t.find('^');
    if (caret != std::string::npos) power = t.substr(caret + 1), t = t.substr(0, caret);
    std::string primes, star;
    while (!t.empty() && t.back() == '\'') primes += "\\prime", t.pop_back();
    if (t.find('*') != std::string::npos) star = "*", t.erase(std::remove(t.begin(), t.end(), '*'), t.end());
    std::string base = t, sub;
    const auto u = t.find('_');
    if (u != std::string::npos) base = t.substr(0, u), sub = t.substr(u + 1);
    const auto digit = base.find_first_of("0123456789");
    if (digit != std::string::npos && sub.empty()) sub = base.substr(digit), base = base.substr(0, digit);
    std::string tex = prefix + symbol_tex(base);
    if (!star.empty() || !primes.empty()) tex += "^{" + star + primes + "}";
    if (!sub.empty()) tex += "_{" + (sub == "xi" ? std::string("\\xi") : sub) + "}";
    if (!power.empty()) tex = "{" + tex + "}^{" + power + "}";
    return tex;
  };
  std::vector<ProsePiece> out;
  auto add = [&](bool math, const std::string& s) {
    if (s.empty()) return;
    if (!out.empty() && out.back().math == math) out.back().text += s;
    else out.push_back({math, s});
  };
  std::string rest = prose;
  std::smatch m;
  while (std::regex_search(rest, m, token)) {
    const std::string before = m.prefix().str();
    const bool joins = !out.empty() && out.back().math && rest.size() != prose.size();
    if (joins && m.position(0) == 3 && (before == " o " || before == " x "))
      add(true, before == " o " ? " \\circ " : " \\times ");   // ∘ and × between two quantities
    else if (joins && (before == " + " || before == " - " || before == " = "))
      add(true, before);
    else
      add(false, before);
    add(true, tex_token(m.str(1)));
    rest = m.suffix().str();
  }
  add(false, rest);
  return out;
}

ErrorFrame error_frame_of(const std::string& source) {
  for (const Law* law : law_catalogue())
    if (law->id() == source) {
      switch (law->shape().variable) {
        case ErrorVariable::nu_v:
        case ErrorVariable::theta_xi:
        case ErrorVariable::N: return ErrorFrame::delta;
        default: return ErrorFrame::Delta;
      }
    }
  return ErrorFrame::unknown;
}

}  // namespace etalon::symbolic
