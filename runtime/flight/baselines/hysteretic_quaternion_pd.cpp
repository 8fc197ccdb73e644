// baseline:hysteretic_quaternion_pd, the quaternion PD with the hysteretic sign of Mayhew, Sanfelice
// and Teel (C. G. Mayhew, R. G. Sanfelice, A. R. Teel, "Quaternion-based hybrid control for robust
// global attitude tracking", IEEE Trans. Automatic Control 56(11), 2011):
//   U_X = J (ω̇_r − u) + ω_X × J ω_X − M_X,   u = k h q_v + c Δω_X,   q = ν*,
// with h ∈ {−1, +1} a state, switched to sign(q0) only when h q0 < −δ, δ the hysteresis width (noise
// near q0 = 0 does not chatter it). The branch h holds while h q0 + δ ≥ 0. Gains as quaternion_pd's:
// k = 2ω_n², c = 2ζω_n.
#include "etalon/runtime/flight/baseline.hpp"

namespace etalon {
namespace {

class HystereticQuaternionPd final : public Baseline {
 public:
  std::string description() const override {
    return "quaternion PD, hysteretic sign h switched when h q0 < -delta, gains scaled by J";
  }
  std::string citation() const override { return "Mayhew, Sanfelice, Teel 2011 (IEEE TAC 56(11))"; }
  BaselineGains gains(double zeta, double omega_n, const InertiaTensor&) const override {
    return {2.0 * omega_n * omega_n, 2 * zeta * omega_n};
  }
  bool has_hysteresis() const override { return true; }
  int sign(const Eigen::Quaterniond&, int h) const override { return h; }
  int switched_memory(const Eigen::Quaterniond& nu, int h, double hysteresis) const override {
    return h * nu.w() < -hysteresis ? (nu.w() >= 0 ? 1 : -1) : h;
  }
  double sign_margin(const Eigen::Quaterniond& nu, int sign, double hysteresis) const override {
    return sign * nu.w() + hysteresis;
  }
  Eigen::Vector3d torque_on_branch(const BaselineErrors& e, const BaselineGains& g, const Eigen::Matrix3d& J,
                                   int sign) const override {
    const Eigen::Vector3d position = sign * e.nu.vec();
    return j_scaled_torque(e, g.position * position + g.rate * e.delta, J);
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_BASELINE(etalon::HystereticQuaternionPd, hysteretic_quaternion_pd, 2)
