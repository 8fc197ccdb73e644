// The code generator: operation counting, stable output, staleness detection.
#define BOOST_TEST_MODULE symbolic_codegen
#include <boost/test/unit_test.hpp>

#include "symbolic/codegen.hpp"

#include <filesystem>
#include <fstream>
#include <regex>

using namespace etalon::symbolic;

BOOST_AUTO_TEST_CASE(generation_is_deterministic_and_counts_what_it_prints) {
  for (const Law* l : law_catalogue()) {
    const GeneratedFile a = generate_law(*l), b = generate_law(*l);
    BOOST_TEST(a.text == b.text);
    BOOST_TEST(a.input_hash == b.input_hash);
    // Count the operators in the emitted law kernel's body independently of the printer.
    const auto from = a.text.find("LawOutputs* out) {");
    BOOST_TEST_REQUIRE(from != std::string::npos);
    const std::string body = a.text.substr(from, a.text.find("\n}\n", from) - from);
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
    BOOST_TEST(ops == a.operations);
    BOOST_TEST(a.text.find("DO NOT EDIT") != std::string::npos);
    // The only header: the generated argument structs (standard headers only, none at all here).
    BOOST_TEST(a.text.find("#include") == a.text.rfind("#include"));
    BOOST_TEST(a.text.find("#include \"etalon/generated/law_interface.hpp\"") != std::string::npos);
    BOOST_TEST_MESSAGE(l->id() << ": " << a.operations << " operations");
  }
}

BOOST_AUTO_TEST_CASE(stale_files_are_named) {
  const auto dir = std::filesystem::temp_directory_path() / "etalon_codegen_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "generated");
  const auto written = write_all(dir.string());
  BOOST_TEST(written.size() == law_catalogue().size() + 2);   // and the interface and catalogue
  BOOST_TEST(stale_files(dir.string()).empty());
  {
    std::ofstream f(dir / written.front(), std::ios::app);
    f << "// hand edit\n";
  }
  std::filesystem::remove(dir / written.back());
  const auto stale = stale_files(dir.string());
  BOOST_TEST(stale.size() == 2u);
  BOOST_TEST((std::find(stale.begin(), stale.end(), written.front()) != stale.end()));
  BOOST_TEST((std::find(stale.begin(), stale.end(), written.back()) != stale.end()));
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
  BOOST_TEST(f.text.find("const double cse0 = in.omega_x[0] + in.omega_x[1];") != std::string::npos);
  BOOST_TEST(f.text.find("const double cse1 = cse0*gains.p0;") != std::string::npos);
  BOOST_TEST(f.text.find("const double cse2 = cse0*gains.q0;") != std::string::npos);
  BOOST_TEST(f.text.find("cse3") == std::string::npos);
  BOOST_TEST(f.operations == 9);
}
