#include "etalon/runtime/design/gain_design.hpp"

#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <boost/math/tools/toms748_solve.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace etalon {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Root of f on [lo, hi] (f(lo) > 0 ≥ f(hi), f monotone there) to full double precision.
template <class F>
double bracketed_root(F f, double lo, double hi) {
  const double flo = f(lo);
  const double fhi = f(hi);
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  std::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(
      f, lo, hi, flo, fhi, boost::math::tools::eps_tolerance<double>(52), iterations);
  return 0.5 * (r.first + r.second);
}

}  // namespace

ScalarGains gains_from_damping(double zeta, double omega_n) {
  require_finite(zeta, "zeta");
  require_finite(omega_n, "omega_n");
  if (zeta < 0)
    throw UnstableRequest("zeta = " + format_number(zeta) +
                          " asks for an unstable loop: p0 = 2 zeta omega_n < 0 (need zeta > 0)");
  if (zeta == 0)
    throw UnstableRequest("zeta = 0 asks for a marginal loop: p0 = 0, an undamped oscillation "
                          "(need zeta > 0)");
  if (omega_n < 0)
    throw UnstableRequest("omega_n = " + format_number(omega_n) +
                          " asks for an unstable loop: p0 = 2 zeta omega_n < 0 (need omega_n > 0)");
  if (omega_n == 0)
    throw UnstableRequest("omega_n = 0 asks for a marginal loop: q0 = omega_n^2 = 0 leaves the "
                          "attitude error undriven (need omega_n > 0)");
  if (!std::isfinite(omega_n * omega_n) || !std::isfinite(4 * zeta * zeta * omega_n * omega_n))
    throw std::invalid_argument("zeta = " + format_number(zeta) + ", omega_n = " +
                                format_number(omega_n) + " are too large: the gains overflow");
  return ScalarGains(2 * zeta * omega_n, omega_n * omega_n);
}

Damping damping_of(const ScalarGains& gains) noexcept {
  const double omega_n = std::sqrt(gains.q0());
  return {gains.p0() / (2 * omega_n), omega_n};
}

double overshoot(const ScalarGains& gains) {
  if (gains.regime() != Regime::underdamped) return 0.0;
  // a(t) = e^{-kt} (cos lt + (k/l) sin lt), k = p0/2, l² = q0 − k²: first extremum at t = π/l.
  const double k = 0.5 * gains.p0();
  const double l = std::sqrt(gains.q0() - k * k);
  return std::exp(-k * kPi / l);
}

double damping_for_overshoot(double os) {
  require_finite(os, "overshoot");
  if (os < 0)
    throw std::invalid_argument("overshoot must be >= 0, got " + format_number(os));
  if (os >= 1)
    throw UnstableRequest("overshoot = " + format_number(os) +
                          " (>= 100 %) is only reached by a marginal (zeta = 0) or unstable "
                          "(zeta < 0) loop; need overshoot < 1");
  if (os == 0) return 1.0;
  const double L = std::log(os);
  return -L / std::sqrt(kPi * kPi + L * L);
}

double require_band(double band) {
  require_finite(band, "settling band");
  if (!(band > 0 && band < 1))
    throw std::invalid_argument("settling band must lie in (0, 1) as a fraction of |mu(0)|, got " +
                                format_number(band));
  return band;
}

double settling_time(const ScalarGains& gains, double band) {
  require_band(band);
  const ScalarTransient canonical(gains, Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d::Zero());
  const auto a = [&](double t) { return canonical.mu(t)[0]; };
  const double k = 0.5 * gains.p0();

  if (gains.regime() == Regime::underdamped) {
    // Exact extrema of a at t_j = jπ/l with |a(t_j)| = OS^j; between two of them a is monotone.
    // The settling time lies after the last extremum above the band, on the stretch where |a|
    // falls from OS^j through band (and on to 0, then up to OS^{j+1} ≤ band).
    const double l = std::sqrt(gains.q0() - k * k);
    const double half_period = kPi / l;
    const double log_os = -k * half_period;
    // OS^j > band ⟺ j < ln band / ln OS; rounding is corrected against the transient itself.
    double j = std::max(0.0, std::ceil(std::log(band) / log_os) - 1);
    while (j > 0 && std::abs(a(j * half_period)) <= band) j -= 1;
    while (std::abs(a((j + 1) * half_period)) > band) j += 1;
    const double sign = a(j * half_period) > 0 ? 1.0 : -1.0;
    return bracketed_root([&](double t) { return sign * a(t) - band; }, j * half_period,
                          (j + 1) * half_period);
  }
  // Critical and overdamped: a decreases monotonically from 1 towards 0.
  const double slow = gains.regime() == Regime::critical
                          ? k
                          : k - std::sqrt(k * k - gains.q0());  // slowest decay rate
  double hi = 1.0 / slow;
  while (a(hi) > band) hi *= 2;
  return bracketed_root([&](double t) { return a(t) - band; }, 0.0, hi);
}

double normalized_settling_time(double zeta, double band) {
  return settling_time(gains_from_damping(zeta, 1.0), band);
}

ScalarGains gains_for_settling(double settling, double band, double zeta) {
  if (std::isinf(settling) && settling > 0)
    throw UnstableRequest("settling time = inf asks for a marginal loop (omega_n = 0)");
  require_positive(settling, "settling time");
  require_band(band);
  const double omega_n = normalized_settling_time(zeta, band) / settling;
  try {
    return gains_from_damping(zeta, omega_n);
  } catch (const UnstableRequest&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("settling time = " + format_number(settling) + " s is too short: " +
                                e.what());
  }
}

ScalarGains gains_for_settling_and_overshoot(double settling, double band, double os) {
  return gains_for_settling(settling, band, damping_for_overshoot(os));
}

}  // namespace etalon
