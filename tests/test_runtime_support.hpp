#pragma once
// Shared helpers of the runtime test suites.
#include "runtime/flight/algorithm.hpp"
#include "runtime/flight/scalar_gains.hpp"

#include <boost/test/unit_test.hpp>

#include <ostream>
#include <stdexcept>
#include <string>

namespace etalon {
// Boost.Test prints enums through these (found by ADL).
inline std::ostream& boost_test_print_type(std::ostream& os, Regime r) { return os << to_string(r); }
inline std::ostream& boost_test_print_type(std::ostream& os, Algorithm a) { return os << equations(a); }
}  // namespace etalon

namespace etalon::test {

// f() must throw E whose message contains every fragment (the bad value's name and its value).
template <class E = std::invalid_argument, class F>
void require_throw_naming(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
  } catch (const E& e) {
    const std::string what = e.what();
    for (const std::string& fragment : fragments)
      BOOST_TEST(what.find(fragment) != std::string::npos,
                 "message \"" << what << "\" should contain \"" << fragment << "\"");
    return;
  }
  BOOST_ERROR("expected an exception naming \"" << *fragments.begin() << "\"");
}

}  // namespace etalon::test
