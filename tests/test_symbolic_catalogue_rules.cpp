// A law whose file is not named by its id is refused by the catalogue, naming both: a copied law
// file whose equation numbers were not changed cannot pass silently as a second law.
#define BOOST_TEST_MODULE symbolic_catalogue_rules
#include <boost/test/unit_test.hpp>

#include "symbolic/law.hpp"

namespace etalon::symbolic {
namespace {
class Misnamed final : public Law {
 public:
  std::string equations() const override { return "(9.1)-(9.2)"; }
  std::string title() const override { return "registered from the wrong file"; }
  LawShape shape() const override { return {ErrorVariable::N_star, GainStructure::scalar}; }
  LawOutputs build(const ControlledBody&, Program&) const override { return {}; }
};
ETALON_REGISTER_LAW(Misnamed);
}  // namespace
}  // namespace etalon::symbolic

BOOST_AUTO_TEST_CASE(a_law_in_a_misnamed_file_is_refused) {
  try {
    etalon::symbolic::law_catalogue();
    BOOST_FAIL("law_catalogue accepted law_9_1_9_2 from test_symbolic_catalogue_rules.cpp");
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("law_9_1_9_2") != std::string::npos);
    BOOST_TEST(what.find("test_symbolic_catalogue_rules.cpp") != std::string::npos);
  }
}
