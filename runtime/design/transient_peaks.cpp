#include "etalon/runtime/design/transient_peaks.hpp"

#include "etalon/runtime/flight/reference_form.hpp"

#include <Eigen/Eigenvalues>

#include "etalon/runtime/design/gain_design.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace etalon {

namespace {

const DesignScenario& validated(const DesignScenario& scenario) {
  if (!scenario.program) throw std::invalid_argument("design scenario has no program motion");
  require_unit(scenario.initial.lambda, "initial lambda");
  require_finite(scenario.initial.omega_x, "initial omega_x");
  return scenario;
}

// Time scales of μ̈ + p0 μ̇ + q0 μ = 0: slowest decay rate σ and fastest rate.
struct Rates {
  double slow, fast;
};

Rates rates(const ScalarGains& g) {
  const double k = 0.5 * g.p0();
  const double wn = std::sqrt(g.q0());
  switch (g.regime()) {
    case Regime::underdamped: return {k, wn};
    case Regime::critical: return {k, k};
    case Regime::overdamped: {
      const double r = std::sqrt(k * k - g.q0());
      return {g.q0() / (k + r), k + r};  // k − r without cancellation
    }
  }
  return {k, wn};
}

using Figures = ExactTrajectory::Figures;
using Member = double Figures::*;
constexpr std::array<Member, 4> kMembers{&Figures::rate, &Figures::accel, &Figures::torque,
                                         &Figures::body_rate};

}  // namespace

TransientState reconstruct_state(const Law& law, double t, const ProgramSample& program,
                                 const Eigen::Vector4d& mu, const Eigen::Vector4d& mu_dot) {
  const ErrorVariable variable = law.error_variable();
  if (variable != ErrorVariable::N && variable != ErrorVariable::N_star)
    throw std::invalid_argument(std::string("the exact-transient state needs a regular law (error "
                                            "variable N or N*), got ") + law.id());
  require_finite(t, "t");
  require_unit(program.lambda, "program lambda");
  require_finite(program.omega_z, "program omega_z");
  require_finite(program.eps_z, "program eps_z");
  if (!mu.allFinite() || !mu_dot.allFinite())
    throw std::invalid_argument("mu and mu_dot must be finite, got " + format_vector(mu) + ", " +
                                format_vector(mu_dot));
  const Eigen::Vector4d Nv = Eigen::Vector4d(1, 0, 0, 0) + mu;
  const double norm2 = Nv.squaredNorm();  // ‖N‖ = 1/s²
  if (!(norm2 > 1e-200))
    throw std::runtime_error("exact transient passes through N = 0 at t = " + format_number(t) +
                             ": attitude undefined");
  const double s = 1.0 / std::sqrt(norm2);
  const Eigen::Quaterniond N = from_vector4(Nv);
  const Eigen::Quaterniond N_dot = from_vector4(mu_dot);
  const Eigen::Quaterniond nu = from_vector4(s * Nv);  // ν or ν*, unit
  const Eigen::Quaterniond& lp = program.lambda;

  TransientState st{t, program, {}, {}, {}, s, 0.0};
  if (variable == ErrorVariable::N) {
    // 2Ṅ = δΩ_ξ∘N  ⇒  δΩ_ξ = 2 Ṅ∘N̄ / ‖N‖;  ν = λ∘λ̄°  ⇒  λ = ν∘λ°.
    st.lambda = (nu * lp).normalized();
    const Eigen::Vector4d Omega = 2.0 / norm2 * to_vector4(N_dot * N.conjugate());
    st.omega0 = Omega[0];
    st.rate_error = rotate_by_conjugate(st.lambda, Omega.tail<3>());  // δω_X = λ̄∘δω_ξ∘λ
    st.omega_x = st.rate_error + program.omega_z;
  } else {
    // 2Ṅ* = N*∘ΔΩ_X  ⇒  ΔΩ_X = 2 N̄*∘Ṅ* / ‖N*‖;  ν* = λ̄°∘λ  ⇒  λ = λ°∘ν*.
    st.lambda = (lp * nu).normalized();
    const Eigen::Vector4d Omega = 2.0 / norm2 * to_vector4(N.conjugate() * N_dot);
    st.omega0 = Omega[0];
    st.rate_error = Omega.tail<3>();
    st.omega_x = st.rate_error + rotate_by_conjugate(nu, program.omega_z);  // + ν̄*∘ω_Z°∘ν*
  }
  return st;
}

namespace {

LawTransient transient_of(const LawGains& gains, const DesignScenario& scenario) {
  return LawTransient(scenario.law, gains,
                      transient_start(scenario.law, gains, scenario.initial.lambda, scenario.initial.omega_x,
                                      scenario.program->at(0)));
}

// Slowest decay rate and largest rate of the reference form x' = A x for these gains.
Rates rates(const Law& law, const LawGains& g) {
  if (g.structure() == GainStructure::scalar) return rates(g.scalar());
  const Eigen::MatrixXd A = reference_form_system(law, g);
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  double slow = INFINITY, fast = 0;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    slow = std::min(slow, -eigenvalues[i].real());
    fast = std::max(fast, std::abs(eigenvalues[i]));
  }
  if (!(slow > 0))
    throw std::invalid_argument("the reference form's slowest eigenvalue has real part " + format_number(-slow) +
                                " >= 0: no transient to search");
  return {slow, fast};
}

}  // namespace

