// The code generator: operation counting, stable output, staleness detection.
#define BOOST_TEST_MODULE symbolic_codegen
#include <boost/test/unit_test.hpp>

#include "symbolic/codegen.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace etalon::symbolic;

namespace {
// The operators of the kernel body that starts at `signature_end` in `text`, counted independently
// of the printer.
int count_operations(const std::string& text, const std::string& signature_end) {
  const auto from = text.find(signature_end);
  BOOST_TEST_REQUIRE(from != std::string::npos);
  const std::string body = text.substr(from, text.find("\n}\n", from) - from);
  int ops = 0;
  std::istringstream lines(body);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find(" = ");
    if (line.find("//") != std::string::npos || eq == std::string::npos) continue;
    const std::string rhs = line.substr(eq + 3);
    for (std::size_t i = 0; i < rhs.size(); ++i) {
      const char c = rhs[i];
      if (c == '*' || c == '/' || c == '+') ++ops;
      if (c == '-') ++ops;   // binary or unary: each counts one
      if (c == '(' && i > 0 && std::isalpha(static_cast<unsigned char>(rhs[i - 1]))) ++ops;   // call
    }
    // "1e-05"-style exponents would be miscounted; the generator prints none.
    BOOST_TEST(!std::regex_search(rhs, std::regex("[0-9]e[-+]")));
  }
  return ops;
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The error variables of the catalogue's laws, each once, in declaration order.
std::vector<ErrorVariable> catalogue_variables() {
  std::vector<ErrorVariable> vs;
  for (ErrorVariable v : kErrorVariables)
    for (const Law* l : law_catalogue())
      if (l->shape().variable == v) {
        vs.push_back(v);
        break;
      }
  return vs;
}
}  // namespace

BOOST_AUTO_TEST_CASE(generation_is_deterministic_and_counts_what_it_prints) {
  for (const Law* l : law_catalogue()) {
    const GeneratedFile a = generate_law(*l), b = generate_law(*l);
    BOOST_TEST(a.text == b.text);
    BOOST_TEST(a.input_hash == b.input_hash);
    BOOST_TEST(count_operations(a.text, "LawOutputsT<Scalar>* out) {") == a.operations);
    BOOST_TEST(a.text.find("DO NOT EDIT") != std::string::npos);
    // The only headers: the generated argument structs and the law's shared error kernel
    // (standard headers only, none at all here); the law file has no error kernel of its own.
    const std::string error = error_kernel_name(l->shape().variable);
    BOOST_TEST(count_of(a.text, "#include") == 2);
    BOOST_TEST(a.text.find("#include \"etalon/generated/law_interface.hpp\"") != std::string::npos);
    BOOST_TEST(a.text.find("#include \"etalon/generated/" + error + ".hpp\"") != std::string::npos);
    BOOST_TEST(a.text.find("ErrorOutputs") == std::string::npos);
    BOOST_TEST_MESSAGE(l->id() << ": " << a.operations << " operations");
  }
}

BOOST_AUTO_TEST_CASE(one_error_kernel_per_error_variable) {
  const std::vector<GeneratedFile> all = generate_all();
  const GeneratedFile& catalogue = all[all.size() - 2];
  BOOST_TEST_REQUIRE(catalogue.path == "generated/catalogue.hpp");
  // The kernels for any scalar: the same laws in the same order, each with its variable's error
  // kernel, and no double instance named (a SIMD unit including it instantiates only its own).
  const GeneratedFile& kernels = all.back();
  BOOST_TEST_REQUIRE(kernels.path == "generated/catalogue_kernels.hpp");
  BOOST_TEST(kernels.text.find("<double>") == std::string::npos);
  std::size_t at = 0;
  for (const Law* l : law_catalogue()) {
    const std::string row = "{&" + l->id() + "_packed<Scalar>, &" + error_kernel_name(l->shape().variable) + "_packed<Scalar>}";
    const auto found = kernels.text.find(row, at);
    BOOST_TEST(found != std::string::npos, row);
    if (found != std::string::npos) at = found;
  }
  for (ErrorVariable v : catalogue_variables()) {
    const GeneratedFile a = generate_error_kernel(v, law_catalogue()),
                        b = generate_error_kernel(v, law_catalogue());
    const std::string name = error_kernel_name(v);
    BOOST_TEST(a.path == "generated/" + name + ".hpp");
    BOOST_TEST(a.text == b.text);
    BOOST_TEST(a.input_hash == b.input_hash);
    BOOST_TEST(a.text.find("DO NOT EDIT") != std::string::npos);
    BOOST_TEST(a.text.find("input hash crc32:" + a.input_hash) != std::string::npos);
    BOOST_TEST(count_operations(a.text, "ErrorOutputsT<Scalar>* out) {") == a.operations);
    BOOST_TEST(a.text.find("constexpr int " + name + "_operations = " + std::to_string(a.operations) + ";") !=
               std::string::npos);
    BOOST_TEST(count_of(a.text, "#include") == 1);
    BOOST_TEST(a.text.find("#include \"etalon/generated/law_interface.hpp\"") != std::string::npos);
    BOOST_TEST(a.text.find("gains.") == std::string::npos);   // shared by every gain structure
    // Written once by `etalon generate`, included by the catalogue, named by every law of v.
    BOOST_TEST(std::count_if(all.begin(), all.end(), [&](const GeneratedFile& f) { return f.text == a.text; }) == 1);
    BOOST_TEST(catalogue.text.find("#include \"etalon/" + a.path + "\"") != std::string::npos);
    for (const Law* l : law_catalogue()) {
      if (l->shape().variable != v) continue;
      const auto entry = catalogue.text.find("{\"" + l->id() + "\"");
      BOOST_TEST_REQUIRE(entry != std::string::npos);
      const std::string row = catalogue.text.substr(entry, catalogue.text.find("},\n", entry) - entry);
      BOOST_TEST(row.find("&" + name + "_packed<double>, " + l->id() + "_operations, " + name + "_operations") !=
                 std::string::npos, row);
    }
    BOOST_TEST_MESSAGE(name << ": " << a.operations << " operations");
  }
  BOOST_TEST(count_of(catalogue.text, "_error_packed") == 0);   // no per-law copies left
}

