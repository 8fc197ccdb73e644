#include "etalon/runtime/flight/scalar_gains.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace etalon {

const char* to_string(Regime regime) {
  switch (regime) {
    case Regime::underdamped: return "underdamped";
    case Regime::critical: return "critical";
    case Regime::overdamped: return "overdamped";
  }
  return "unknown";
}

ScalarGains::ScalarGains(double p0, double q0)
    : p0_(require_positive(p0, "p0")), q0_(require_positive(q0, "q0")) {
  // The regime test forms p0² and 4 q0; an overflow there would misclassify silently.
  if (!std::isfinite(p0_ * p0_))
    throw std::invalid_argument("p0 = " + format_number(p0_) + " is too large: p0² overflows");
  if (!std::isfinite(4.0 * q0_))
    throw std::invalid_argument("q0 = " + format_number(q0_) + " is too large: 4 q0 overflows");
}

Regime ScalarGains::regime() const noexcept {
  const double pp = p0_ * p0_;
  const double fq = 4.0 * q0_;
  if (std::abs(pp - fq) <= critical_tolerance * std::max(pp, fq)) return Regime::critical;
  return pp < fq ? Regime::underdamped : Regime::overdamped;
}

}  // namespace etalon
