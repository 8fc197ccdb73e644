#include "symbolic/codegen.hpp"

#include "symbolic/kernel_interface.hpp"

#include <boost/crc.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace etalon::symbolic {
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

namespace {

struct Assignment {
  GiNaC::symbol lhs;
  ex rhs;
  std::string comment;   // equation number of the step, printed once per group
};

class Printer {
 public:
  explicit Printer(std::map<std::string, std::string> names) : names_(std::move(names)) {}
  int operations = 0;
  void add_name(const std::string& symbol, const std::string& c_name) { names_[symbol] = c_name; }

  std::string print(const ex& e) {
    if (is_a<GiNaC::add>(e)) return print_add(e);
    bool negative = false;
    std::string t = print_term(e, negative);
    if (negative) {
      ++operations;
      return "-" + t;
    }
    return t;
  }

 private:
  std::map<std::string, std::string> names_;

  static std::string number(const GiNaC::numeric& n) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", n.to_double());
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
  }

  public:
  // A sum inside a product has no sign of its own: GiNaC may hold x·(a − b) as −x·(b − a)
  // depending on its internal term order. The canonical choice: the sum whose first term, in
  // printed order, is positive; `flip` says whether that is the negated one.
  bool needs_flip(const ex& sum) {
    Printer scratch(names_);
    std::string first;
    bool first_negative = false;
    for (const auto& t : sum) {
      bool negative = false;
      const std::string s = scratch.print_term(t, negative);
      if (first.empty() || s < first) first = s, first_negative = negative;
    }
    return first_negative;
  }
  private:

  std::string atom(const ex& e, bool flip = false) {
    if (is_a<GiNaC::symbol>(e)) {
      const auto it = names_.find(ex_to<GiNaC::symbol>(e).get_name());
      if (it == names_.end()) throw std::logic_error("codegen: unknown symbol " + ex_to<GiNaC::symbol>(e).get_name());
      return it->second;
    }
    if (is_a<GiNaC::numeric>(e)) return number(ex_to<GiNaC::numeric>(e));
    if (is_a<GiNaC::add>(e)) return "(" + print_add(e, flip) + ")";
    return "(" + print(e) + ")";
  }

  // b^n for integer n ≥ 1, as a product; a sum base in its canonical sign (`flip`).
  std::string power(const ex& base, int n, bool flip = false) {
    const std::string b = atom(base, flip);
    std::string s = b;
    for (int i = 1; i < n; ++i) s += "*" + b;
    operations += n - 1;
    return s;
  }

  // A product (or single factor) without its sign; `negative` reports the sign.
  std::string print_term(const ex& e, bool& negative) {
    std::vector<ex> factors;
    GiNaC::numeric coeff = 1;
    if (is_a<GiNaC::mul>(e)) {
      for (const auto& f : e) {
        if (is_a<GiNaC::numeric>(f)) coeff *= ex_to<GiNaC::numeric>(f);
        else factors.push_back(f);
      }
    } else if (is_a<GiNaC::numeric>(e)) {
      coeff = ex_to<GiNaC::numeric>(e);
    } else {
      factors.push_back(e);
    }
    negative = coeff.is_negative();
    if (negative) coeff = -coeff;
    std::vector<std::string> num, den;
    for (const auto& f : factors) {
      if (is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) &&
          ex_to<GiNaC::numeric>(f.op(1)).is_integer()) {
        const int n = ex_to<GiNaC::numeric>(f.op(1)).to_int();
        const bool flip = is_a<GiNaC::add>(f.op(0)) && needs_flip(f.op(0));
        if (flip && n % 2 != 0) negative = !negative;
        (n > 0 ? num : den).push_back(power(f.op(0), std::abs(n), flip));
      } else if (is_a<GiNaC::power>(f)) {
        throw std::logic_error("codegen: non-integer power");
      } else if (is_a<GiNaC::add>(f)) {
        const bool flip = needs_flip(f);
        if (flip) negative = !negative;
        num.push_back(atom(f, flip));
      } else {
        num.push_back(atom(f));
      }
    }
    std::sort(num.begin(), num.end());
    std::sort(den.begin(), den.end());
    if (!coeff.is_equal(1) || num.empty()) num.insert(num.begin(), number(coeff));
    std::string s;
    for (std::size_t i = 0; i < num.size(); ++i) s += (i ? "*" : "") + num[i];
    operations += static_cast<int>(num.size()) - 1;
    if (!den.empty()) {
      std::string d;
      for (std::size_t i = 0; i < den.size(); ++i) d += (i ? "*" : "") + den[i];
      operations += static_cast<int>(den.size()) - 1 + 1;
      s += "/" + (den.size() > 1 || d.find('*') != std::string::npos ? "(" + d + ")" : d);
    }
    return s;
  }

  std::string print_add(const ex& e, bool flip = false) {
    std::vector<std::string> pos, neg;
    for (const auto& t : e) {
      bool negative = false;
      const std::string s = print_term(t, negative);
      (negative != flip ? neg : pos).push_back(s);
    }
    std::sort(pos.begin(), pos.end());
    std::sort(neg.begin(), neg.end());
    std::string s;
    for (std::size_t i = 0; i < pos.size(); ++i) s += (i ? " + " : "") + pos[i];
    for (std::size_t i = 0; i < neg.size(); ++i) s += (s.empty() ? "-" : " - ") + neg[i];
    operations += static_cast<int>(pos.size() + neg.size()) - 1 + (pos.empty() ? 1 : 0);
    return s;
  }
};

