#include "verify/simbody_closed_loop.hpp"

#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "verify/simbody_frames.hpp"

#include <Simbody.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace etalon {

const char* to_string(SimbodyIntegrator integrator) {
  switch (integrator) {
    case SimbodyIntegrator::runge_kutta_merson: return "RungeKuttaMerson";
    case SimbodyIntegrator::runge_kutta_feldberg: return "RungeKuttaFeldberg";
    case SimbodyIntegrator::cpodes: return "CPodes";
  }
  return "unknown";
}

namespace {

namespace sf = simbody_frames;

// The Simbody model. Force elements hold a reference to it; it outlives every integration.
class Model {
 public:
  explicit Model(const ClosedLoopConfig& config);

  ClosedLoopSample sample(const SimTK::State& state) const;  // state realized to Velocity
  LawOutput law(const SimTK::State& state) const;
  LawOutput evaluate(double t, const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                     const ProgramSample& program, const LawStates& z, const Eigen::Vector3d& M) const;
  Eigen::Vector3d disturbance(const SimTK::State& state) const;
  SimTK::State initial_state();

  const ClosedLoopConfig& config;
  const InertiaTensor inertia;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free body;
  mutable SimTK::ZIndex z_first;  // s at z_first, ω0 at z_first + 1 (force subsystem's z)

 private:
  double s(const SimTK::State& state) const { return forces.getZ(state)[z_first]; }
  double omega0(const SimTK::State& state) const { return forces.getZ(state)[z_first + 1]; }
  LawStates states(const SimTK::State& state) const { return LawStates(s(state), omega0(state)); }
};

// U_X of the generated law, and (ṡ, ω̇0) of the controller states it owns.
class ControlForce final : public SimTK::Force::Custom::Implementation {
 public:
  explicit ControlForce(const Model& model) : model_(model) {}

  void realizeTopology(SimTK::State& state) const override {
    SimTK::Vector z0(2);
    // A law without states keeps both at zero (their rates are zero).
    const bool regular = model_.config.law && model_.config.law->state_count() == 2;
    z0[0] = regular ? model_.config.s0 : 0.0;
    z0[1] = regular ? model_.config.omega00 : 0.0;
    model_.z_first = model_.forces.allocateZ(state, z0);
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const Eigen::Vector3d U = model_.law(state).torque;
    if (model_.config.torque_axes == TorqueAxes::body)
      sf::apply_body_axes_torque(model_.body, state, U, bodyForces);
    else  // the negative control: U_X's components taken as a ground-axes torque
      model_.body.applyBodyTorque(state, sf::to_simtk(U), bodyForces);
  }