BOOST_AUTO_TEST_CASE(stale_files_are_named) {
  const auto dir = std::filesystem::temp_directory_path() / "etalon_codegen_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "generated");
  const auto written = write_all(dir.string());
  // The interface, a file per law, a file per error variable, the catalogue and its kernels.
  BOOST_TEST(written.size() == law_catalogue().size() + catalogue_variables().size() + 3);
  BOOST_TEST(stale_files(dir.string()).empty());
  {
    std::ofstream f(dir / written.front(), std::ios::app);
    f << "// hand edit\n";
  }
  std::filesystem::remove(dir / written.back());
  const std::string error = "generated/" + error_kernel_name(catalogue_variables().front()) + ".hpp";
  BOOST_TEST_REQUIRE((std::find(written.begin(), written.end(), error) != written.end()));
  {
    std::ofstream f(dir / error, std::ios::app);
    f << "// hand edit\n";
  }
  const std::string other_error = "generated/" + error_kernel_name(catalogue_variables().back()) + ".hpp";
  BOOST_TEST_REQUIRE(other_error != error);
  std::filesystem::remove(dir / other_error);
  const auto stale = stale_files(dir.string());
  BOOST_TEST(stale.size() == 4u);
  for (const std::string& f : {written.front(), written.back(), error, other_error})
    BOOST_TEST((std::find(stale.begin(), stale.end(), f) != stale.end()), f);
  std::filesystem::remove_all(dir);
}

namespace {
// A probe law (not registered) whose steps repeat one subexpression six times.
class RepeatedSum final : public Law {
 public:
  std::string equations() const override { return "(0.1)"; }
  std::string title() const override { return "common-subexpression probe"; }
  LawShape shape() const override { return {ErrorVariable::N_star, GainStructure::scalar}; }
  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const GiNaC::ex sum = b.omega_x[0] + b.omega_x[1];
    Vec3 e, u;
    for (int i = 0; i < 3; ++i) e[i] = sum * b.p0 + b.M[i], u[i] = sum * b.q0 - b.M[i];
    const Vec3 eps = prog.define("eps_x", "(probe)", e);
    const Vec3 torque = prog.define("torque", "(probe)", u);
    return {Quat{}, Vec3{}, eps, eps, torque,
            {prog.define("s_dot", "(probe)", GiNaC::ex(0)), prog.define("omega0_dot", "(probe)", GiNaC::ex(0))}};
  }
};
}  // namespace

BOOST_AUTO_TEST_CASE(repeated_subexpressions_are_hoisted) {
  const GeneratedFile f = generate_law(RepeatedSum{});
  // The sum and both products by it are hoisted: 1 + 2, then one sum per component: 6.
  // (Without temporaries: 6 * 3 = 18.)
  BOOST_TEST(f.text.find("const Scalar cse0 = in.omega_x[0] + in.omega_x[1];") != std::string::npos);
  BOOST_TEST(f.text.find("const Scalar cse1 = cse0*gains.p0;") != std::string::npos);
  BOOST_TEST(f.text.find("const Scalar cse2 = cse0*gains.q0;") != std::string::npos);
  BOOST_TEST(f.text.find("cse3") == std::string::npos);
  BOOST_TEST(f.operations == 9);
}

BOOST_AUTO_TEST_CASE(laws_of_one_variable_with_different_error_kernels_are_refused) {
  // The probe's ds/dt = 0 is not the regular laws' -omega0 s / 2: N* = nu*/s moves
  // differently, so one shared kernel cannot serve both.
  const RepeatedSum probe;
  std::vector<const Law*> laws{&probe};
  for (const Law* l : law_catalogue())
    if (l->shape().variable == probe.shape().variable) laws.push_back(l);
  BOOST_TEST_REQUIRE(laws.size() > 1u);
  BOOST_CHECK_THROW(generate_error_kernel(ErrorVariable::N_star, laws), std::logic_error);
  BOOST_CHECK_NO_THROW(generate_error_kernel(ErrorVariable::N_star, {&probe}));
  BOOST_CHECK_THROW(generate_error_kernel(ErrorVariable::N_star, {}), std::logic_error);
}