// A sum and its negation are one candidate, kept in the printer's canonical sign (so the choice
// does not depend on which sign GiNaC's term order gave each occurrence).
ex canonical_sign(const ex& e, Printer& canon) {
  return is_a<GiNaC::add>(e) && canon.needs_flip(e) ? ex(-e) : e;
}

// Subexpressions worth a temporary: sums, products and powers other than a bare negation.
void count_subexpressions(const ex& e, std::map<ex, int, GiNaC::ex_is_less>& counts, Printer& canon) {
  if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e)) return;
  const bool negation = is_a<GiNaC::mul>(e) && e.nops() == 2 && e.op(1).is_equal(-1);
  if (!negation) ++counts[canonical_sign(e, canon)];
  for (const auto& c : e) count_subexpressions(c, counts, canon);
}

// Hoists subexpressions that occur more than once (within or across steps) into temporaries.
std::vector<Assignment> eliminate_common_subexpressions(std::vector<Assignment> code,
                                                        std::map<std::string, std::string>& names,
                                                        Printer& canon) {
  for (int k = 0;; ++k) {
    std::map<ex, int, GiNaC::ex_is_less> counts;
    for (const auto& a : code) count_subexpressions(a.rhs, counts, canon);
    // Deterministic choice: the largest repeated subexpression, ties by canonical text.
    std::string best_text;
    ex best;
    std::size_t best_size = 0;
    for (const auto& [e, n] : counts) {
      if (n < 2) continue;
      std::size_t size = 0;
      for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) ++size;
      const std::string text = canon.print(e);
      if (size > best_size || (size == best_size && text < best_text)) {
        best = e, best_size = size, best_text = text;
      }
    }
    if (best_size == 0) return code;
    const std::string name = "_cse" + std::to_string(k);   // renamed in reading order below
    GiNaC::symbol t(name);
    names[name] = name;
    canon.add_name(name, name);
    std::vector<Assignment> next;
    bool placed = false;
    for (auto& a : code) {
      GiNaC::exmap both{{best, t}};
      if (is_a<GiNaC::add>(best)) both[ex(-best)] = -t;   // the other sign of the same sum
      const ex replaced = a.rhs.subs(both, GiNaC::subs_options::no_pattern);
      if (!placed && !replaced.is_equal(a.rhs)) {
        next.push_back({t, best, a.comment});
        placed = true;
      }
      next.push_back({a.lhs, replaced, a.comment});
    }
    code = std::move(next);
  }
}

std::string hex32(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}


const char* kBanner = "// DO NOT EDIT: generated by `etalon generate` (symbolic/codegen.cpp)\n";

// Temporaries are numbered in the order they are read, not found.
void number_temporaries(const std::vector<Assignment>& code, std::map<std::string, std::string>& names,
                        const std::string& prefix) {
  int next = 0;
  for (const auto& a : code)
    if (a.lhs.get_name().rfind("_cse", 0) == 0) names[a.lhs.get_name()] = prefix + std::to_string(next++);
}

// The statements of `code` and the output assignments, each output component named as in `outs`.
std::string emit_body(const std::vector<Assignment>& code,
                      const std::vector<std::pair<std::string, ex>>& outs, Printer& printer,
                      const std::map<std::string, std::string>& names) {
  std::ostringstream body;
  std::string last_comment;
  for (const auto& a : code) {
    if (a.comment != last_comment) body << "  // " << a.comment << '\n', last_comment = a.comment;
    body << "  const Scalar " << names.at(a.lhs.get_name()) << " = " << printer.print(a.rhs) << ";\n";
  }
  body << "  // outputs\n";
  for (const auto& [dst, value] : outs) body << "  " << dst << " = " << printer.print(value) << ";\n";
  return body.str();
}

