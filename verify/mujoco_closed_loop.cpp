#include "verify/mujoco_closed_loop.hpp"

#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "verify/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

// The loop a thread is running: what the callbacks read and write.
struct Running {
  explicit Running(const ClosedLoopConfig& c) : config(c), inertia(c.inertia) {}
  const ClosedLoopConfig& config;
  const InertiaTensor inertia;
  // The last evaluation (the state MuJoCo last realized): the sample after mj_forward is this one.
  ProgramSample program;
  Eigen::Vector3d disturbance = Eigen::Vector3d::Zero();
  LawOutput law{};
  Eigen::Vector2d state_rate = Eigen::Vector2d::Zero();  // (ṡ, ω̇0) for the activation callback
  std::exception_ptr error;  // the law's refusal inside a callback, rethrown after MuJoCo returns
  std::string warning;       // MuJoCo's first warning during the run
  long evaluations = 0;
};

thread_local Running* running = nullptr;
mjfGeneric previous_control = nullptr;
mjfAct previous_act_dyn = nullptr;
void (*previous_warning)(const char*) = nullptr;

constexpr int kBody = 1;  // body 0 is the world

Eigen::Quaterniond attitude(const mjData* d) {
  return Eigen::Quaterniond(d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]).normalized();
}
Eigen::Vector3d body_rate(const mjData* d) { return {d->qvel[3], d->qvel[4], d->qvel[5]}; }

// mjcb_control: at every stage, after positions and velocities, before actuation and accelerations.
// No exception crosses MuJoCo's C frames: a refusal is kept and the forces are left zero.
void control(const mjModel* m, mjData* d) {
  Running* r = running;
  if (!r) {
    if (previous_control) previous_control(m, d);
    return;
  }
  mju_zero(d->qfrc_applied, m->nv);
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  r->state_rate.setZero();
  if (r->error) return;
  try {
    ++r->evaluations;
    const ClosedLoopConfig& c = r->config;
    const double t = d->time;
    const Eigen::Quaterniond lambda = attitude(d);
    const Eigen::Vector3d omega_x = body_rate(d);
    r->program = c.program->at(t);
    r->disturbance = c.disturbance ? c.disturbance(t, lambda, omega_x) : Eigen::Vector3d::Zero();
    r->law = applied_law(c, r->inertia, t, lambda, omega_x, r->program, LawStates(d->act[0], d->act[1]),
                         r->disturbance);
    Eigen::Vector3d body_axes = r->disturbance;
    if (c.unmodelled_disturbance) body_axes += c.unmodelled_disturbance(t, lambda, omega_x);
    if (c.torque_axes == TorqueAxes::body) {
      body_axes += r->law.torque;
    } else {  // the negative control: U_X's components as a world-axes torque
      for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * kBody + 3 + i] = r->law.torque[i];
    }
    // The free joint's rotational dofs are ω_X, so their generalized force is the body-axes torque.
    for (int i = 0; i < 3; ++i) d->qfrc_applied[3 + i] = body_axes[i];
    r->state_rate = r->law.state_rate;
  } catch (...) {
    r->error = std::current_exception();
  }
}

// mjcb_act_dyn: the activations' rates are the law's (ṡ, ω̇0) at this stage.
mjtNum activation_rate(const mjModel* m, const mjData* d, int id) {
  Running* r = running;
  if (!r) return previous_act_dyn ? previous_act_dyn(m, d, id) : 0;
  return id >= 0 && id < 2 ? r->state_rate[id] : 0;
}

void warning(const char* message) {
  Running* r = running;
  if (!r) {
    if (previous_warning) previous_warning(message);
    return;
  }
  if (r->warning.empty()) r->warning = message;
}

void install_callbacks() {
  static std::once_flag once;
  std::call_once(once, [] {
    previous_control = mjcb_control;
    previous_act_dyn = mjcb_act_dyn;
    previous_warning = mju_user_warning;
    mjcb_control = control;
    mjcb_act_dyn = activation_rate;
    mju_user_warning = warning;
  });
}

struct DataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};

// This thread's loop for the callbacks while it lives.
class Activation {
 public:
  explicit Activation(Running* r) : previous_(running) { running = r; }
  ~Activation() { running = previous_; }
  Activation(const Activation&) = delete;
  Activation& operator=(const Activation&) = delete;

 private:
  Running* previous_;
};

std::string at_time(double t) { return " at t = " + format_number(t) + " s"; }

