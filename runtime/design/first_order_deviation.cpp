#include "etalon/runtime/design/first_order_deviation.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"

// Boost.Odeint: its steppers copy default-constructed std::array scratch members that are never
// read, and GCC flags those copies as uninitialized (as runtime/simulation/odeint.hpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

namespace odeint = boost::numeric::odeint;

// e (4), ė (4), θ (3: the controller's attitude error, gyro bias only).
using Y = std::array<double, 11>;

// The law's outputs on the exact transient at t, and the derivatives the forcings need.
class Along {
 public:
  Along(const DesignScenario& s, const LawGains& g) : s_(s), gains_(g), exact_(g, s), J_(s.inertia.matrix()) {
    J_inverse_ = J_.inverse();
  }

  TransientState state(double t) const { return exact_.state(t); }
  Eigen::Vector3d M(const TransientState& x) const {
    return s_.disturbance ? require_finite(s_.disturbance(x.t, x.lambda, x.omega_x), "external torque M")
                          : Eigen::Vector3d::Zero();
  }
  LawOutput law(const TransientState& x) const {
    return s_.law.evaluate(x.lambda, x.omega_x, x.program, LawStates(x.s, x.omega0), gains_, s_.inertia, M(x));
  }
  ErrorState error(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega, const TransientState& x) const {
    return s_.law.error(lambda, omega, x.program, LawStates(x.s, x.omega0), gains_);
  }
  // ∂(μ, μ̇)/∂ω_X along v, by a central difference (μ̇ is affine in ω_X for these laws: exact to
  // rounding). First four: ∂μ, last four: ∂μ̇.
  Eigen::Matrix<double, 8, 1> d_omega(const TransientState& x, const Eigen::Vector3d& v) const {
    Eigen::Matrix<double, 8, 1> out = Eigen::Matrix<double, 8, 1>::Zero();
    const double n = v.norm();
    if (!(n > 0)) return out;
    const double h = 1e-4 * std::max(1.0, x.omega_x.norm());
    const Eigen::Vector3d step = h * v / n;
    const ErrorState a = error(x.lambda, x.omega_x + step, x), b = error(x.lambda, x.omega_x - step, x);
    out << (a.x - b.x) * (n / (2 * h)), (a.x_dot - b.x_dot) * (n / (2 * h));
    return out;
  }
  // ∂μ/∂λ along λ∘exp(θ/2), a central difference in the angle.
  Eigen::Vector4d d_lambda(const TransientState& x, const Eigen::Vector3d& theta) const {
    const double n = theta.norm();
    if (!(n > 0)) return Eigen::Vector4d::Zero();
    const double h = 1e-5;
    const Eigen::Vector3d axis = theta / n;
    const ErrorState a = error((x.lambda * rotation_increment(axis, h)).normalized(), x.omega_x, x);
    const ErrorState b = error((x.lambda * rotation_increment(axis, -h)).normalized(), x.omega_x, x);
    return (a.x - b.x) * (n / (2 * h));
  }
  // U̇_X along the exact transient: a central difference in t (the state is a closed form in t).
  // (One-sided, second order, within h of the start: a program need not be defined before t = 0.)
  Eigen::Vector3d torque_rate(double t) const {
    const double h = 1e-5;
    if (t < h) return (-3 * law(state(t)).torque + 4 * law(state(t + h)).torque - law(state(t + 2 * h)).torque) / (2 * h);
    return (law(state(t + h)).torque - law(state(t - h)).torque) / (2 * h);
  }
  const Eigen::Matrix3d& J() const noexcept { return J_; }
  const Eigen::Matrix3d& J_inverse() const noexcept { return J_inverse_; }

 private:
  const DesignScenario& s_;
  LawGains gains_;
  ExactTrajectory exact_;
  Eigen::Matrix3d J_, J_inverse_;
};

}  // namespace