// A kernel struct's type for the kernel's scalar: "LawInputsT<Scalar>" (LawInputs is its double form).
std::string of_scalar(const KernelStruct& s) { return s.type + "T<Scalar>"; }

// "const LawInputsT<Scalar>& in, const ScalarGainInputsT<Scalar>& gains, const RegularStatesT<Scalar>& states"
std::string typed_parameters(const LawShape& shape) {
  std::string p = "const " + of_scalar(instant_inputs()) + "& " + instant_inputs().parameter;
  const KernelStruct& g = gain_inputs(shape.gains);
  p += ", const " + of_scalar(g) + "& " + g.parameter;
  if (const KernelStruct* s = state_inputs(shape.states())) p += ", const " + of_scalar(*s) + "& " + s->parameter;
  return p;
}

// The typed arguments rebuilt from the packed ones of the catalogue's uniform signature.
std::string unpacked_arguments(const LawShape& shape) {
  std::string a = "in, " + of_scalar(gain_inputs(shape.gains)) + "::from(gains)";
  if (const KernelStruct* s = state_inputs(shape.states())) a += ", " + of_scalar(*s) + "::from(states)";
  return a;
}

// Why every kernel is a template: the one text for double and for SIMD batches.
const char* kScalarNote =
    "// A template on its scalar (as SymForce's generated functions are): double for the catalogue,\n"
    "// a SIMD batch for lanes of runs (runtime/flight/kernel_lanes.hpp). Only +, -, * and / on Scalar,\n"
    "// so every lane of a batch gives the double kernel's result to the bit.\n";

// The source of a law relative to the repository root ("symbolic/laws/law_5_7_5_12.cpp").
std::string relative_source(const Law& law) {
  std::string f = law_source_file(law);
  for (const char* top : {"symbolic/", "tests/"})
    if (const auto at = f.rfind(std::string("/") + top); at != std::string::npos) return f.substr(at + 1);
  return f;
}

}  // namespace

