#pragma once
// The elliptic orbit of the body's mass centre, for the orbital program frame (sec. 4) and the
// gravity-gradient torque: r = p/(1 + e cos ϑ), ϑ̇ = c r⁻², c = (μ p)^{1/2} the areal constant.
// The true-anomaly ODE is solved in closed form through Kepler's equation E − e sin E = M (Newton
// to rounding), so ϑ(t) carries no integration error and stays continuous over revolutions.
namespace etalon {

class KeplerOrbit {
 public:
  // p > 0 (m), 0 ≤ e < 1, μ > 0 (m³/s²), ϑ(t0) = true_anomaly0 (rad), all finite;
  // std::invalid_argument naming the value otherwise.
  KeplerOrbit(double parameter, double eccentricity, double mu, double true_anomaly0,
              double t0 = 0.0);

  double parameter() const noexcept { return p_; }
  double eccentricity() const noexcept { return e_; }
  double mu() const noexcept { return mu_; }
  double areal_constant() const noexcept { return c_; }  // c = (μ p)^{1/2}
  double true_anomaly0() const noexcept { return theta0_; }

  // ϑ(t), continuous (not reduced to one revolution).
  double true_anomaly(double t) const;
  double radius_at(double true_anomaly) const;        // r = p/(1 + e cos ϑ)
  double anomaly_rate_at(double true_anomaly) const;  // ϑ̇ = c r⁻²

 private:
  double p_, e_, mu_, theta0_, t0_;
  double c_, mean_motion_, mean_anomaly0_;
};

}  // namespace etalon
