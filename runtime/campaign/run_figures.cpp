#include "etalon/runtime/campaign/run_figures.hpp"

#include "etalon/runtime/design/settling_time.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/dense_figure.hpp"

#include <algorithm>
#include <cmath>

namespace etalon {

namespace {
constexpr double kDeg = 180 / 3.14159265358979323846;
}

RunFigures::RunFigures(const ProgramMotion& program, const LawTransient& exact, ErrorVariable variable,
                       double settle_deg)
    : program_(program), exact_(exact), variable_(variable), settle_(settle_deg) {}

double RunFigures::phi_deg(const LoopSample& s) const {
  const Eigen::Quaterniond nu = program_.at(s.t).lambda.conjugate() * s.lambda;  // ν* = λ̄°∘λ
  return 2 * std::atan2(nu.vec().norm(), std::abs(nu.w())) * kDeg;
}

double RunFigures::relative_rate(const LoopSample& s) const {
  const ProgramSample p = program_.at(s.t);
  const Eigen::Quaterniond nu = p.lambda.conjugate() * s.lambda;
  return (s.omega_x - rotate_by_conjugate(nu, p.omega_z)).norm();  // |Δω_X|
}

void RunFigures::operator()(const LoopInterval& I) {
  const double t0 = I.start().t, t1 = I.end().t;
  const SampleFigure phi = [this](const LoopSample& s) { return phi_deg(s); };
  const SampleFigure rate = [this](const LoopSample& s) { return relative_rate(s); };
  const SampleFigure torque = [](const LoopSample& s) { return s.torque.norm(); };
  const SampleFigure mu_error = [this](const LoopSample& s) {
    const double e = (s.mu - exact_.mu(s.t)).norm();
    return std::isnan(e) ? INFINITY : e;
  };
  const SampleFigure deviation = [this](const LoopSample& s) {
    const double d = std::abs(phi_deg(s) - error_angle_deg(variable_, exact_.mu(s.t)));
    return std::isnan(d) ? INFINITY : d;
  };
  const double h = probe_step(t1 - t0);
  const LoopSample start_probe = I.along(false, h), end_probe = I.along(true, -h);
  auto ends = [&](const SampleFigure& f) { return figure_ends(I, f, start_probe, end_probe, h); };

  if (intervals_ == 0) {
    const LoopSample& s = I.start();
    peak_rate = rate(s), peak_torque = torque(s), max_mu_error = mu_error(s), max_mu_error_time = s.t;
    max_phi_deviation_deg = deviation(s);
  }
  peak_rate = std::max(peak_rate, interval_maximum(I, rate, ends(rate), peak_rate, 0));
  peak_torque = std::max(peak_torque, interval_maximum(I, torque, ends(torque), peak_torque, 0));
  double at = 0;
  const double m = interval_maximum(I, mu_error, ends(mu_error), max_mu_error, mu_resolution, &at);
  if (m > max_mu_error) max_mu_error = m, max_mu_error_time = at;
  max_phi_deviation_deg =
      std::max(max_phi_deviation_deg,
               interval_maximum(I, deviation, ends(deviation), max_phi_deviation_deg, phi_resolution_deg));

  // Settling: the last downward crossing of settle_deg, also one that rises and falls back inside
  // the interval (its maximum located when the interpolant comes near the level).
  const FigureEnds e = ends(phi);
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

  auto predicted = [this](double t) { return error_angle_deg(variable_, exact_.mu(t)); };
  if (intervals_ == 0) {
    last_predicted_ = predicted(t0);
    if (last_predicted_ <= settle_) predicted_settled_ = true, predicted_settling_ = t0;
  }
  const double p1 = predicted(t1);
  if (p1 > settle_) {
    predicted_settled_ = false;
  } else if (!predicted_settled_) {
    double lo = t0, hi = t1;  // predicted(lo) > settle_ >= predicted(hi)
    for (int i = 0; i < 80 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
      const double mid = 0.5 * (lo + hi);
      (predicted(mid) > settle_ ? lo : hi) = mid;
    }
    predicted_settled_ = true, predicted_settling_ = hi;
  }
  last_predicted_ = p1;

  if (I.saturated()) saturated_time += t1 - t0;
  final_phi_deg = e.f1, final_rate = rate(I.end()), end_time = t1;
  ++intervals_;
}

}  // namespace etalon