namespace {

// The error kernel of one law, before it is written to its error variable's shared file.
struct ErrorKernelBody {
  std::string body;        // statements and output assignments
  int operations = 0;
  std::string structured;  // the hashed input: the variable and every step in canonical text
};

// The error kernel: the form's homogeneous variable x and ẋ along the closed loop (ω̇_X does not
// enter ẋ), with the law's own state rates — the initial constants of the exact transient.
// Written as flat steps (sums of products of symbols, as the law's own steps are): ν (or ν*),
// the rates λ̇ (5.1) and λ̇° (4.1), ν̇ by the chain rule, then x(ν, s) and ẋ. Only the error
// variable and the state rates enter, so the laws of one variable share it (generate_error_kernel
// requires that they do).
ErrorKernelBody derive_error_kernel(const Law& law) {
  const LawShape shape = law.shape();
  ControlledBody b(shape);
  Program prog;
  const LawOutputs out = law.build(b, prog);
  const ReferenceForm form = law.reference_form();
  const KernelStruct& eo = error_outputs();
  std::vector<Assignment> error_code;
  std::vector<std::pair<std::string, ex>> error_outs;
  std::map<std::string, std::string> error_names;
  for (const auto& in : b.inputs()) error_names[in.symbol.get_name()] = in.c_name;
  auto step = [&](const std::string& name, const ex& value, const std::string& comment) {
    const GiNaC::symbol sym(name);
    error_names[name] = name;
    error_code.push_back({sym, value, comment});
    return ex(sym);
  };
  std::vector<ex> rates;
  for (const ex& r : out.state_rates) rates.push_back(prog.flatten(r));
  const VectorField field_ = closed_loop_field(b, Vec3{}, rates);
  const Quat nu_expr = form.unit_error(b);
  Quat nu;
  for (int k = 0; k < 4; ++k) nu[k] = step("nu_" + std::to_string(k), nu_expr[k], "unit error");
  std::vector<std::pair<ex, ex>> y_dot;   // (y, its rate step) for λ, λ°
  for (const auto& [y, ydot] : field_)
    if (nu_expr[0].has(y) || nu_expr[1].has(y) || nu_expr[2].has(y) || nu_expr[3].has(y))
      y_dot.emplace_back(y, step(y.get_name() + "_dot", ydot, "(5.1), (4.1)"));
  Quat nu_dot;
  for (int k = 0; k < 4; ++k) {
    ex acc = 0;
    for (const auto& [y, r] : y_dot) acc += nu_expr[k].diff(GiNaC::ex_to<GiNaC::symbol>(y)) * r;
    nu_dot[k] = step("nu_dot_" + std::to_string(k), acc, "unit error rate");
  }
  const std::vector<ex> x = form.homogeneous_variable(nu, b.s);
  std::vector<GiNaC::symbol> states;   // the states x depends on (s for (1.3), (1.4)) and their rates
  std::vector<ex> state_dot;
  const auto all_states = b.state_symbols();
  for (std::size_t i = 0; i < all_states.size(); ++i) {
    bool used = false;
    for (const ex& xi : x) used = used || xi.has(all_states[i]);
    if (!used) continue;
    states.push_back(all_states[i]);
    state_dot.push_back(step(all_states[i].get_name() + "_dot", rates[i], "state rates"));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    error_outs.emplace_back(c_component(eo, field(eo, "x"), static_cast<int>(i)),
                            step("x_" + std::to_string(i), x[i], form.number() + " x"));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    ex xdot = 0;
    for (int k = 0; k < 4; ++k) xdot += x[i].diff(GiNaC::ex_to<GiNaC::symbol>(nu[k])) * nu_dot[k];
    for (std::size_t j = 0; j < states.size(); ++j) xdot += x[i].diff(states[j]) * state_dot[j];
    error_outs.emplace_back(c_component(eo, field(eo, "x_dot"), static_cast<int>(i)),
                            step("x_dot_" + std::to_string(i), xdot, form.number() + " dx/dt"));
  }
  {  // Drop the steps nothing reads (ν0 for the vector forms, for example).
    std::vector<ex> needed;
    for (const auto& o : error_outs) needed.push_back(o.second);
    std::vector<Assignment> kept;
    for (auto it = error_code.rbegin(); it != error_code.rend(); ++it) {
      bool used = false;
      for (const ex& n : needed) used = used || n.has(it->lhs);
      if (used) needed.push_back(it->rhs), kept.insert(kept.begin(), *it);
    }
    error_code = std::move(kept);
  }
  Printer error_canon(error_names);
  ErrorKernelBody k;
  std::ostringstream structured;
  structured << "error " << to_string(shape.variable) << ' ' << form.number() << '\n';
  for (const auto& a : error_code)
    structured << a.comment << ' ' << a.lhs.get_name() << " = " << error_canon.print(a.rhs) << '\n';
  for (const auto& [dst, value] : error_outs) structured << dst << " = " << error_canon.print(value) << '\n';
  k.structured = structured.str();
  error_code = eliminate_common_subexpressions(std::move(error_code), error_names, error_canon);
  number_temporaries(error_code, error_names, "t");
  Printer error_printer(error_names);
  k.body = emit_body(error_code, error_outs, error_printer, error_names);
  k.operations = error_printer.operations;
  return k;
}

// What x is, per error variable (law_shape.hpp), for the shared file's comments.
std::string error_variable_text(ErrorVariable v) {
  switch (v) {
    case ErrorVariable::nu_v: return "y = nu_v, nu = lambda o conj(lambda_p)";
    case ErrorVariable::theta_xi: return "y = Theta_xi = nu_v/nu0, nu = lambda o conj(lambda_p)";
    case ErrorVariable::nu_star_v: return "z = nu*_v, nu* = conj(lambda_p) o lambda";
    case ErrorVariable::theta_x: return "z = Theta_X = nu*_v/nu*0, nu* = conj(lambda_p) o lambda";
    case ErrorVariable::N: return "mu = N - 1, N = nu/s";
    case ErrorVariable::N_star: return "mu = N* - 1, N* = nu*/s";
  }
  throw std::logic_error("unknown error variable");
}

// The controller states of the laws of a variable (they depend on it alone, law_shape.hpp).
const KernelStruct* error_state_inputs(ErrorVariable v) {
  return state_inputs(LawShape{v, GainStructure::scalar}.states());
}

std::string crc32_of(const std::string& input) {
  boost::crc_32_type crc;
  crc.process_bytes(input.data(), input.size());
  return hex32(crc.checksum());
}

}  // namespace

std::string error_kernel_name(ErrorVariable variable) { return "error_" + to_string(variable); }

