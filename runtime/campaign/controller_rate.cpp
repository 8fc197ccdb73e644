#include "etalon/runtime/campaign/controller_rate.hpp"

#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace etalon {

RateFound required_controller_rate(const LoopSetup& setup, const ProgramMotion& program,
                                   const ExternalTorque& disturbance, const BodyState& initial,
                                   double t_end, const RateSearch& search, const RateSensor& gyro) {
  require_positive(search.tolerance, "tolerance");
  require_positive(search.min_hz, "min_hz");
  if (!(search.max_hz >= search.min_hz && std::isfinite(search.max_hz)))
    throw std::invalid_argument("max_hz must be finite and >= min_hz, got " + format_number(search.max_hz));
  const Law& law = setup.law;
  const LawTransient exact(law, setup.gains,
                           transient_start(law, setup.gains, initial.lambda, initial.omega_x, program.at(0.0),
                                           law.initial_states()));
  RateFound found;
  auto deviation = [&](double hz) -> double {
    ++found.runs;
    double worst = 0;
    try {
      fly_onboard(setup, program, disturbance, initial, t_end, 1 / hz, gyro, [&](const LoopSample& s) {
        const double e = (s.mu - exact.mu(s.t)).norm();
        worst = std::isnan(e) ? INFINITY : std::max(worst, e);
      });
    } catch (const std::exception&) {
      return INFINITY;  // refused (dt bound) or diverged: not within the tolerance
    }
    return worst;
  };
  double hi = std::ceil(search.max_hz), lo = std::max(1.0, std::floor(search.min_hz));
  double dev_hi = deviation(hi);
  if (!(dev_hi <= search.tolerance))
    throw std::invalid_argument("no controller rate up to " + format_number(hi) + " Hz keeps max |mu - mu_exact| within " +
                                format_number(search.tolerance) + ": " + format_number(dev_hi) + " at " + format_number(hi) + " Hz");
  double dev_lo = deviation(lo);
  if (dev_lo <= search.tolerance) {
    found.rate_hz = lo, found.deviation = dev_lo;
    found.deviation_below = lo > 1 ? deviation(lo - 1) : INFINITY;
    return found;
  }
  while (hi - lo > 1) {  // deviation(lo) > tolerance >= deviation(hi)
    const double mid = std::floor(0.5 * (lo + hi));
    const double d = deviation(mid);
    if (d <= search.tolerance) hi = mid, dev_hi = d;
    else lo = mid, dev_lo = d;
  }
  found.rate_hz = hi, found.deviation = dev_hi, found.deviation_below = dev_lo;
  return found;
}

}  // namespace etalon
