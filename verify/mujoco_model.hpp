#pragma once
// The body as MuJoCo sees it: one free joint, the full inertia tensor J about the mass centre at the
// body origin (`fullinertia`: MuJoCo's compiler finds the principal axes itself), no geometry, no
// gravity, the RK4 integrator; two user-dynamics actuators of zero gear whose activations carry
// the controller states (s, ω0), so MuJoCo's integrator advances body and controller together.
//
// Conventions (docs/crosscheck.md): qpos = (x, y, z, w, x, y, z), the quaternion scalar first and
// the attitude of the body in the world, so λ = qpos[3..6]; qvel[3..5] is ω_X, body axes;
// qfrc_applied[3..5] is a body-axes torque; xfrc_applied's torque is in world axes.
#include <Eigen/Core>

#include <memory>
#include <string>

struct mjModel_;

namespace etalon {

// The MJCF text of the body (numbers with 17 significant digits, so J reaches MuJoCo exactly).
// std::invalid_argument naming a non-positive mass or timestep.
std::string mujoco_body_mjcf(const Eigen::Matrix3d& inertia, double mass, double timestep);

struct MujocoModelDeleter {
  void operator()(mjModel_* model) const noexcept;
};
using MujocoModel = std::unique_ptr<mjModel_, MujocoModelDeleter>;

// Compiles mujoco_body_mjcf from memory (MuJoCo's virtual file system; nothing is read or written
// on disk). std::invalid_argument with MuJoCo's message when it refuses the body (an inertia
// outside its envelope: not positive definite, or against the triangle inequality).
MujocoModel compile_mujoco_body(const Eigen::Matrix3d& inertia, double mass, double timestep);

// The inertia tensor of the compiled model, body axes: R(iquat) diag(body_inertia) R(iquat)ᵀ, the
// plant MuJoCo integrates (its eigen-decomposition of J is iterative, so this differs from J in
// the last digits; docs/crosscheck.md gives the figure).
Eigen::Matrix3d compiled_inertia(const mjModel_& model);

// "MuJoCo 2.2.2" (the library's own version string).
std::string mujoco_version();

}  // namespace etalon
