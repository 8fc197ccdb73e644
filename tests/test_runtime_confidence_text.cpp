#define BOOST_TEST_MODULE runtime_confidence_text
// The confidence statements as printed (runtime/campaign/campaign_summary.hpp): directed_decimal
// rounds a lower bound down and an upper bound up at the digits shown, checked here against the
// exact Clopper–Pearson bounds (50-digit arithmetic, from the binomial tail's definition, not from
// the library's inversion) for zero failures over n = 1 … 10⁹, for several failure counts, for the
// statements the test suite's campaigns print; --plan plans the fewest runs (exactly, for p up to
// the double below 1) and never states 100 % for p < 1.
#include "etalon/runtime/campaign/campaign_summary.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

using namespace etalon;
using Real = boost::multiprecision::cpp_bin_float_50;

namespace {

// P(at most f failures in n runs | success probability p) = Σ_{j ≤ f} C(n, j) (1 − p)^j p^(n − j):
// the Clopper–Pearson lower bound p_L at confidence C is where it equals 1 − C, and it increases
// with p, so a printed P is a lower bound exactly when tail(P) ≤ 1 − C.
Real tail(std::uint64_t n, std::uint64_t f, const Real& p) {
  Real sum = 0, binomial = 1;
  for (std::uint64_t j = 0; j <= f; ++j) {
    if (j > 0) binomial = binomial * Real(n - j + 1) / Real(j);
    sum += binomial * pow(1 - p, static_cast<int>(j)) * pow(p, Real(n - j));
  }
  return sum;
}

// The printed percentage as an exact fraction, and the unit of its last shown digit (6
// significant digits).
Real fraction_of(const std::string& percent) { return Real(percent) / 100; }
Real last_digit_unit(const std::string& percent) {
  const Real v(percent);
  return pow(Real(10), static_cast<int>(floor(log10(v))) - 5) / 100;
}

// The statement's bound for (n runs, f failures, confidence c): the printed P is at most the exact
// bound, and P plus one unit of its last digit is above it (rounded down, not merely lowered).
void check_lower_bound(std::uint64_t n, std::uint64_t f, double c) {
  BOOST_TEST_CONTEXT("n " << n << ", failures " << f << ", confidence " << c) {
    const std::string printed = directed_decimal(success_lower_bound(n, n - f, c), 6, Rounding::down, 2);
    const Real P = fraction_of(printed), alpha = 1 - Real(c);
    BOOST_TEST(tail(n, f, P) <= alpha, printed << " % is above the exact bound");
    BOOST_TEST(tail(n, f, P + last_digit_unit(printed)) > alpha, printed << " % is not the bound rounded down");
    BOOST_TEST(printed != "100");
  }
}

// The number a statement prints after ">= " (up to " %").
std::string stated_percent(const std::string& statement) {
  const std::size_t at = statement.find(">= ") + 3;
  return statement.substr(at, statement.find(" %", at) - at);
}

}  // namespace