GeneratedFile generate_law(const Law& law) {
  const LawShape shape = law.shape();
  ControlledBody b(shape);
  Program prog;
  const LawOutputs out = law.build(b, prog);

  std::map<std::string, std::string> names;
  for (const auto& in : b.inputs()) names[in.symbol.get_name()] = in.c_name;
  for (const auto& s : prog.steps())
    for (const auto& l : s.lhs) names[l.get_name()] = l.get_name();

  // The outputs, named as law_outputs() describes them.
  const KernelStruct& os_desc = law_outputs();
  std::vector<std::pair<std::string, ex>> outs;
  for (int i = 0; i < 3; ++i) outs.emplace_back(c_component(os_desc, field(os_desc, "eps_x"), i), out.eps_x[i]);
  for (int i = 0; i < 3; ++i) outs.emplace_back(c_component(os_desc, field(os_desc, "torque"), i), out.torque[i]);
  for (std::size_t i = 0; i < out.state_rates.size(); ++i)
    outs.emplace_back(c_component(os_desc, field(os_desc, "state_rate"), static_cast<int>(i)), out.state_rates[i]);

  // Live steps: those the outputs reach.
  std::set<std::string> live;
  std::vector<ex> work;
  for (const auto& o : outs) work.push_back(o.second);
  const auto& steps = prog.steps();
  for (auto it = steps.rbegin(); it != steps.rend(); ++it)
    for (std::size_t i = 0; i < it->lhs.size(); ++i) {
      bool needed = false;
      for (const auto& w : work) needed = needed || w.has(it->lhs[i]);
      if (needed) work.push_back(it->rhs[i]), live.insert(it->lhs[i].get_name());
    }
  std::vector<Assignment> code;
  std::ostringstream structured;   // the hashed input: shape and every live step in canonical text
  structured << to_string(shape.variable) << ' ' << to_string(shape.gains) << '\n';
  Printer canon(names);
  for (const auto& s : steps)
    for (std::size_t i = 0; i < s.lhs.size(); ++i)
      if (live.count(s.lhs[i].get_name())) {
        code.push_back({s.lhs[i], s.rhs[i], s.equation + " " + s.name});
        structured << s.equation << ' ' << s.lhs[i].get_name() << " = " << canon.print(s.rhs[i])
                   << '\n';
      }
  code = eliminate_common_subexpressions(std::move(code), names, canon);
  number_temporaries(code, names, "cse");
  Printer printer(names);
  const std::string law_body = emit_body(code, outs, printer, names);
  const int law_ops = printer.operations;
  const ReferenceForm form = law.reference_form();
  structured << "error " << form.number() << '\n';

  GeneratedFile f;
  f.path = "generated/" + law.id() + ".hpp";
  f.operations = law_ops;
  f.input_hash = crc32_of(structured.str());
  const std::string id = law.id();
  const std::string error = error_kernel_name(shape.variable);
  const KernelStruct* st = state_inputs(shape.states());
  std::ostringstream os;
  os << kBanner << "// from " << relative_source(law) << ", input hash crc32:" << f.input_hash << ".\n"
     << "// Law " << law.equations() << ": " << law.title() << ".\n"
     << "// Error variable " << to_string(shape.variable) << ", " << to_string(shape.gains)
     << " gains, states " << to_string(shape.states()) << "; closed loop proved to be reference form "
     << form.number() << " by `etalon verify`.\n"
     << "// Operations: law " << law_ops << " (each +, -, *, /, unary minus and function call counts one).\n"
     << "// Its error kernel is " << error << " (generated/" << error
     << ".hpp), shared by the laws of its error variable.\n"
     << "#pragma once\n\n#include \"etalon/generated/law_interface.hpp\"\n"
     << "#include \"etalon/generated/" << error << ".hpp\"\n\nnamespace etalon::generated {\n\n"
     << "constexpr int " << id << "_operations = " << law_ops << ";\n\n"
     << "// The law: ε_X, U_X and the state rates. No allocation, no branches.\n" << kScalarNote
     << "template <class Scalar>\n"
     << "inline void " << id << "(" << typed_parameters(shape) << ",\n    " << of_scalar(os_desc) << "* "
     << os_desc.parameter << ") {\n"
     << law_body << "}\n\n"
     << "// The catalogue's uniform signature: gains and states packed in their structs' order.\n"
     << "template <class Scalar>\n"
     << "inline void " << id << "_packed(const LawInputsT<Scalar>& in, const Scalar* gains, const Scalar* states,\n"
     << "    LawOutputsT<Scalar>* out) {\n";
  if (!st) os << "  (void)states;\n";
  os << "  " << id << "(" << unpacked_arguments(shape) << ", out);\n}\n\n"
     << "}  // namespace etalon::generated\n";
  f.text = os.str();
  return f;
}

