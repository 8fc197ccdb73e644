#pragma once
// Shared helpers of the runtime test suites.
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"

#include <boost/test/unit_test.hpp>

#include <Eigen/Core>

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace etalon {
// Boost.Test prints these through the following (found by ADL).
inline std::ostream& boost_test_print_type(std::ostream& os, Regime r) { return os << to_string(r); }
inline std::ostream& boost_test_print_type(std::ostream& os, const Law& law) {
  return os << law.id() << " " << law.equations();
}
}  // namespace etalon

namespace etalon::generated {
inline std::ostream& boost_test_print_type(std::ostream& os, GainStructure g) { return os << to_string(g); }
inline std::ostream& boost_test_print_type(std::ostream& os, ErrorVariable v) {
  switch (v) {
    case ErrorVariable::nu_v: return os << "nu_v";
    case ErrorVariable::theta_xi: return os << "theta_xi";
    case ErrorVariable::nu_star_v: return os << "nu*_v";
    case ErrorVariable::theta_x: return os << "theta_x";
    case ErrorVariable::N: return os << "N";
    case ErrorVariable::N_star: return os << "N*";
  }
  return os << "error variable " << static_cast<int>(v);
}
}  // namespace etalon::generated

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

// "law_5_1_5_6 (5.1)-(5.6)", for messages.
inline std::string label(const Law& law) { return std::string(law.id()) + " " + law.equations(); }

// Every law of the catalogue with the property `keep` tests; the calling test fails if there is
// none, so a suite can never pass by checking nothing. Laws are never named or counted here.
template <class Keep>
std::vector<Law> laws_with(Keep keep, const std::string& property) {
  std::vector<Law> out;
  for (const Law& law : Law::catalogue())
    if (keep(law)) out.push_back(law);
  BOOST_TEST(!out.empty(), "the law catalogue has no law " << property);
  return out;
}

// Every law of the catalogue (non-empty, else the calling test fails).
inline std::vector<Law> every_law() {
  return laws_with([](const Law&) { return true; }, "at all");
}

// A regular law: its reference form's variable is N (1.3) or N* (1.4), so μ = N − 1 or N* − 1.
inline bool has_regular_error(const Law& law) {
  return law.error_variable() == ErrorVariable::N || law.error_variable() == ErrorVariable::N_star;
}

// Gains of the law's structure equivalent to the scalar gains g: p0, q0 themselves; P0 = p0 E,
// Q0 = q0 E; p = p0, q = q0. With any of them every component of the law's variable obeys
// x'' + p0 x' + q0 x = 0, so ScalarTransient(g, ...) is the exact transient of every law.
inline LawGains gains_for(const Law& law, const ScalarGains& g) {
  switch (law.gain_structure()) {
    case GainStructure::scalar: return g;
    case GainStructure::matrix:
      return LawGains::matrix(Eigen::Vector3d::Constant(g.p0()), Eigen::Vector3d::Zero(),
                              Eigen::Vector3d::Constant(g.q0()), Eigen::Vector3d::Zero());
    case GainStructure::quaternion:
      return LawGains::quaternion(Eigen::Vector4d(g.p0(), 0, 0, 0), Eigen::Vector4d(g.q0(), 0, 0, 0));
  }
  throw std::logic_error("unknown gain structure");
}

}  // namespace etalon::test
