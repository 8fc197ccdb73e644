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
    // Count the operators in the emitted function body independently of the printer.
    const std::string body = a.text.substr(a.text.find("aux_rate[2]) {"));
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
    BOOST_TEST(a.text.find("#include") == std::string::npos);   // no headers needed at all
    BOOST_TEST_MESSAGE(l->id() << ": " << a.operations << " operations");
  }
}

BOOST_AUTO_TEST_CASE(stale_files_are_named) {
  const auto dir = std::filesystem::temp_directory_path() / "etalon_codegen_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "generated");
  const auto written = write_all(dir.string());
  BOOST_TEST(written.size() == law_catalogue().size());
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