BOOST_AUTO_TEST_CASE(directed_rounding_of_exact_and_inexact_values) {
  // 10⁴ runs without failure at 90 %: 0.1^(1e-4) = 0.999769768…; %.6g printed 99.977.
  BOOST_TEST(directed_decimal(std::pow(0.1, 1e-4), 6, Rounding::down, 2) == "99.9769");
  BOOST_TEST(directed_decimal(std::pow(0.1, 1e-4), 6, Rounding::up, 2) == "99.977");
  // Exactly representable values are left as they are, either way.
  BOOST_TEST(directed_decimal(0.5, 6, Rounding::down, 2) == "50");
  BOOST_TEST(directed_decimal(0.5, 6, Rounding::up, 2) == "50");
  BOOST_TEST(directed_decimal(0.125, 3, Rounding::down) == "0.125");
  BOOST_TEST(directed_decimal(0.125, 2, Rounding::down) == "0.12");
  BOOST_TEST(directed_decimal(0.125, 2, Rounding::up) == "0.13");
  BOOST_TEST(directed_decimal(-0.125, 2, Rounding::down) == "-0.13");
  BOOST_TEST(directed_decimal(-0.125, 2, Rounding::up) == "-0.12");
  // 0.1 is 0.1000000000000000055511151231257827 in binary: down keeps 0.1, up cannot.
  BOOST_TEST(directed_decimal(0.1, 17, Rounding::down) == "0.1");
  BOOST_TEST(directed_decimal(0.1, 17, Rounding::up) == "0.10000000000000001");
  // 0.95 is 0.9499999999999999555910790149937 in binary: down at 6 digits is 94.9999.
  BOOST_TEST(directed_decimal(0.95, 6, Rounding::down, 2) == "94.9999");
  BOOST_TEST(directed_decimal(0.95, 6, Rounding::up, 2) == "95");
  // Up carries into the next decade; down never reaches 100 below 1.
  BOOST_TEST(directed_decimal(0.9999995, 6, Rounding::up, 2) == "100");
  BOOST_TEST(directed_decimal(0.9999995, 6, Rounding::down, 2) == "99.9999");
  BOOST_TEST(directed_decimal(std::nextafter(1.0, 0.0), 17, Rounding::down, 2) == "99.999999999999988");
  BOOST_TEST(directed_decimal(1234.5678, 6, Rounding::down) == "1234.56");
  BOOST_TEST(directed_decimal(1.5e-7, 3, Rounding::up) == "1.5e-07");
  BOOST_TEST(directed_decimal(1e300, 1, Rounding::down) == "1e+300");
  BOOST_TEST(directed_decimal(0.0, 6, Rounding::down) == "0");
  BOOST_TEST(directed_decimal(5e-324, 3, Rounding::down) == "4.94e-324");   // the smallest subnormal
  BOOST_CHECK_THROW(directed_decimal(NAN, 6, Rounding::down), std::invalid_argument);
  BOOST_CHECK_THROW(directed_decimal(0.5, 0, Rounding::down), std::invalid_argument);
  BOOST_CHECK_THROW(directed_decimal(0.5, 18, Rounding::down), std::invalid_argument);
  // An input echoed as given.
  BOOST_TEST(shortest_decimal(0.9, 2) == "90");
  BOOST_TEST(shortest_decimal(0.95, 2) == "95");
  BOOST_TEST(shortest_decimal(0.99999999, 2) == "99.999999");
  BOOST_TEST(shortest_decimal(std::nextafter(1.0, 0.0), 2) == "99.99999999999999");
}