ExactTrajectory::ExactTrajectory(const ScalarGains& gains, const DesignScenario& scenario)
    : ExactTrajectory(LawGains(gains), scenario) {}

ExactTrajectory::ExactTrajectory(const LawGains& gains, const DesignScenario& scenario)
    : gains_(gains),
      scenario_(validated(scenario)),
      transient_(transient_of(gains, scenario_)) {}

TransientState ExactTrajectory::state(double t) const {
  return reconstruct_state(scenario_.law, t, scenario_.program->at(t), transient_.mu(t),
                           transient_.mu_dot(t));
}

Figures ExactTrajectory::figures(double t) const {
  const TransientState st = state(t);
  const Eigen::Vector3d M = scenario_.disturbance
                                ? require_finite(scenario_.disturbance(t, st.lambda, st.omega_x),
                                                 "external torque M")
                                : Eigen::Vector3d::Zero();
  const LawOutput law = scenario_.law.evaluate(st.lambda, st.omega_x, st.program,
                                               LawStates(st.s, st.omega0), gains_, scenario_.inertia, M);
  return {st.rate_error.norm(), law.eps_x.norm(), law.torque.norm(), st.omega_x.norm()};
}

TransientPeaks transient_peaks(const ScalarGains& gains, const DesignScenario& scenario,
                               const PeakOptions& options) {
  return transient_peaks(LawGains(gains), scenario, options);
}

TransientPeaks transient_peaks(const LawGains& gains, const DesignScenario& scenario,
                               const PeakOptions& options) {
  require_positive(options.decay_exponent, "decay_exponent");
  require_finite(options.min_horizon, "min_horizon");
  require_positive(options.points_per_radian, "points_per_radian");
  if (!(options.max_step > 0))
    throw std::invalid_argument("max_step must be > 0, got " + format_number(options.max_step));
  if (!(options.candidate_fraction > 0 && options.candidate_fraction < 1))
    throw std::invalid_argument("candidate_fraction must lie in (0, 1), got " +
                                format_number(options.candidate_fraction));

  const ExactTrajectory trajectory(gains, scenario);
  const Rates r = rates(scenario.law, gains);
  TransientPeaks out;
  out.horizon = std::max(options.decay_exponent / r.slow, options.min_horizon);
  const double program_rate = std::isfinite(options.max_step) ? 1.0 / options.max_step : 0.0;
  double rate_scale = std::max(r.fast, program_rate);

  std::vector<double> times;
  std::vector<Figures> samples;
  auto sample_grid = [&](double scale) {
    const double wanted = out.horizon * options.points_per_radian * scale;
    if (!(wanted <= static_cast<double>(options.max_samples)))
      throw std::runtime_error("transient peaks would need " + format_number(std::ceil(wanted)) +
                               " samples over the horizon " + format_number(out.horizon) +
                               " s (more than max_samples " +
                               std::to_string(options.max_samples) + ")");
    const std::size_t n = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(wanted)));
    times.resize(n + 1);
    samples.resize(n + 1);
    double body_rate = 0;
    for (std::size_t i = 0; i <= n; ++i) {
      times[i] = out.horizon * static_cast<double>(i) / static_cast<double>(n);
      samples[i] = trajectory.figures(times[i]);
      body_rate = std::max(body_rate, samples[i].body_rate);
    }
    out.step = out.horizon / static_cast<double>(n);
    return body_rate;
  };
  // Second pass when the body turns faster than the first grid resolves.
  const double body_rate = sample_grid(rate_scale);
  if (body_rate > rate_scale) {
    rate_scale = body_rate;
    sample_grid(rate_scale);
  }
  out.samples = times.size();

  std::array<Peak*, 4> peaks{&out.rate, &out.accel, &out.torque, &out.body_rate};
  const std::size_t last = times.size() - 1;
  for (std::size_t q = 0; q < kMembers.size(); ++q) {
    const Member m = kMembers[q];
    double top = 0;
    for (const Figures& f : samples) top = std::max(top, f.*m);
    Peak best;
    for (std::size_t i = 0; i <= last; ++i)
      if (samples[i].*m > best.value) best = {samples[i].*m, times[i]};
    if (top > 0) {
      const double threshold = (1 - options.candidate_fraction) * top;
      for (std::size_t i = 0; i <= last; ++i) {
        const double v = samples[i].*m;
        if (v < threshold) continue;
        if (i > 0 && samples[i - 1].*m > v) continue;
        if (i < last && samples[i + 1].*m > v) continue;
        const double lo = times[i > 0 ? i - 1 : 0];
        const double hi = times[i < last ? i + 1 : last];
        std::uintmax_t iterations = 100;
        const auto found = boost::math::tools::brent_find_minima(
            [&](double t) { return -(trajectory.figures(t).*m); }, lo, hi,
            std::numeric_limits<double>::digits / 2, iterations);
        if (-found.second > best.value) best = {-found.second, found.first};
      }
    }
    *peaks[q] = best;
  }
  return out;
}

}  // namespace etalon
