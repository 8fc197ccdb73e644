// baseline:basilisk_mrp_pd, Basilisk's mrpPD (AVSLab/basilisk, src/fswAlgorithms/attControl/mrpPD/
// mrpPD.c; Schaub and Junkins, Analytical Mechanics of Space Systems, sec. 8.4.1), in its own form:
// scalar K and P (torque per unit σ and per rad/s, not scaled by J), the gyroscopic term ω_r × J ω_X
// (not ω_X × J ω_X), the feed-forward J (ε_r − ω_X × ω_r) and its sign (the module forms
// L_r = K σ + P Δω_X − ω_r × J ω_X − J (ε_r − ω_X × ω_r) + M_X and commands −L_r):
//   U_X = −K σ − P Δω_X + ω_r × J ω_X + J (ε_r − ω_X × ω_r) − M_X,
// σ = σ_BR on its inner set |σ| ≤ 1 (Basilisk's attTrackingError forms σ_BR by subMRP, which maps
// |σ|² > 1 to −σ/|σ|²), Δω_X = ω_BR in body axes, ω_r = ω_RN, ε_r = dω_RN/dt (inertial derivative),
// both in body axes, M_X its known torque (B frame: the body X, R: the program Z, N: inertial ξ).
// Its closed loop is J Δω̇_X = −K σ − P Δω_X − Δω_X × J ω_X, so the small-angle linearization is
// J θ̈ + P θ̇ + (K/4) θ + θ̇ × J ω_Z° = 0: per principal axis i at rest ω_n,i² = K/(4 I_i),
// 2ζ_i ω_n,i = P/I_i, and on a moving program the gyroscopic coupling θ̇ × J ω_Z° (which
// linearization() leaves out). Its gains come from ζ, ω_n on the largest principal moment I3:
// K = 4 I3 ω_n², P = 2 I3 ζω_n, so the axis of I3 has ζ, ω_n and every other axis ζ_i = ζ √(I3/I_i)
// and ω_n,i = ω_n √(I3/I_i), at least as fast and as damped.
#include "etalon/runtime/flight/baseline.hpp"

#include <Eigen/Eigenvalues>

namespace etalon {
namespace {

class BasiliskMrpPd final : public Baseline {
 public:
  std::string description() const override {
    return "Basilisk's mrpPD: scalar K, P, gyroscopic term on omega_r, MRP inner set";
  }
  std::string citation() const override {
    return "AVSLab/basilisk mrpPD.c; Schaub, Junkins, Analytical Mechanics of Space Systems, sec. 8.4.1";
  }
  BaselineGains gains(double zeta, double omega_n, const InertiaTensor& inertia) const override {
    const double moment = inertia.principal_moments()[2];
    return {4.0 * omega_n * omega_n * moment, 2 * zeta * omega_n * moment};
  }
  int sign(const Eigen::Quaterniond& nu, int) const override { return mrp_sign(nu); }
  Eigen::Vector3d torque_on_branch(const BaselineErrors& e, const BaselineGains& g, const Eigen::Matrix3d& J,
                                   int sign) const override {
    const Eigen::Vector3d position = mrp_on_branch(e.nu, sign);
    const Eigen::Vector3d u = g.position * position + g.rate * e.delta;
    return (-u + e.omega_r.cross(J * e.omega_x) + J * (e.eps_r - e.omega_x.cross(e.omega_r)) - e.M).eval();
  }
  // I_i θ̈_i + P θ̇_i + (K/4) θ_i = 0 on the principal axes: ω_n,i = ω_n √(I3/I_i), ζ_i = ζ √(I3/I_i).
  std::optional<SmallAngleAxes> linearization(double zeta, double omega_n,
                                              const InertiaTensor& inertia) const override {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia.matrix());
    const Eigen::Vector3d scale = (inertia.principal_moments()[2] * eigen.eigenvalues().cwiseInverse()).cwiseSqrt();
    return SmallAngleAxes{eigen.eigenvectors(), zeta * scale, omega_n * scale};
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_BASELINE(etalon::BasiliskMrpPd, basilisk_mrp_pd, 4)
