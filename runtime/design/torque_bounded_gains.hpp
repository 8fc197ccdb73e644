#pragma once
// Quaternion gains within a torque limit (sec. 3.2, (3.9)): the gains p, q of two chosen roots
// z1, z2 scaled in time by c ∈ (0, 1] — both roots multiplied by c, so p → c p and q → c² q and
// the transient (3.8) runs 1/c times slower with the same shape — with the largest c whose exact
// transient keeps the peak |U_X| ≤ max_torque on the scenario (transient_peaks along it).
#include "etalon/runtime/design/transient_peaks.hpp"

#include <Eigen/Core>

namespace etalon {

struct ScaledQuaternionGains {
  double scale = 1;           // c: 1 when the roots as given are within the limit
  Eigen::Vector4d p, q;       // c p, c² q
  TransientPeaks peaks;       // along the scaled gains' exact transient
  int evaluations = 0;        // transients searched
};

// scenario.law must take quaternion gains ((2.17), (2.22)+(2.23)) and p, q be stable for it;
// max_torque finite and > 0. Bisection on log c over [1e-4, 1] (the peak grows with c: the
// accelerations of a transient c times faster are c² larger); std::invalid_argument naming the
// value when even c = 1e-4 exceeds the limit (a torque the program or the disturbance needs alone).
ScaledQuaternionGains torque_bounded_quaternion_gains(const Eigen::Vector4d& p, const Eigen::Vector4d& q,
                                                      const DesignScenario& scenario, double max_torque);

}  // namespace etalon