BOOST_AUTO_TEST_CASE(directed_rounding_against_exact_values_at_every_digit_count) {
  // x's exact value is Real(x) (50 digits hold a double's 53 bits exactly): down ≤ x < down + unit,
  // up − unit < x ≤ up, at 1 … 17 digits, for values across decades.
  for (int k = 0; k < 2000; ++k) {
    const double x = std::pow(10.0, -6.0 + 12.0 * k / 2000.0) * (1 + 0.37 * std::sin(k));
    for (int digits = 1; digits <= 17; ++digits) {
      const Real down(directed_decimal(x, digits, Rounding::down)), up(directed_decimal(x, digits, Rounding::up));
      const Real unit = pow(Real(10), static_cast<int>(floor(log10(Real(x)))) - digits + 1);
      BOOST_TEST_CONTEXT("x " << x << ", " << digits << " digits") {
        BOOST_TEST(down <= Real(x));
        BOOST_TEST(down + unit > Real(x));
        BOOST_TEST(up >= Real(x));
        BOOST_TEST(up - unit < Real(x));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(no_failure_bounds_are_rounded_down_for_n_from_1_to_1e9) {
  for (std::uint64_t n = 1; n <= 3000; ++n) check_lower_bound(n, 0, 0.9);
  for (double n = 3000; n <= 1e9; n *= 1.05) check_lower_bound(static_cast<std::uint64_t>(n), 0, 0.9);
  for (double c : {0.5, 0.95, 0.99, 0.999})
    for (std::uint64_t n : {1u, 2u, 10u, 59u, 1705u, 10000u, 123457u, 1000000u}) check_lower_bound(n, 0, c);
}

BOOST_AUTO_TEST_CASE(bounds_with_failures_are_rounded_down) {
  for (std::uint64_t f : {1u, 2u, 3u, 4u, 5u, 10u, 25u})
    for (double n = 2.0 * f + 1; n <= 2e6; n *= 1.7) check_lower_bound(static_cast<std::uint64_t>(n), f, 0.9);
  for (double c : {0.95, 0.99}) check_lower_bound(2000, 4, c);
}

BOOST_AUTO_TEST_CASE(the_suites_statements_are_rounded_down) {
  // (flown runs, not converged) of the statements the suite's campaigns print, as measured:
  // montecarlo_check.sh (60/0, 300/0, 300/1, 6/0, 6/6 without fixes, 50/0), baselines_check.sh
  // (20/0 for 5 laws), montecarlo_mid_interval (6/0), report_safety.sh and report_render.sh (50/0,
  // 2/0), the quickstart report's campaigns at 500 runs (500/0, 500/1), docs/montecarlo.md
  // (10000/0, 1000/0, 2000/0, 2000/4); and neighbours of them.
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> cases{
      {60, 0},   {300, 0},   {300, 1}, {6, 0},    {6, 6},    {50, 0},   {20, 0},   {2, 0},
      {500, 0},  {500, 1},   {10000, 0}, {1000, 0}, {2000, 0}, {2000, 4}, {0, 0},   {300, 2},
      {300, 3},  {500, 2},   {500, 3}, {40, 0},   {1705, 0}, {60, 1},   {120, 0},  {20, 1}};
  int statements = 0;
  for (const auto& [flown, failures] : cases) {
    LawSummary s;
    s.runs = s.flown = flown;
    s.converged = flown - failures;
    s.confidence = 0.9;
    s.converged_lower_bound = flown ? success_lower_bound(flown, flown - failures, 0.9) : 0;
    const std::string statement = reviewer_statement(s);
    BOOST_TEST_MESSAGE(statement);
    BOOST_TEST(statement.find("at confidence 90 %") != std::string::npos, statement);
    if (flown == failures) {  // nothing converged (or nothing flew): the bound is 0
      BOOST_TEST(stated_percent(statement) == "0");
      continue;
    }
    BOOST_TEST(stated_percent(statement) == directed_decimal(s.converged_lower_bound, 6, Rounding::down, 2));
    check_lower_bound(flown, failures, 0.9);
    ++statements;
  }
  BOOST_TEST(statements >= 21);
  // The figure of docs/montecarlo.md: 10⁴ runs without failure.
  LawSummary s;
  s.runs = s.flown = s.converged = 10000;
  s.confidence = 0.9;
  s.converged_lower_bound = success_lower_bound(10000, 10000, 0.9);
  BOOST_TEST(reviewer_statement(s) == "converged in >= 99.9769 % of cases at confidence 90 % (10000 flown runs, 0 not converged)");
}

BOOST_AUTO_TEST_CASE(the_plan_states_at_least_p_and_never_100_below_1) {
  BOOST_TEST(plan_statement(0.99865, 0.9) == "converged in >= 99.865 % of cases at confidence 90 %");
  BOOST_TEST(plan_statement(0.95, 0.9) == "converged in >= 95 % of cases at confidence 90 %");
  BOOST_TEST(plan_statement(0.999999999999, 0.9) == "converged in >= 99.9999999999 % of cases at confidence 90 %");
  BOOST_TEST(plan_statement(0.9, 0.99999999) == "converged in >= 90 % of cases at confidence 99.999999 %");
  // Across p: the stated P is at least p (as a double reads it), at most the bound of the runs
  // planned (their exact bound, 50 digits), and below 100.
  std::vector<double> ps{std::nextafter(1.0, 0.0), 1 - 1e-15, 1 - 1e-12, 1 - 1e-9};
  for (int k = 1; k <= 250; ++k) ps.push_back(1 - std::pow(10.0, -0.06 * k) * (0.8 + 0.15 * std::sin(k)));
  for (double p : ps) {
    for (double c : {0.5, 0.9, 0.99}) {
      const std::string text = plan_statement(p, c);
      const std::string P = stated_percent(text);
      const std::uint64_t n = runs_needed(p, c);
      BOOST_TEST_CONTEXT("p " << p << ", C " << c << ": " << text) {
        BOOST_TEST(P.find("100") != 0);
        BOOST_TEST(fraction_of(P) < 1);
        BOOST_TEST(static_cast<double>(fraction_of(P)) >= p);
        BOOST_TEST(pow(fraction_of(P), Real(n)) <= 1 - Real(c));  // n runs without failure state P
        // n is the fewest runs that state p: p^n ≤ 1 − C < p^(n − 1), exactly.
        BOOST_TEST(pow(Real(p), Real(n)) <= 1 - Real(c));
        BOOST_TEST((n == 1 || pow(Real(p), Real(n - 1)) > 1 - Real(c)));
      }
    }
  }
}
