#include "etalon/runtime/scenario/run_figures.hpp"

#include "etalon/runtime/design/settling_time.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/dense_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace etalon {

namespace {
constexpr double kDeg = 180 / 3.14159265358979323846;
}

RunFigures::RunFigures(const ProgramMotion& program, const LawTransient& exact, ErrorVariable variable,
                       double settle_deg)
    : program_(program), exact_(&exact), variable_(variable),
      predicted_([&exact, variable](double t) { return error_angle_deg(variable, exact.mu(t)); }), settle_(settle_deg) {}

RunFigures::RunFigures(const ProgramMotion& program, std::function<double(double)> predicted_phi_deg, double settle_deg)
    : program_(program), predicted_(std::move(predicted_phi_deg)), settle_(settle_deg) {}

double RunFigures::phi_deg(const LoopSample& s) const {
  const Eigen::Quaterniond nu = program_.at(s.t).lambda.conjugate() * s.lambda;  // ν* = λ̄°∘λ
  return 2 * std::atan2(nu.vec().norm(), std::abs(nu.w())) * kDeg;
}

double RunFigures::relative_rate(const LoopSample& s) const {
  const ProgramSample p = program_.at(s.t);
  const Eigen::Quaterniond nu = p.lambda.conjugate() * s.lambda;
  return (s.omega_x - rotate_by_conjugate(nu, p.omega_z)).norm();  // |Δω_X|
}

namespace {
enum Figure { phi_figure, rate_figure, torque_figure, mu_figure, deviation_figure, figure_count };
}

