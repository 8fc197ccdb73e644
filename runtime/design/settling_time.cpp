#include "etalon/runtime/design/settling_time.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>

namespace etalon {

double error_angle_deg(ErrorVariable variable, const Eigen::Vector4d& mu) {
  constexpr double kDeg = 180 / 3.14159265358979323846;
  switch (variable) {
    case ErrorVariable::nu_v:
    case ErrorVariable::nu_star_v:
      return 2 * std::asin(std::min(1.0, mu.head<3>().norm())) * kDeg;
    case ErrorVariable::theta_xi:
    case ErrorVariable::theta_x:
      return 2 * std::atan(mu.head<3>().norm()) * kDeg;
    case ErrorVariable::N:
    case ErrorVariable::N_star:
      return 2 * std::atan2(mu.tail<3>().norm(), std::abs(1 + mu[0])) * kDeg;
  }
  return 0;
}

double settling_time(const std::function<double(double)>& phi_deg, double threshold, double horizon, double step) {
  require_positive(horizon, "settling horizon");
  require_positive(step, "settling step");
  if (phi_deg(horizon) > threshold) return horizon;
  // Walk back from the horizon to the first grid point above the threshold.
  const auto n = static_cast<long>(std::ceil(horizon / step));
  for (long k = n - 1; k >= 0; --k) {
    const double t = static_cast<double>(k) * step;
    if (phi_deg(t) > threshold) {
      double lo = t, hi = std::min(horizon, t + step);  // φ(lo) > threshold ≥ φ(hi)
      while (hi - lo > 1e-9) {
        const double mid = 0.5 * (lo + hi);
        (phi_deg(mid) > threshold ? lo : hi) = mid;
      }
      return hi;
    }
  }
  return 0;
}

}  // namespace etalon