GeneratedFile generate_error_kernel(ErrorVariable variable, const std::vector<const Law*>& laws) {
  const Law* first = nullptr;
  ErrorKernelBody k;
  for (const Law* l : laws) {
    if (l->shape().variable != variable) continue;
    ErrorKernelBody mine = derive_error_kernel(*l);
    if (!first) {
      first = l, k = std::move(mine);
      continue;
    }
    if (mine.body != k.body || mine.structured != k.structured)
      throw std::logic_error("codegen: the error kernel of " + l->id() + " differs from that of " +
                             first->id() + ", both of error variable " + to_string(variable) +
                             " (their state rates differ?): one kernel per error variable cannot hold both");
  }
  if (!first) throw std::logic_error("codegen: no law of error variable " + to_string(variable));
  const std::string gains_parameter = gain_inputs(GainStructure::scalar).parameter;
  if (k.body.find(gains_parameter + ".") != std::string::npos)
    throw std::logic_error("codegen: the error kernel of error variable " + to_string(variable) +
                           " (" + first->id() + ") reads the gains: it cannot be shared by gain structures");

  const ReferenceForm form(variable);
  const KernelStruct& eo = error_outputs();
  const KernelStruct* st = error_state_inputs(variable);
  const std::string name = error_kernel_name(variable);
  GeneratedFile f;
  f.path = "generated/" + name + ".hpp";
  f.operations = k.operations;
  f.input_hash = crc32_of(k.structured);
  std::string typed = "const " + of_scalar(instant_inputs()) + "& " + instant_inputs().parameter;
  std::string unpacked = "in";
  if (st) typed += ", const " + of_scalar(*st) + "& " + st->parameter, unpacked += ", " + of_scalar(*st) + "::from(states)";
  std::ostringstream os;
  os << kBanner << "// from the reference form " << form.number() << " of error variable " << to_string(variable)
     << " (symbolic/reference_form.cpp) and the kinematics\n"
     << "// (5.1), (4.1) (symbolic/controlled_body.cpp)"
     << (st ? " and the state rate ds/dt of its laws (symbolic/laws/)" : "") << ",\n"
     << "// input hash crc32:" << f.input_hash << ".\n"
     << "// Error kernel of every law of error variable " << to_string(variable) << " (" << error_variable_text(variable)
     << "):\n"
     << "// the same for all of them, so written once; generated/catalogue.hpp names it for each law.\n"
     << "// Operations: " << k.operations << " (each +, -, *, /, unary minus and function call counts one).\n"
     << "#pragma once\n\n#include \"etalon/generated/law_interface.hpp\"\n\nnamespace etalon::generated {\n\n"
     << "constexpr int " << name << "_operations = " << k.operations << ";\n\n"
     << "// The reference form's variable x and its rate at this instant (" << form.number()
     << "). No gains: x and its rate\n// along the closed loop do not depend on them.\n" << kScalarNote
     << "template <class Scalar>\n"
     << "inline void " << name << "(" << typed << ",\n    " << of_scalar(eo) << "* " << eo.parameter << ") {\n"
     << k.body << "}\n\n"
     << "// The catalogue's uniform signature (gains unused"
     << (st ? "; states packed in their struct's order" : ", states unused, may be null") << ").\n"
     << "template <class Scalar>\n"
     << "inline void " << name << "_packed(const LawInputsT<Scalar>& in, const Scalar* gains,\n"
     << "    const Scalar* states, ErrorOutputsT<Scalar>* out) {\n"
     << "  (void)gains;\n";
  if (!st) os << "  (void)states;\n";
  os << "  " << name << "(" << unpacked << ", out);\n}\n\n"
     << "}  // namespace etalon::generated\n";
  f.text = os.str();
  return f;
}

