#include "symbolic/codegen.hpp"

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

  std::string atom(const ex& e) {
    if (is_a<GiNaC::symbol>(e)) {
      const auto it = names_.find(ex_to<GiNaC::symbol>(e).get_name());
      if (it == names_.end()) throw std::logic_error("codegen: unknown symbol " + ex_to<GiNaC::symbol>(e).get_name());
      return it->second;
    }
    if (is_a<GiNaC::numeric>(e)) return number(ex_to<GiNaC::numeric>(e));
    return "(" + print(e) + ")";
  }

  // b^n for integer n ≥ 1, as a product.
  std::string power(const ex& base, int n) {
    const std::string b = atom(base);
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
        (n > 0 ? num : den).push_back(power(f.op(0), std::abs(n)));
      } else if (is_a<GiNaC::power>(f)) {
        throw std::logic_error("codegen: non-integer power");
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

  std::string print_add(const ex& e) {
    std::vector<std::string> pos, neg;
    for (const auto& t : e) {
      bool negative = false;
      const std::string s = print_term(t, negative);
      (negative ? neg : pos).push_back(s);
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

// Subexpressions worth a temporary: sums, products and powers other than a bare negation.
void count_subexpressions(const ex& e, std::map<ex, int, GiNaC::ex_is_less>& counts) {
  if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e)) return;
  const bool negation = is_a<GiNaC::mul>(e) && e.nops() == 2 && e.op(1).is_equal(-1);
  if (!negation) ++counts[e];
  for (const auto& c : e) count_subexpressions(c, counts);
}

// Hoists subexpressions that occur more than once (within or across steps) into temporaries.
std::vector<Assignment> eliminate_common_subexpressions(std::vector<Assignment> code,
                                                        std::map<std::string, std::string>& names,
                                                        Printer& canon) {
  for (int k = 0;; ++k) {
    std::map<ex, int, GiNaC::ex_is_less> counts;
    for (const auto& a : code) count_subexpressions(a.rhs, counts);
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
    std::vector<Assignment> next;
    bool placed = false;
    for (auto& a : code) {
      const ex replaced = a.rhs.subs(best == t, GiNaC::subs_options::no_pattern);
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

}  // namespace

GeneratedFile generate_law(const Law& law) {
  ControlledBody b;
  Program prog;
  const LawOutputs out = law.build(b, prog);

  std::map<std::string, std::string> names;
  for (const auto& in : b.inputs()) names[in.symbol.get_name()] = in.c_name;
  for (const auto& s : prog.steps())
    for (const auto& l : s.lhs) names[l.get_name()] = l.get_name();

  // Live steps: those the outputs reach.
  std::set<std::string> live;
  std::vector<ex> work{out.torque[0], out.torque[1], out.torque[2], out.eps_x[0],
                       out.eps_x[1], out.eps_x[2], out.s_dot, out.omega0_dot};
  const auto& steps = prog.steps();
  for (auto it = steps.rbegin(); it != steps.rend(); ++it)
    for (std::size_t i = 0; i < it->lhs.size(); ++i) {
      bool needed = false;
      for (const auto& w : work) needed = needed || w.has(it->lhs[i]);
      if (needed) work.push_back(it->rhs[i]), live.insert(it->lhs[i].get_name());
    }
  std::vector<Assignment> code;
  std::ostringstream structured;   // the hashed input: every live step in canonical text
  Printer canon(names);
  for (const auto& s : steps)
    for (std::size_t i = 0; i < s.lhs.size(); ++i)
      if (live.count(s.lhs[i].get_name())) {
        code.push_back({s.lhs[i], s.rhs[i], s.equation + " " + s.name});
        structured << s.equation << ' ' << s.lhs[i].get_name() << " = " << canon.print(s.rhs[i])
                   << '\n';
      }
  code = eliminate_common_subexpressions(std::move(code), names, canon);
  // Temporaries are numbered in the order they are read, not found.
  int next_temp = 0;
  for (const auto& a : code)
    if (a.lhs.get_name().rfind("_cse", 0) == 0) names[a.lhs.get_name()] = "cse" + std::to_string(next_temp++);

  Printer printer(names);
  std::ostringstream body;
  std::string last_comment;
  for (const auto& a : code) {
    if (a.comment != last_comment) body << "  // " << a.comment << '\n', last_comment = a.comment;
    body << "  const double " << names.at(a.lhs.get_name()) << " = " << printer.print(a.rhs) << ";\n";
  }
  body << "  // outputs\n";
  auto put = [&](const std::string& dst, const ex& sym) {
    body << "  " << dst << " = " << printer.print(sym) << ";\n";
  };
  for (int i = 0; i < 3; ++i) put("eps_x[" + std::to_string(i) + "]", out.eps_x[i]);
  for (int i = 0; i < 3; ++i) put("torque[" + std::to_string(i) + "]", out.torque[i]);
  put("aux_rate[0]", out.s_dot);
  put("aux_rate[1]", out.omega0_dot);

  boost::crc_32_type crc;
  const std::string input = structured.str();
  crc.process_bytes(input.data(), input.size());

  GeneratedFile f;
  f.path = "generated/" + law.id() + ".hpp";
  f.operations = printer.operations;
  f.input_hash = hex32(crc.checksum());
  std::ostringstream os;
  os << "// DO NOT EDIT: generated by `etalon generate` (symbolic/codegen.cpp)\n"
     << "// from symbolic/laws/" << law.id() << ".cpp, input hash crc32:" << f.input_hash << ".\n"
     << "// Law " << law.equations() << ": " << law.title() << ".\n"
     << "// Closed loop proved to be reference form " << law.reference_form().number()
     << " by `etalon verify`.\n"
     << "// Operations: " << f.operations
     << " (each +, -, *, /, unary minus and function call counts one).\n"
     << "#pragma once\n\nnamespace etalon::generated {\n\n"
     << "constexpr int " << law.id() << "_operations = " << f.operations << ";\n\n"
     << "// See generated/README.md for the arguments. No allocation, no branches.\n"
     << "inline void " << law.id() << "(const double lambda[4], const double omega_x[3],\n"
     << "    const double lambda_p[4], const double omega_z[3], const double eps_z[3],\n"
     << "    double s, double omega0, double p0, double q0, const double J[6], const double M[3],\n"
     << "    double eps_x[3], double torque[3], double aux_rate[2]) {\n"
     << body.str() << "}\n\n}  // namespace etalon::generated\n";
  f.text = os.str();
  return f;
}

GeneratedFile generate_catalogue(const std::vector<GeneratedFile>& kernels) {
  std::ostringstream includes, entries;
  const auto laws = law_catalogue();
  for (std::size_t i = 0; i < laws.size(); ++i) {
    const Law& l = *laws[i];
    includes << "#include \"" << kernels[i].path << "\"\n";
    entries << "    {\"" << l.id() << "\", \"" << l.equations() << "\", \""
            << l.reference_form().number() << "\", &" << l.id() << ", " << l.id()
            << "_operations},\n";
  }
  GeneratedFile f;
  f.path = "generated/catalogue.hpp";
  std::ostringstream os;
  os << "// DO NOT EDIT: generated by `etalon generate` (symbolic/codegen.cpp)\n"
     << "// from the law catalogue of symbolic/laws/: every generated kernel, by equation numbers.\n"
     << "#pragma once\n\n"
     << includes.str() << "\nnamespace etalon::generated {\n\n"
     << "using LawKernel = void (*)(const double lambda[4], const double omega_x[3],\n"
     << "    const double lambda_p[4], const double omega_z[3], const double eps_z[3],\n"
     << "    double s, double omega0, double p0, double q0, const double J[6], const double M[3],\n"
     << "    double eps_x[3], double torque[3], double aux_rate[2]);\n\n"
     << "struct LawEntry {\n"
     << "  const char* id;              // e.g. \"law_5_7_5_12\"\n"
     << "  const char* equations;       // e.g. \"(5.7)-(5.12)\"\n"
     << "  const char* reference_form;  // the closed loop proved by `etalon verify`\n"
     << "  LawKernel kernel;\n"
     << "  int operations;\n"
     << "};\n\n"
     << "inline constexpr LawEntry catalogue[] = {\n"
     << entries.str() << "};\n\n}  // namespace etalon::generated\n";
  f.text = os.str();
  return f;
}

std::vector<GeneratedFile> generate_all() {
  std::vector<GeneratedFile> files;
  for (const Law* l : law_catalogue()) files.push_back(generate_law(*l));
  files.push_back(generate_catalogue(files));
  return files;
}

std::vector<std::string> stale_files(const std::string& root) {
  std::vector<std::string> stale;
  for (const auto& f : generate_all()) {
    std::ifstream in(root + "/" + f.path, std::ios::binary);
    std::stringstream committed;
    committed << in.rdbuf();
    if (!in || committed.str() != f.text) stale.push_back(f.path);
  }
  return stale;
}

std::vector<std::string> write_all(const std::string& root) {
  std::vector<std::string> written;
  for (const auto& f : generate_all()) {
    std::ofstream out(root + "/" + f.path, std::ios::binary);
    if (!(out << f.text)) throw std::runtime_error("cannot write " + root + "/" + f.path);
    written.push_back(f.path);
  }
  return written;
}

}  // namespace etalon::symbolic