  // zdot belongs to the Acceleration stage (as Measure::Integrate does it); the law depends on
  // time, q, u and z only, so re-evaluating it here gives the same values calcForce used.
  void realizeAcceleration(const SimTK::State& state) const override {
    const LawOutput out = model_.law(state);
    SimTK::Vector& zdot = model_.forces.updZDot(state);
    zdot[model_.z_first] = out.state_rate[0];   // both zero for a law without states
    zdot[model_.z_first + 1] = out.state_rate[1];
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const Model& model_;
};

// An external torque given in body axes, applied to the body in ground axes.
class DisturbanceForce final : public SimTK::Force::Custom::Implementation {
 public:
  DisturbanceForce(const Model& model, const ExternalTorque& torque)
      : model_(model), torque_(torque) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const Eigen::Vector3d M = torque_(state.getTime(), sf::attitude(model_.body, state),
                                      sf::body_rate_in_body_axes(model_.body, state));
    sf::apply_body_axes_torque(model_.body, state, M, bodyForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const Model& model_;
  const ExternalTorque& torque_;
};

Model::Model(const ClosedLoopConfig& c) : config(c), inertia(c.inertia) {
  matter.setShowDefaultGeometry(false);
  const SimTK::Body::Rigid info(
      SimTK::MassProperties(c.mass, SimTK::Vec3(0), sf::to_simbody_inertia(inertia.matrix())));
  body = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), info, SimTK::Transform());
  // No gravity force is added: the system is gravity-free.
  SimTK::Force::Custom(forces, new ControlForce(*this));
  if (c.disturbance) SimTK::Force::Custom(forces, new DisturbanceForce(*this, c.disturbance));
  if (c.unmodelled_disturbance)
    SimTK::Force::Custom(forces, new DisturbanceForce(*this, c.unmodelled_disturbance));
  system.realizeTopology();
}

SimTK::State Model::initial_state() {
  SimTK::State state = system.getDefaultState();
  // The run starts on λ°(0)'s hemisphere, as the onboard controller and the runtime loops do.
  sf::set_attitude_and_rate(body, state, start_attitude(config), config.omega_x0);
  return state;
}

Eigen::Vector3d Model::disturbance(const SimTK::State& state) const {
  if (!config.disturbance) return Eigen::Vector3d::Zero();
  return config.disturbance(state.getTime(), sf::attitude(body, state),
                                sf::body_rate_in_body_axes(body, state));
}

LawOutput Model::law(const SimTK::State& state) const {
  const double t = state.getTime();
  const Eigen::Quaterniond lambda = sf::attitude(body, state);
  const Eigen::Vector3d omega_x = sf::body_rate_in_body_axes(body, state);
  const Eigen::Vector3d M =
      config.disturbance ? config.disturbance(t, lambda, omega_x) : Eigen::Vector3d::Zero();
  return evaluate(t, lambda, omega_x, config.program->at(t), states(state), M);
}

LawOutput Model::evaluate(double t, const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                          const ProgramSample& program, const LawStates& z, const Eigen::Vector3d& M) const {
  return applied_law(config, inertia, t, lambda, omega_x, program, z, M);
}

ClosedLoopSample Model::sample(const SimTK::State& state) const {
  ClosedLoopSample out;
  out.t = state.getTime();
  out.lambda = sf::attitude(body, state);
  out.omega_x = sf::body_rate_in_body_axes(body, state);
  out.s = s(state);
  out.omega0 = omega0(state);
  out.program = config.program->at(out.t);
  out.disturbance = disturbance(state);
  out.law = evaluate(out.t, out.lambda, out.omega_x, out.program, states(state), out.disturbance);
  if (state.getSystemStage() >= SimTK::Stage::Acceleration) {
    out.omega_x_dot = sf::body_acceleration_in_body_axes(body, state);
    const SimTK::Vector& zdot = forces.getZDot(state);
    out.z_dot = Eigen::Vector2d(zdot[z_first], zdot[z_first + 1]);
  } else {
    out.omega_x_dot.setConstant(std::numeric_limits<double>::quiet_NaN());
    out.z_dot.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

std::unique_ptr<SimTK::Integrator> make_integrator(const ClosedLoopConfig& c,
                                                   const SimTK::System& system) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (c.integrator) {
    case SimbodyIntegrator::runge_kutta_merson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case SimbodyIntegrator::runge_kutta_feldberg:
      integ = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
      break;
    case SimbodyIntegrator::cpodes:
      integ = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                        SimTK::CPodes::Newton);
      break;
  }
  if (!integ) throw std::invalid_argument("closed loop: unknown integrator");
  integ->setAccuracy(c.accuracy);
  integ->setConstraintTolerance(c.accuracy);
  integ->setAllowInterpolation(false);     // output times are stepped to, not interpolated
  integ->setReturnEveryInternalStep(c.report_internal_steps);  // the observer sees every accepted step
  integ->setInternalStepLimit(0);          // no limit on steps per stepTo()
  return integ;
}

}  // namespace

ClosedLoopStats run_closed_loop(const ClosedLoopConfig& config, const ClosedLoopObserver& observer) {
  require_valid_closed_loop(config);
  Model model(config);
  SimTK::State state = model.initial_state();
  std::unique_ptr<SimTK::Integrator> integ = make_integrator(config, model.system);

  const auto start = std::chrono::steady_clock::now();
  integ->initialize(state);
  auto report = [&](bool at_output) {
    if (!observer) return;
    const SimTK::State& current = integ->getState();
    if (current.getSystemStage() >= SimTK::Stage::Acceleration) {
      observer(model.sample(current), at_output);
    } else {  // e.g. at report times: realize a copy so the sample carries ω̇_X and ż too
      SimTK::State copy = current;
      model.system.realize(copy, SimTK::Stage::Acceleration);
      observer(model.sample(copy), at_output);
    }
  };
  report(true);
  long k = 1;
  auto output_time = [&](long i) { return std::min(config.duration, i * config.output_interval); };
  for (;;) {
    const double next = output_time(k);
    const SimTK::Integrator::SuccessfulStepStatus status = integ->stepTo(next);
    const bool end = status == SimTK::Integrator::EndOfSimulation;
    const bool at_output = end || status == SimTK::Integrator::ReachedReportTime;
    report(at_output);
    if (end || (at_output && next >= config.duration)) break;
    if (at_output) ++k;
  }
  const auto stop = std::chrono::steady_clock::now();

  ClosedLoopStats stats;
  stats.steps = integ->getNumStepsTaken();
  stats.attempts = integ->getNumStepsAttempted();
  stats.realizations = integ->getNumRealizations();
  stats.wall_s = std::chrono::duration<double>(stop - start).count();
  stats.final_time = integ->getTime();
  return stats;
}

}  // namespace etalon