// After MuJoCo returns: the law's refusal as thrown, then a state outside the finite numbers.
void require_finite_state(const mjModel* m, const mjData* d, Running& r) {
  if (r.error) std::rethrow_exception(r.error);
  auto bad = [&](const mjtNum* x, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(x[i])) return i;
    return -1;
  };
  const std::pair<const char*, int> checks[] = {{"lambda", bad(d->qpos + 3, 4)}, {"omega_x", bad(d->qvel + 3, 3)},
                                                {"s, omega0", bad(d->act, m->na)},
                                                {"omega_x_dot", bad(d->qacc + 3, 3)}};
  for (const auto& [state, index] : checks)
    if (index >= 0)
      throw std::runtime_error("closed loop on MuJoCo: " + std::string(state) + " left the finite numbers" +
                               at_time(d->time));
  for (int w = 0; w < mjNWARNING; ++w)
    if (d->warning[w].number > 0)
      throw std::runtime_error("closed loop on MuJoCo: MuJoCo warning " + std::to_string(w) + " (" +
                               (r.warning.empty() ? std::string("no message") : r.warning) + ")" + at_time(d->time));
}

ClosedLoopSample sample_of(const mjData* d, const Running& r) {
  ClosedLoopSample out;
  out.t = d->time;
  out.lambda = attitude(d);
  out.omega_x = body_rate(d);
  out.s = d->act[0];
  out.omega0 = d->act[1];
  out.program = r.program;
  out.disturbance = r.disturbance;
  out.law = r.law;
  out.omega_x_dot = Eigen::Vector3d(d->qacc[3], d->qacc[4], d->qacc[5]);
  out.z_dot = Eigen::Vector2d(d->act_dot[0], d->act_dot[1]);
  return out;
}

// Equal steps of at most `longest` over `span` (a whole number of them: the span's end is stepped to).
long steps_over(double span, double longest) {
  return std::max(1L, static_cast<long>(std::ceil(span / longest * (1 - 1e-12))));
}

}  // namespace

std::string mujoco_integration(const ClosedLoopConfig& config) {
  const double h = config.output_interval / static_cast<double>(steps_over(config.output_interval, config.timestep));
  char text[64];
  std::snprintf(text, sizeof text, "RK4, h = %.6g s", h);
  return text;
}

ClosedLoopStats run_mujoco_closed_loop(const ClosedLoopConfig& config, const ClosedLoopObserver& observer) {
  require_valid_closed_loop(config);
  const MujocoModel model = compile_mujoco_body(config.inertia, config.mass, config.timestep);
  install_callbacks();
  if (mjcb_control != control || mjcb_act_dyn != activation_rate)
    throw std::runtime_error("closed loop on MuJoCo: mjcb_control or mjcb_act_dyn was replaced after etalon "
                             "installed its own; the body would fly without the law");
  mjModel* m = model.get();
  const std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  if (!data) throw std::runtime_error("MuJoCo: cannot allocate the model's data");
  mjData* d = data.get();

  const Eigen::Quaterniond lambda0 = start_attitude(config);
  d->qpos[3] = lambda0.w(), d->qpos[4] = lambda0.x(), d->qpos[5] = lambda0.y(), d->qpos[6] = lambda0.z();
  for (int i = 0; i < 3; ++i) d->qvel[3 + i] = config.omega_x0[i];
  const bool regular = config.law && config.law->state_count() == 2;
  d->act[0] = regular ? config.s0 : 0.0;  // a law without states keeps both at zero
  d->act[1] = regular ? config.omega00 : 0.0;
  d->time = 0;

  Running r(config);
  const Activation active(&r);
  ClosedLoopStats stats;
  const auto start = std::chrono::steady_clock::now();
  auto forward = [&] {
    mj_forward(m, d);
    require_finite_state(m, d, r);
  };
  auto report = [&](bool at_output) {
    if (observer && (at_output || config.report_internal_steps)) observer(sample_of(d, r), at_output);
  };
  forward();
  report(true);
  double t0 = 0;
  for (long k = 1;; ++k) {
    const double next = std::min(config.duration, k * config.output_interval);
    const long n = steps_over(next - t0, config.timestep);
    m->opt.timestep = (next - t0) / static_cast<double>(n);
    for (long j = 1; j <= n; ++j) {
      mj_RungeKutta(m, d, 4);  // stage 1 is the mj_forward just made, stages 2-4 call back
      if (r.error) std::rethrow_exception(r.error);
      d->time = j == n ? next : t0 + static_cast<double>(j) * m->opt.timestep;  // no drift of the sum
      ++stats.steps;
      forward();
      report(j == n);
    }
    if (next >= config.duration) break;
    t0 = next;
  }
  const auto stop = std::chrono::steady_clock::now();
  stats.attempts = stats.steps;
  stats.realizations = r.evaluations;
  stats.wall_s = std::chrono::duration<double>(stop - start).count();
  stats.final_time = d->time;
  return stats;
}

}  // namespace etalon
