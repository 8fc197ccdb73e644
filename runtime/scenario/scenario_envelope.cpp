#include "etalon/runtime/scenario/scenario_envelope.hpp"

#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace etalon {

double reference_rate(const Law& law, const LawGains& gains) {
  const Eigen::MatrixXd A = reference_form_system(law, gains);
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

double program_peak_rate(const ProgramMotion& program, double duration) {
  double peak = 0;
  constexpr int grid = 1000;
  for (int k = 0; k <= grid; ++k) {
    const double w = program.at(duration * k / grid).omega_z.norm();
    peak = std::isnan(w) ? INFINITY : std::max(peak, w);
  }
  return peak;
}

std::string inertia_problem(const InertiaTensor& inertia) {
  const Eigen::Vector3d& I = inertia.principal_moments();
  if (I[0] >= envelope::min_moment && I[2] <= envelope::max_moment) return "";
  return "principal moments " + format_vector(I) + " kg m^2 outside the envelope [" +
         format_number(envelope::min_moment) + ", " + format_number(envelope::max_moment) + "] kg m^2";
}

WorkEstimate estimate_work(double duration, double output_interval, double rate_hz, double fastest) {
  WorkEstimate w;
  w.output_samples = std::floor(duration / output_interval) + 1;
  w.controller_steps = rate_hz > 0 ? std::floor(duration * rate_hz) + 1 : 0;
  w.integrator_steps = duration * fastest / envelope::phase_per_step;
  const double kept = rate_hz > 0 ? w.controller_steps : w.output_samples;
  w.memory_bytes = kept * (sizeof(LoopSample) + sizeof(Eigen::Vector4d));
  return w;
}

void require_within_budget(const WorkEstimate& w, double duration, double fastest,
                           const std::string& duration_key, const std::string& interval_key,
                           const std::string& rate_key,
                           const std::function<void(const std::string&, const std::string&)>& fail) {
  const auto n = [](double x) { return format_number(x); };
  const std::string memory = " (" + n(std::ceil(w.memory_bytes / 1048576)) + " MiB kept)";
  if (!(w.output_samples <= envelope::max_output_samples))
    fail(interval_key, "gives " + n(w.output_samples) + " output rows over " + n(duration) +
                           " s, beyond the work budget of " + n(envelope::max_output_samples) + " rows" + memory);
  if (!(w.controller_steps <= envelope::max_controller_steps))
    fail(rate_key, "gives " + n(w.controller_steps) + " controller steps over " + n(duration) +
                       " s, beyond the work budget of " + n(envelope::max_controller_steps) + " steps" + memory);
  if (!(w.integrator_steps <= envelope::max_integrator_steps))
    fail(duration_key, n(duration) + " s at the loop's fastest rate " + n(fastest) +
                           " rad/s (reference form, body and program) needs an estimated " +
                           n(std::ceil(w.integrator_steps)) + " integrator steps (" +
                           n(envelope::phase_per_step) + " rad a step), beyond the work budget of " +
                           n(envelope::max_integrator_steps) + " steps");
}

}  // namespace etalon
