#include "etalon/runtime/design/torque_bounded_gains.hpp"

#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

ScaledQuaternionGains torque_bounded_quaternion_gains(const Eigen::Vector4d& p, const Eigen::Vector4d& q,
                                                      const DesignScenario& scenario, double max_torque) {
  if (!(std::isfinite(max_torque) && max_torque > 0))
    throw std::invalid_argument("max_torque must be finite and > 0 N m, got " + format_number(max_torque));
  if (scenario.law.gain_structure() != GainStructure::quaternion)
    throw std::invalid_argument(std::string("law ") + scenario.law.id() + " takes " +
                                to_string(scenario.law.gain_structure()) + " gains, not quaternion gains");
  ScaledQuaternionGains out;
  auto at = [&](double c) {
    ++out.evaluations;
    const Eigen::Vector4d pc = c * p, qc = c * c * q;
    return std::make_pair(transient_peaks(LawGains::quaternion(pc, qc), scenario), std::make_pair(pc, qc));
  };
  auto take = [&](double c, const std::pair<TransientPeaks, std::pair<Eigen::Vector4d, Eigen::Vector4d>>& r) {
    out.scale = c, out.peaks = r.first, out.p = r.second.first, out.q = r.second.second;
  };
  const auto full = at(1.0);
  if (full.first.torque.value <= max_torque) {
    take(1.0, full);
    return out;
  }
  constexpr double c_min = 1e-4;
  const auto slowest = at(c_min);
  if (!(slowest.first.torque.value <= max_torque))
    throw std::invalid_argument("max_torque " + format_number(max_torque) + " N m is below the peak |U_X| " +
                                format_number(slowest.first.torque.value) + " N m even with the roots slowed 1e4 times "
                                "(the program or the disturbance needs that torque alone)");
  double lo = std::log(c_min), hi = 0;  // within at lo, beyond at hi
  take(c_min, slowest);
  for (int i = 0; i < 50 && hi - lo > 1e-10; ++i) {
    const double mid = 0.5 * (lo + hi);
    const auto r = at(std::exp(mid));
    if (r.first.torque.value <= max_torque) lo = mid, take(std::exp(mid), r);
    else hi = mid;
  }
  return out;
}

}  // namespace etalon