GeneratedFile generate_interface() {
  auto print_struct = [](std::ostringstream& os, const KernelStruct& s) {
    const std::string t = s.type + "T";
    os << "// " << s.doc << "\ntemplate <class Scalar>\nstruct " << t << " {\n";
    for (const auto& f : s.fields) {
      os << "  Scalar " << f.name;
      if (f.symbols.size() > 1) os << "[" << f.symbols.size() << "]";
      os << ";  // " << f.doc << "\n";
    }
    if (s.parameter != "out" && s.parameter != "in") {
      // Packed form: the members in order, as the catalogue's uniform kernels take them.
      os << "  static constexpr int size = " << s.size() << ";\n"
         << "  static " << t << " from(const Scalar* v) {\n    " << t << " r{};\n";
      int k = 0;
      for (const auto& f : s.fields)
        for (std::size_t i = 0; i < f.symbols.size(); ++i)
          os << "    r." << f.name << (f.symbols.size() > 1 ? "[" + std::to_string(i) + "]" : "")
             << " = v[" << k++ << "];\n";
      os << "    return r;\n  }\n  void to(Scalar* v) const {\n";
      k = 0;
      for (const auto& f : s.fields)
        for (std::size_t i = 0; i < f.symbols.size(); ++i)
          os << "    v[" << k++ << "] = " << f.name
             << (f.symbols.size() > 1 ? "[" + std::to_string(i) + "]" : "") << ";\n";
      os << "  }\n";
    }
    os << "};\nusing " << s.type << " = " << t << "<double>;\n\n";
  };
  std::ostringstream os;
  os << kBanner << "// from symbolic/kernel_interface.cpp and symbolic/law_shape.hpp: the arguments of every\n"
     << "// generated law kernel and the shape of a law, described once there.\n"
     << "#pragma once\n\nnamespace etalon::generated {\n\n";
  os << "// The variable whose closed loop is the law's reference form (sec. 1).\nenum class ErrorVariable {";
  for (std::size_t i = 0; i < std::size(kErrorVariables); ++i)
    os << (i ? ", " : " ") << to_string(kErrorVariables[i]);
  os << " };\n\nenum class GainStructure {";
  for (std::size_t i = 0; i < std::size(kGainStructures); ++i)
    os << (i ? ", " : " ") << to_string(kGainStructures[i]);
  os << " };\n\n";
  print_struct(os, instant_inputs());
  for (GainStructure g : kGainStructures) print_struct(os, gain_inputs(g));
  print_struct(os, *state_inputs(ControllerStates::s_omega0));
  print_struct(os, law_outputs());
  print_struct(os, error_outputs());
  int max_gains = 0;
  for (GainStructure g : kGainStructures) max_gains = std::max(max_gains, gain_inputs(g).size());
  os << "constexpr int max_gains = " << max_gains << ";\n"
     << "constexpr int max_states = " << state_inputs(ControllerStates::s_omega0)->size() << ";\n\n"
     << "// Uniform signatures of the catalogue: gains and states packed in their structs' order\n"
     << "// (states may be null for a law without states), for a kernel's scalar.\n"
     << "template <class Scalar>\n"
     << "using LawKernelT = void (*)(const LawInputsT<Scalar>& in, const Scalar* gains, const Scalar* states,\n"
     << "    LawOutputsT<Scalar>* out);\n"
     << "template <class Scalar>\n"
     << "using ErrorKernelT = void (*)(const LawInputsT<Scalar>& in, const Scalar* gains, const Scalar* states,\n"
     << "    ErrorOutputsT<Scalar>* out);\n"
     << "using LawKernel = LawKernelT<double>;\n"
     << "using ErrorKernel = ErrorKernelT<double>;\n\n"
     << "// A law's two kernels for one scalar, as the catalogue orders them (kernels_for in catalogue.hpp).\n"
     << "template <class Scalar>\n"
     << "struct KernelPair {\n"
     << "  LawKernelT<Scalar> law;\n"
     << "  ErrorKernelT<Scalar> error;\n"
     << "};\n\n"
     << "struct LawEntry {\n"
     << "  const char* id;              // \"law_5_7_5_12\": the equation numbers, the one name of a law\n"
     << "  const char* equations;       // \"(5.7)-(5.12)\"\n"
     << "  const char* title;\n"
     << "  const char* reference_form;  // \"(1.1)\" ... \"(1.4)\", the closed loop proved by `etalon verify`\n"
     << "  ErrorVariable error_variable;\n"
     << "  GainStructure gains;\n"
     << "  int gain_count;              // doubles in the packed gains\n"
     << "  int state_count;             // 2 (s, ω0) or 0\n"
     << "  int error_dimension;         // 4 for (1.3), (1.4); 3 for (1.1), (1.2)\n"
     << "  LawKernel kernel;\n"
     << "  ErrorKernel error_kernel;    // error_<variable>_packed, shared by the laws of the variable\n"
     << "  int operations;\n"
     << "  int error_operations;        // error_<variable>_operations\n"
     << "};\n\n}  // namespace etalon::generated\n";
  GeneratedFile f;
  f.path = "generated/law_interface.hpp";
  f.text = os.str();
  return f;
}