FirstOrderDeviation::FirstOrderDeviation(const DesignScenario& scenario, const LawGains& gains,
                                         const FirstOrderFactor& factor, double t_end, double step,
                                         double tolerance) {
  const Law& law = scenario.law;
  if (law.error_variable() != ErrorVariable::N && law.error_variable() != ErrorVariable::N_star)
    throw std::invalid_argument(std::string("the first-order deviation needs a regular law (error variable N or N*), got ") +
                                law.id());
  require_positive(t_end, "t_end");
  require_positive(step, "step");
  require_positive(tolerance, "tolerance");
  if (factor.kind == FirstOrderFactor::Kind::torque_discrepancy && !factor.torque_discrepancy)
    throw std::invalid_argument("a torque_discrepancy factor needs its function f(U)");
  require_finite(factor.bias, "gyro bias");
  if (!factor.inertia_error.allFinite()) throw std::invalid_argument("the inertia error must be finite");
  const double points = std::floor(t_end / step * (1 + 1e-9));
  if (!(points <= 1e7)) throw std::invalid_argument("more than 1e7 grid points: t_end / step = " + format_number(t_end / step));
  const auto count = static_cast<std::size_t>(points);

  const Along along(scenario, gains);
  const Eigen::MatrixXd A = reference_form_system(law, gains);  // 8×8: [[0, E], [−Q, −P]]
  if (A.rows() != 8) throw std::logic_error("a regular law's reference form is 8 x 8");
  const Eigen::Matrix<double, 8, 8> A8 = A;
  const bool bias = factor.kind == FirstOrderFactor::Kind::gyro_bias;
  const Eigen::Vector3d b = factor.bias;

  // a(t): ω̇_X − ε_X per unit ε on the exact transient (the header's list).
  auto acceleration = [&](double t, const TransientState& x) -> Eigen::Vector3d {
    switch (factor.kind) {
      case FirstOrderFactor::Kind::held_torque:
        return -0.5 * along.J_inverse() * along.torque_rate(t);
      case FirstOrderFactor::Kind::inertia_error: {
        const Eigen::Vector3d eps = along.law(x).eps_x;
        const Eigen::Matrix3d& dJ = factor.inertia_error;
        return -along.J_inverse() * (dJ * eps + x.omega_x.cross(dJ * x.omega_x));
      }
      case FirstOrderFactor::Kind::gyro_bias: {
        const Eigen::Matrix3d& J = along.J();
        return along.J_inverse() * (b.cross(J * x.omega_x) + x.omega_x.cross(J * b));
      }
      case FirstOrderFactor::Kind::torque_discrepancy:
        return along.J_inverse() * factor.torque_discrepancy(along.law(x).torque);
    }
    return Eigen::Vector3d::Zero();
  };
  std::size_t evaluations = 0;
  const auto rhs = [&](const Y& y, Y& dy, double t) {
    ++evaluations;
    const TransientState x = along.state(t);
    Eigen::Matrix<double, 8, 1> z;
    for (int i = 0; i < 8; ++i) z[i] = y[static_cast<std::size_t>(i)];
    Eigen::Matrix<double, 8, 1> dz = A8 * z;
    dz.tail<4>() += along.d_omega(x, acceleration(t, x)).tail<4>();  // G a
    for (int i = 0; i < 8; ++i) dy[static_cast<std::size_t>(i)] = dz[i];
    if (bias) {
      const Eigen::Vector3d theta(y[8], y[9], y[10]);
      const Eigen::Vector3d dtheta = b - x.omega_x.cross(theta);
      for (int i = 0; i < 3; ++i) dy[static_cast<std::size_t>(8 + i)] = dtheta[i];
    } else {
      dy[8] = dy[9] = dy[10] = 0;
    }
  };
  Y y{};
  if (bias) {  // the controller's first reading: μ_c(0), μ̇_c(0) off the exact start
    const Eigen::Matrix<double, 8, 1> d0 = along.d_omega(along.state(0), b);
    for (int i = 0; i < 8; ++i) y[static_cast<std::size_t>(i)] = d0[i];
  }
  std::vector<double> times(count + 1);
  for (std::size_t k = 0; k <= count; ++k) times[k] = static_cast<double>(k) * step;
  t_ = times;
  e_.reserve(count + 1);
  const auto observe = [&](const Y& s, double t) {
    Eigen::Vector4d e(s[0], s[1], s[2], s[3]);
    if (bias) {  // the loop's μ at the body's λ, ω: μ − μ_c = −∂μ/∂λ[θ] − ∂μ/∂ω b
      const TransientState x = along.state(t);
      e -= along.d_lambda(x, Eigen::Vector3d(s[8], s[9], s[10])) + along.d_omega(x, b).head<4>();
    }
    if (e.norm() > max_) max_ = e.norm(), max_t_ = t;
    e_.push_back(e);
  };
  if (count == 0) {
    observe(y, 0);
  } else {
    auto stepper = odeint::make_dense_output(tolerance, tolerance, odeint::runge_kutta_dopri5<Y>());
    odeint::integrate_times(stepper, rhs, y, times.begin(), times.end(), std::min(step, 0.01), observe);
  }
  evaluations_ = evaluations;
}

double first_order_max(const std::vector<DeviationTerm>& terms) {
  if (terms.empty()) throw std::invalid_argument("first_order_max: no term");
  const std::size_t n = terms.front().deviation->size();
  for (const DeviationTerm& d : terms)
    if (d.deviation->size() != n) throw std::invalid_argument("first_order_max: deviations on grids of different lengths");
  double out = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (const DeviationTerm& d : terms) sum += d.coefficient * (*d.deviation)[k];
    out = std::max(out, sum.norm());
  }
  return out;
}

}  // namespace etalon
