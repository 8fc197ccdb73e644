// The benchmarks' unsimplified twin of every generated kernel: each law's outputs (ε_X, U_X, the
// state rates) with every step of its program substituted into them, printed by GiNaC's own C
// printer (print_csrc_double) without the generator's dead-step removal, common-subexpression
// hoisting or power expansion. Operations are counted on the printed text by the generator's rule
// (each +, -, *, /, unary minus and function call counts one).
//   naive_generate DIR ID...   (run at build time by bench/CMakeLists.txt with the ids of the
//                               kernels in generated/: DIR/naive_kernels.hpp with the table, one
//                               DIR/naive_<id>.cpp per law; an id no law has is an error)
#include "symbolic/codegen.hpp"
#include "symbolic/controlled_body.hpp"
#include "symbolic/kernel_interface.hpp"
#include "symbolic/law.hpp"

#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
using namespace etalon::symbolic;

// Operations in C text: literals first become one token (their exponent signs are no operators),
// then every +, -, *, / and every call `name(` counts one.
int count_operations(std::string c) {
  c = std::regex_replace(c, std::regex(R"([0-9]+\.[0-9]*(e[-+]?[0-9]+)?)"), "N");
  int n = 0;
  for (char ch : c) n += ch == '+' || ch == '-' || ch == '*' || ch == '/';
  const std::regex call(R"([A-Za-z_][A-Za-z_0-9:]*\s*\()");
  n += static_cast<int>(std::distance(std::sregex_iterator(c.begin(), c.end(), call), std::sregex_iterator()));
  return n;
}

std::string c_of(const GiNaC::ex& e) {
  std::ostringstream s;
  s << GiNaC::csrc_double << e;
  return s.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!(f << text)) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: naive_generate DIR ID...   (writes DIR/naive_kernels.hpp, DIR/naive_<ID>.cpp)\n";
    return 2;
  }
  const std::string dir = argv[1];
  // The laws of generated/ (what the benchmarks time), not every law registered now: a law file
  // added before `etalon generate` has no kernel to compare with yet.
  std::vector<const Law*> laws;
  try {
    for (int i = 2; i < argc; ++i) laws.push_back(&find_law(argv[i]));
  } catch (const std::invalid_argument& e) {
    std::cerr << "naive_generate: " << e.what() << "\n";
    return 2;
  }
  const char* banner =
      "// Written at build time by bench/naive_generate.cpp: GiNaC's C output of each law's\n"
      "// flattened outputs, no simplification. Benchmarks only; never flight code.\n";
  std::ostringstream h, table;
  h << banner << "#pragma once\n\n#include \"etalon/generated/law_interface.hpp\"\n\n"
    << "namespace etalon::bench::naive {\n\n";
  for (const Law* law : laws) {
    const LawShape shape = law->shape();
    ControlledBody body(shape);
    Program program;
    const LawOutputs out = law->build(body, program);
    GiNaC::exmap named;   // input symbol -> a symbol printed as its C name ("in.lambda[0]")
    for (const auto& in : body.inputs()) named[in.symbol] = GiNaC::symbol(in.c_name);
    std::vector<std::pair<std::string, GiNaC::ex>> outs;
    for (int i = 0; i < 3; ++i) outs.emplace_back("out->eps_x[" + std::to_string(i) + "]", out.eps_x[i]);
    for (int i = 0; i < 3; ++i) outs.emplace_back("out->torque[" + std::to_string(i) + "]", out.torque[i]);
    for (std::size_t i = 0; i < out.state_rates.size(); ++i)
      outs.emplace_back("out->state_rate[" + std::to_string(i) + "]", out.state_rates[i]);
    int operations = 0;
    const std::string id = law->id();
    // One translation unit per law: the largest take most of the compile time and memory.
    std::ostringstream c;
    c << banner << "#include \"bench_naive/naive_kernels.hpp\"\n\n#include <cmath>\n\n"
      << "namespace etalon::bench::naive {\nusing namespace etalon::generated;\n\n"
      << "// " << law->equations() << ": " << law->title() << "\n"
      << "void " << id << "(const LawInputs& in, const double* gains_packed, "
      << "const double* states_packed, LawOutputs* out) {\n"
      << "  const " << gain_inputs(shape.gains).type << " gains = " << gain_inputs(shape.gains).type
      << "::from(gains_packed);\n  (void)gains;\n";
    if (const KernelStruct* st = state_inputs(shape.states()))
      c << "  const " << st->type << " states = " << st->type << "::from(states_packed);\n";
    else
      c << "  (void)states_packed;\n";
    for (const auto& [lhs, value] : outs) {
      const std::string rhs = c_of(program.flatten(value).subs(named));
      operations += count_operations(rhs);
      c << "  " << lhs << " = " << rhs << ";\n";
    }
    c << "}\n\n}  // namespace etalon::bench::naive\n";
    write(dir + "/naive_" + id + ".cpp", c.str());
    h << "// " << law->equations() << ", " << operations << " operations\n"
      << "void " << id << "(const generated::LawInputs& in, const double* gains, const double* states,\n"
      << "    generated::LawOutputs* out);\n";
    table << "    {\"" << id << "\", &" << id << ", " << operations << "},\n";
  }
  h << "\nstruct NaiveKernel {\n  const char* id;\n  generated::LawKernel kernel;\n  int operations;\n};\n\n"
    << "inline constexpr NaiveKernel kernels[] = {\n" << table.str() << "};\n\n"
    << "}  // namespace etalon::bench::naive\n";
  write(dir + "/naive_kernels.hpp", h.str());
  return 0;
}