GeneratedFile generate_catalogue(const std::vector<const Law*>& laws,
                                 const std::vector<GeneratedFile>& kernels, const std::string& name) {
  std::ostringstream includes, entries;
  for (const GeneratedFile& k : kernels) includes << "#include \"etalon/" << k.path << "\"\n";
  for (const Law* law : laws) {
    const Law& l = *law;
    const LawShape s = l.shape();
    const KernelStruct* st = state_inputs(s.states());
    const std::string id = l.id();
    const std::string error = error_kernel_name(s.variable);
    entries << "    {\"" << id << "\", \"" << l.equations() << "\",\n     \"" << l.title() << "\",\n     \""
            << l.reference_form().number() << "\", ErrorVariable::" << to_string(s.variable)
            << ", GainStructure::" << to_string(s.gains) << ", " << gain_inputs(s.gains).size() << ", "
            << (st ? st->size() : 0) << ", " << error_dimension(s.variable) << ",\n     &" << id
            << "_packed<double>, &" << error << "_packed<double>, " << id << "_operations, " << error
            << "_operations},\n";
  }
  GeneratedFile f;
  f.path = "generated/" + name + ".hpp";
  std::ostringstream os;
  os << kBanner << "// from the law catalogue (symbolic/laws/): every generated kernel, ordered by equation numbers;\n"
     << "// each law's error kernel is the one of its error variable (error_<variable>.hpp), shared.\n"
     << "#pragma once\n\n#include \"etalon/generated/law_interface.hpp\"\n"
     << includes.str() << "\nnamespace etalon::generated {\n\n"
     << "inline constexpr LawEntry " << name << "[] = {\n"
     << entries.str() << "};\n\n}  // namespace etalon::generated\n";
  f.text = os.str();
  return f;
}

GeneratedFile generate_catalogue_kernels(const std::vector<const Law*>& laws,
                                         const std::vector<GeneratedFile>& kernels, const std::string& name) {
  std::ostringstream includes, pairs;
  for (const GeneratedFile& k : kernels) includes << "#include \"etalon/" << k.path << "\"\n";
  for (const Law* law : laws)
    pairs << "    {&" << law->id() << "_packed<Scalar>, &" << error_kernel_name(law->shape().variable)
          << "_packed<Scalar>},\n";
  GeneratedFile f;
  f.path = "generated/" + name + "_kernels.hpp";
  std::ostringstream os;
  // Its own header, naming no double instance: a translation unit built for one instruction set
  // (runtime/flight/kernel_lanes_*.cpp) instantiates its batch kernels and nothing another shares.
  os << kBanner << "// from the law catalogue (symbolic/laws/): the kernels of " << name
     << ".hpp, in its order, for any scalar:\n"
     << "// with Scalar = double, entry i is " << name << "[i].kernel and .error_kernel; a SIMD batch type\n"
     << "// gives them over lanes of runs.\n"
     << "#pragma once\n\n#include \"etalon/generated/law_interface.hpp\"\n"
     << includes.str() << "\nnamespace etalon::generated {\n\n"
     << "template <class Scalar>\n"
     << "inline constexpr KernelPair<Scalar> " << name << "_kernels[] = {\n"
     << pairs.str() << "};\n\n}  // namespace etalon::generated\n";
  f.text = os.str();
  return f;
}

std::vector<GeneratedFile> generate_files(const std::vector<const Law*>& laws,
                                          const std::string& catalogue_name) {
  std::vector<GeneratedFile> files;
  for (const Law* l : laws) files.push_back(generate_law(*l));
  for (ErrorVariable v : kErrorVariables)
    if (std::any_of(laws.begin(), laws.end(), [v](const Law* l) { return l->shape().variable == v; }))
      files.push_back(generate_error_kernel(v, laws));
  const std::vector<GeneratedFile> kernels = files;
  files.push_back(generate_catalogue(laws, kernels, catalogue_name));
  files.push_back(generate_catalogue_kernels(laws, kernels, catalogue_name));
  return files;
}

std::vector<GeneratedFile> generate_all() {
  std::vector<GeneratedFile> files{generate_interface()};
  for (auto& f : generate_files(law_catalogue(), "catalogue")) files.push_back(std::move(f));
  return files;
}

namespace {
std::string read_file(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  ok = static_cast<bool>(in);
  return s.str();
}
}  // namespace

std::vector<std::string> stale_files(const std::string& root, const std::vector<GeneratedFile>& files) {
  std::vector<std::string> stale;
  for (const auto& f : files) {
    bool ok = false;
    const std::string committed = read_file(root + "/" + f.path, ok);
    if (!ok || committed != f.text) stale.push_back(f.path);
  }
  return stale;
}

std::vector<std::string> stale_files(const std::string& root) { return stale_files(root, generate_all()); }

std::vector<std::string> write_files(const std::string& root, const std::vector<GeneratedFile>& files) {
  std::vector<std::string> written;
  for (const auto& f : files) {
    std::ofstream out(root + "/" + f.path, std::ios::binary);
    if (!(out << f.text)) throw std::runtime_error("cannot write " + root + "/" + f.path);
    written.push_back(f.path);
  }
  return written;
}

std::vector<std::string> write_all(const std::string& root) { return write_files(root, generate_all()); }

}  // namespace etalon::symbolic
