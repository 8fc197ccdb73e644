// baseline:quaternion_pd, the quaternion PD of Wie, Weiss and Arapostathis (B. Wie, H. Weiss,
// A. Arapostathis, "Quaternion feedback regulator for spacecraft eigenaxis rotations", J. Guidance,
// Control, and Dynamics 12(3), 1989), with the gyroscopic term and the program fed forward:
//   U_X = J (ω̇_r − u) + ω_X × J ω_X − M_X,   u = k s q_v + c Δω_X,   q = ν*,
// so the error dynamics are Δω̇_X = −u exactly, whatever J and the program. s = sign(q0) is
// memoryless (q0 ≥ 0 takes +1): from q0 slightly below 0 it turns the short way and jumps at q0 = 0.
// Gains from q_v ≈ θ/2: k = 2ω_n², c = 2ζω_n.
#include "etalon/runtime/flight/baseline.hpp"

namespace etalon {
namespace {

class QuaternionPd final : public Baseline {
 public:
  std::string description() const override {
    return "quaternion PD, memoryless sign s = sign(q0), gains scaled by J";
  }
  std::string citation() const override { return "Wie, Weiss, Arapostathis 1989 (J. Guidance 12(3))"; }
  BaselineGains gains(double zeta, double omega_n, const InertiaTensor&) const override {
    return {2.0 * omega_n * omega_n, 2 * zeta * omega_n};
  }
  int sign(const Eigen::Quaterniond& nu, int) const override { return nu.w() >= 0 ? 1 : -1; }
  Eigen::Vector3d torque_on_branch(const BaselineErrors& e, const BaselineGains& g, const Eigen::Matrix3d& J,
                                   int sign) const override {
    const Eigen::Vector3d position = sign * e.nu.vec();
    return j_scaled_torque(e, g.position * position + g.rate * e.delta, J);
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_BASELINE(etalon::QuaternionPd, quaternion_pd, 1)
