#pragma once
// Scalar feedback gains p0, q0 of the onboard algorithms (5.3)-(5.4) and (5.9)-(5.10). With them
// every component of μ = N − 1 obeys μ̈ + p0 μ̇ + q0 μ = 0 (sec. 3.1), whose character is the Regime.

namespace etalon {

// (3.1) p² < 4q, (3.3) p² = 4q, (3.5) p² > 4q.
enum class Regime { underdamped, critical, overdamped };

const char* to_string(Regime regime);

class ScalarGains {
 public:
  // p² and 4q count as equal when |p² − 4q| ≤ critical_tolerance · max(p², 4q). Exact equality is
  // rarely representable (p = 2√q rounds); within this band the critical solution (3.4) differs from
  // (3.2)/(3.6) by O((l t)²) with l² ≤ 1e-12 · p²/4, far below any integration tolerance.
  static constexpr double critical_tolerance = 1e-12;

  // p0, q0 finite and > 0 (sec. 3.1 assumes p > 0, q > 0); throws std::invalid_argument otherwise.
  ScalarGains(double p0, double q0);

  double p0() const noexcept { return p0_; }
  double q0() const noexcept { return q0_; }
  Regime regime() const noexcept;

 private:
  double p0_;
  double q0_;
};

}  // namespace etalon
