#include "verify/closed_loop.hpp"

#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <stdexcept>
#include <string>

namespace etalon {

const char* to_string(TorqueAxes axes) {
  switch (axes) {
    case TorqueAxes::body: return "body";
    case TorqueAxes::ground: return "ground";
  }
  return "unknown";
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("closed loop: " + what);
}

}  // namespace

// Every check names the bad value (runtime/require.hpp).
void require_valid_closed_loop(const ClosedLoopConfig& c) {
  require(c.program != nullptr, "no program motion");
  require(c.law.has_value() != static_cast<bool>(c.control), c.control ? "both a law and a control" : "no law");
  require_unit(c.lambda0, "closed loop lambda0");
  require_finite(c.omega_x0, "closed loop omega_x0");
  require_positive(c.mass, "closed loop mass");
  require_positive(c.duration, "closed loop duration");
  require_positive(c.output_interval, "closed loop output_interval");
  require(require_positive(c.accuracy, "closed loop accuracy") < 1,
          "accuracy must be < 1, got " + format_number(c.accuracy));
  require_positive(c.timestep, "closed loop timestep");
  if (c.control) return;
  if (c.law->state_count() == 2) {
    require_positive(c.s0, "closed loop s0");
    require_finite(c.omega00, "closed loop omega00");
  }
  if (c.gains.structure() != c.law->gain_structure())
    throw std::invalid_argument(std::string("closed loop: law ") + c.law->id() + " takes " +
                                to_string(c.law->gain_structure()) + " gains, got " + c.gains.describe());
  if (c.applied_gains && c.applied_gains->structure() != c.law->gain_structure())
    throw std::invalid_argument(std::string("closed loop: law ") + c.law->id() + " takes " +
                                to_string(c.law->gain_structure()) + " gains, applied gains are " +
                                c.applied_gains->describe());
  require_stable_gains(*c.law, c.gains);
}

LawOutput applied_law(const ClosedLoopConfig& config, const InertiaTensor& inertia, double t,
                      const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                      const ProgramSample& program, const LawStates& z, const Eigen::Vector3d& M) {
  if (!config.control)
    return config.law->evaluate(lambda, omega_x, program, z, config.applied_gains.value_or(config.gains), inertia, M);
  LawOutput out;
  out.torque = config.control(t, lambda, omega_x, program, M);
  // Euler's equations, J ω̇ + ω × J ω = U + M.
  out.eps_x = inertia.inverse() * (out.torque + M - omega_x.cross(inertia.matrix() * omega_x));
  out.state_rate.setZero();
  return out;
}

Eigen::Quaterniond start_attitude(const ClosedLoopConfig& config) {
  const Eigen::Quaterniond lambda0 = config.lambda0.normalized();
  if (config.control) return lambda0;
  return in_hemisphere_of(lambda0, config.program->at(0.0).lambda);
}

}  // namespace etalon
