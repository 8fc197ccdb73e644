// The law catalogue: one name per law (its id, from its equation numbers), numeric order, the file
// named by the id, and a shape every stage understands.
#define BOOST_TEST_MODULE symbolic_catalogue
#include <boost/test/unit_test.hpp>

#include "symbolic/law.hpp"

#include <filesystem>

using namespace etalon::symbolic;

BOOST_AUTO_TEST_CASE(ids_come_from_equation_numbers) {
  BOOST_TEST(law_id("(5.7)-(5.12)") == "law_5_7_5_12");
  BOOST_TEST(law_id("(2.1)+(2.5)") == "law_2_1_2_5");
  BOOST_TEST(law_id("(2.11), (2.12)") == "law_2_11_2_12");
  BOOST_TEST((equation_numbers("(5.13)-(5.14)") == std::vector<int>{5, 13, 5, 14}));
  BOOST_CHECK_THROW(law_id("(probe)"), std::logic_error);
}

BOOST_AUTO_TEST_CASE(laws_are_ordered_by_their_numbers_taken_as_numbers) {
  // Read as strings, "law_5_13_5_14" would sort before "law_5_1_5_6"; as numbers it follows
  // "law_5_7_5_12".
  BOOST_TEST((equation_numbers("(5.7)-(5.12)") < equation_numbers("(5.13)-(5.14)")));
  const auto laws = law_catalogue();
  BOOST_TEST_REQUIRE(!laws.empty());
  for (std::size_t i = 1; i < laws.size(); ++i)
    BOOST_TEST((equation_numbers(laws[i - 1]->equations()) < equation_numbers(laws[i]->equations())));
}

BOOST_AUTO_TEST_CASE(every_law_is_the_file_named_by_its_id) {
  for (const Law* l : law_catalogue()) {
    BOOST_TEST_CONTEXT(l->id()) {
      const std::filesystem::path file = law_source_file(*l);
      BOOST_TEST(file.stem().string() == l->id());
      BOOST_TEST(file.parent_path().filename().string() == "laws");
      BOOST_TEST(&find_law(l->id()) == l);
      BOOST_TEST(&find_law(l->equations()) == l);
    }
  }
  BOOST_CHECK_THROW(find_law("(9.9)"), std::invalid_argument);
}
