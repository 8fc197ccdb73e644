#include "etalon/runtime/flight/kepler_orbit.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

constexpr double kPi = 3.14159265358979323846;

// E from M ∈ [−π, π] by Newton's method on E − e sin E − M, from E = M (e < 1: converges).
double eccentric_anomaly(double M, double e) {
  double E = e < 0.8 ? M : (M < 0 ? -kPi : kPi);
  for (int i = 0; i < 60; ++i) {
    const double step = (E - e * std::sin(E) - M) / (1 - e * std::cos(E));
    E -= step;
    if (std::abs(step) <= 1e-16 * (1 + std::abs(E))) break;
  }
  return E;
}

}  // namespace

KeplerOrbit::KeplerOrbit(double parameter, double eccentricity, double mu, double true_anomaly0,
                         double t0)
    : p_(require_positive(parameter, "orbit parameter p")),
      e_(require_finite(eccentricity, "orbit eccentricity e")),
      mu_(require_positive(mu, "gravitational parameter mu")),
      theta0_(require_finite(true_anomaly0, "initial true anomaly")),
      t0_(require_finite(t0, "orbit t0")) {
  if (!(e_ >= 0 && e_ < 1))
    throw std::invalid_argument("orbit eccentricity e must be in [0, 1) (an ellipse), got " +
                                format_number(e_));
  c_ = std::sqrt(mu_ * p_);
  const double a = p_ / (1 - e_ * e_);
  mean_motion_ = std::sqrt(mu_ / (a * a * a));
  // Reduce ϑ0 to (−π, π], remember the whole revolutions so ϑ(t) stays continuous with ϑ0.
  const double turns = std::round(theta0_ / (2 * kPi));
  const double th = theta0_ - 2 * kPi * turns;
  const double E0 = 2 * std::atan2(std::sqrt(1 - e_) * std::sin(th / 2), std::sqrt(1 + e_) * std::cos(th / 2));
  mean_anomaly0_ = E0 - e_ * std::sin(E0) + 2 * kPi * turns;
}

double KeplerOrbit::true_anomaly(double t) const {
  require_finite(t, "t");
  const double M = mean_anomaly0_ + mean_motion_ * (t - t0_);
  const double turns = std::round(M / (2 * kPi));
  const double E = eccentric_anomaly(M - 2 * kPi * turns, e_);
  return 2 * std::atan2(std::sqrt(1 + e_) * std::sin(E / 2), std::sqrt(1 - e_) * std::cos(E / 2)) +
         2 * kPi * turns;
}

double KeplerOrbit::radius_at(double theta) const { return p_ / (1 + e_ * std::cos(theta)); }

double KeplerOrbit::anomaly_rate_at(double theta) const {
  const double r = radius_at(theta);
  return c_ / (r * r);
}

}  // namespace etalon