void RunFigures::operator()(const LoopInterval& I) {
  const double t0 = I.start().t, t1 = I.end().t;
  // Every figure of a sample at once: one program sample and one exact μ serve them all. The exact
  // transient at the interval's ends (with its rate, for the probes h away: μ_exact ± h μ̇_exact,
  // as accurate as the difference quotient they serve) is evaluated once per time: an interval's
  // start is the previous one's end.
  using Values = std::array<double, figure_count>;
  auto mu_value = [this](const LoopSample& s, const Eigen::Vector4d& mu_exact) {
    const double e = exact_ ? (s.mu - mu_exact).norm() : 0.0;
    return std::isnan(e) ? INFINITY : e;
  };
  // `predicted_out`: the predicted φ the deviation is taken from, for a caller that needs it too.
  auto values_with = [this, &mu_value](const LoopSample& s, const Eigen::Vector4d& mu_exact,
                                       double* predicted_out = nullptr) {
    const ProgramSample p = program_.at(s.t);
    const Eigen::Quaterniond nu = p.lambda.conjugate() * s.lambda;  // ν* = λ̄°∘λ
    const double phi = 2 * std::atan2(nu.vec().norm(), std::abs(nu.w())) * kDeg;
    const double predicted = exact_ ? error_angle_deg(variable_, mu_exact) : predicted_(s.t);
    if (predicted_out) *predicted_out = predicted;
    const double d = std::abs(phi - predicted);
    return Values{phi, (s.omega_x - rotate_by_conjugate(nu, p.omega_z)).norm(), s.torque.norm(),
                  mu_value(s, mu_exact), std::isnan(d) ? INFINITY : d};
  };
  auto exact_at = [this](double t) {
    if (!exact_) return ExactAt{t, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
    if (cached_.t == t && cached_known_) return cached_;
    ExactAt e{t, {}, {}};
    exact_->mu_and_rate(t, e.mu, e.mu_dot);
    return e;
  };
  auto values = [&](const LoopSample& s) {
    return values_with(s, exact_ ? Eigen::Vector4d(exact_->mu(s.t)) : Eigen::Vector4d::Zero());
  };
  const double h = probe_step(t1 - t0);
  const ExactAt e0 = exact_at(t0), e1 = exact_at(t1);
  cached_ = e1, cached_known_ = true;
  // An interval that starts where the previous one ended, on the same right-hand side (the continuous
  // loop between two switches: the same sample), has the previous end's values and rates. Not on a
  // saturated branch: a box limit can switch between two saturated branches with the same sample and
  // a kink in the figures' rates.
  const LoopSample& s0 = I.start();
  const bool continued = intervals_ > 0 && s0.t == last_end_.t && s0.torque == last_end_.torque &&
                         s0.lambda.coeffs() == last_end_.lambda.coeffs() && s0.omega_x == last_end_.omega_x &&
                         s0.s == last_end_.s && s0.omega0 == last_end_.omega0 && !s0.saturated && !last_end_.saturated &&
                         s0.sign == last_end_.sign;
  // A sampled loop's next interval starts at the same body state under a new torque and new
  // controller states: φ, the rate error and the deviation from the prediction are the previous
  // end's (λ on either hemisphere: they depend on ±λ alike, to the bit), the torque and μ are new.
  const bool same_body = intervals_ > 0 && !continued && s0.t == last_end_.t && s0.omega_x == last_end_.omega_x &&
                         (s0.lambda.coeffs() == last_end_.lambda.coeffs() ||
                          s0.lambda.coeffs() == -last_end_.lambda.coeffs());
  Values v0, rate0;
  if (continued) {
    v0 = last_values_, rate0 = last_rates_;
  } else {
    if (same_body) {
      v0 = last_values_;
      v0[torque_figure] = s0.torque.norm(), v0[mu_figure] = mu_value(s0, e0.mu);
    } else {
      v0 = values_with(s0, e0.mu);
    }
    const Values p0 = values_with(I.along(false, h), e0.mu + h * e0.mu_dot);
    for (std::size_t k = 0; k < figure_count; ++k) rate0[k] = (p0[k] - v0[k]) / h;
  }
  double predicted_end = 0;  // the predicted φ at t1, as values_with takes it
  const Values v1 = values_with(I.end(), e1.mu, &predicted_end),
               p1 = values_with(I.along(true, -h), e1.mu - h * e1.mu_dot);
  Values rate1;
  for (std::size_t k = 0; k < figure_count; ++k) rate1[k] = (v1[k] - p1[k]) / h;
  last_end_ = I.end(), last_values_ = v1, last_rates_ = rate1;
  auto ends = [&](Figure k) { return FigureEnds{v0[k], rate0[k], v1[k], rate1[k]}; };
  auto figure = [&values](Figure k) { return SampleFigure([&values, k](const LoopSample& s) { return values(s)[k]; }); };
  const SampleFigure phi = figure(phi_figure);

  if (intervals_ == 0) {
    peak_rate = v0[rate_figure], peak_torque = v0[torque_figure], max_mu_error = v0[mu_figure], max_mu_error_time = t0;
    max_phi_deviation_deg = v0[deviation_figure];
  }
  peak_rate = std::max(peak_rate, interval_maximum(I, figure(rate_figure), ends(rate_figure), peak_rate, 0));
  peak_torque = std::max(peak_torque, interval_maximum(I, figure(torque_figure), ends(torque_figure), peak_torque, 0));
  double at = 0;
  const double m = interval_maximum(I, figure(mu_figure), ends(mu_figure), max_mu_error, mu_resolution, &at);
  if (m > max_mu_error) max_mu_error = m, max_mu_error_time = at;
  max_phi_deviation_deg = std::max(max_phi_deviation_deg, interval_maximum(I, figure(deviation_figure),
                                                                           ends(deviation_figure),
                                                                           max_phi_deviation_deg, phi_resolution_deg));

  // Settling: the last downward crossing of settle_deg, also one that rises and falls back inside
  // the interval (its maximum located when the interpolant comes near the level).
  const FigureEnds e = ends(phi_figure);
  if (intervals_ == 0 && e.f0 <= settle_) settled_ = true, settling_time_ = t0;
  if (e.f1 > settle_) {
    settled_ = false;
  } else if (e.f0 > settle_) {
    settled_ = true, settling_time_ = interval_crossing(I, phi, settle_);
  } else {
    double peak_at = t0;
    if (interval_maximum(I, phi, e, settle_, 0, &peak_at) > settle_)
      settled_ = true, settling_time_ = interval_crossing(I, phi, settle_, peak_at, t1);
  }

  const std::function<double(double)>& predicted = predicted_;
  if (intervals_ == 0) {
    last_predicted_ = exact_ ? error_angle_deg(variable_, e0.mu) : predicted(t0);
    if (last_predicted_ <= settle_) predicted_settled_ = true, predicted_settling_ = t0;
  }
  if (predicted_end > settle_) {
    predicted_settled_ = false;
  } else if (!predicted_settled_) {
    double lo = t0, hi = t1;  // predicted(lo) > settle_ >= predicted(hi)
    for (int i = 0; i < 80 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
      const double mid = 0.5 * (lo + hi);
      (predicted(mid) > settle_ ? lo : hi) = mid;
    }
    predicted_settled_ = true, predicted_settling_ = hi;
  }
  last_predicted_ = predicted_end;

  if (intervals_ > 0 && I.start().sign != last_sign_) ++sign_switches;
  last_sign_ = I.end().sign;

  if (I.saturated()) saturated_time += t1 - t0;
  final_phi_deg = v1[phi_figure], final_rate = v1[rate_figure], end_time = t1;
  ++intervals_;
}

}  // namespace etalon
