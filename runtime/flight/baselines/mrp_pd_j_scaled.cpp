// baseline:mrp_pd_j_scaled, an MRP PD with its gains scaled by J, the MRP twin of quaternion_pd (not
// Basilisk's mrpPD, which is basilisk_mrp_pd; Schaub and Junkins, Analytical Mechanics of Space
// Systems, ch. 8, for MRP feedback and the shadow set):
//   U_X = J (ω̇_r − u) + ω_X × J ω_X − M_X,   u = K σ + P Δω_X,
// σ = q_v/(1 + q0) = e tan(φ/4) (q = ν*), switched to the shadow set −σ/|σ|² = −q_v/(1 − q0) when
// |σ| > 1 (⇔ q0 < 0; sign −1). Error dynamics Δω̇_X = −u exactly. Gains from σ ≈ θ/4: K = 4ω_n²,
// P = 2ζω_n.
#include "etalon/runtime/flight/baseline.hpp"

namespace etalon {
namespace {

class MrpPdJScaled final : public Baseline {
 public:
  std::string description() const override {
    return "MRP PD with shadow set switching at |sigma| > 1, gains scaled by J";
  }
  std::string citation() const override {
    return "Schaub, Junkins, Analytical Mechanics of Space Systems, ch. 8 (MRP feedback, shadow set)";
  }
  BaselineGains gains(double zeta, double omega_n, const InertiaTensor&) const override {
    return {4.0 * omega_n * omega_n, 2 * zeta * omega_n};
  }
  int sign(const Eigen::Quaterniond& nu, int) const override { return mrp_sign(nu); }
  Eigen::Vector3d torque_on_branch(const BaselineErrors& e, const BaselineGains& g, const Eigen::Matrix3d& J,
                                   int sign) const override {
    const Eigen::Vector3d position = mrp_on_branch(e.nu, sign);
    return j_scaled_torque(e, g.position * position + g.rate * e.delta, J);
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_BASELINE(etalon::MrpPdJScaled, mrp_pd_j_scaled, 3)
