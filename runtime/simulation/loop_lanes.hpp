// The continuous closed loop's right-hand side and Runge–Kutta stage sums over lanes (the runs of a
// lockstep group, closed_loop.cpp), in columns: field f of lane l is column[f][l]. Every function
// performs the double operations of the scalar loop in the same order (Eigen's as it evaluates
// the plant, rigid_body.cpp; Law::evaluate's front end; Boost.Odeint's stage sums), so a lane is
// the scalar loop to the bit; test_runtime_lockstep shows it. Internal to the simulation library;
// standard headers only, as a unit compiled for one instruction set must share no inline code.
#pragma once

#include <cstddef>

namespace etalon {

enum class InstructionSet;  // kernel_lanes.hpp (standard headers only here: the per-set units include this)

inline constexpr std::size_t loop_lanes = 16;  // columns' length: the lanes of one pass
using LaneState = double[9][loop_lanes];        // a loop's state over the lanes: λ (raw), ω_X, s, ω0

// What the front end reads: the state, the program sample, M_X and J of the law's model.
struct LaneFront {
  const double (*x)[loop_lanes];           // 9: λ (raw), ω_X, s, ω0
  const double (*lambda)[loop_lanes];      // 4: λ normalized (normalize())
  const double (*program)[loop_lanes];     // 10: λ° (4), ω_Z° (3), ε_Z° (3)
  const double (*M)[loop_lanes];           // 3
  const double (*J)[loop_lanes];           // 6, InertiaTensor::packed()
  const double* margin;                    // a singular law's |ν0| margin
  double unit_slack;                       // | ‖q‖² − 1 | a quaternion surely unit stays within (Law's)
  bool regular;                            // the law has the states s, ω0 (s > 0 checked)
  bool singular;                           // the law divides by ν0 (its margin checked)
};

// What the plant's rates read: the state, the kernel's outputs, the delivered torque, M on the plant
// and the plant's J, J⁻¹ (column-major, Eigen's storage).
struct LaneBack {
  const double (*x)[loop_lanes];       // 9
  const double (*out)[loop_lanes];     // 8: ε_X, U_X, state rates (LawOutputs)
  const double (*torque)[loop_lanes];  // 3: the actuators' share of U_X
  const double (*M_plant)[loop_lanes]; // 3
  const double (*J)[loop_lanes];       // 9
  const double (*J_inverse)[loop_lanes];  // 9
  bool regular;
};

struct LoopLaneFunctions {
  // λ = x[0..3] / ‖x[0..3]‖ (Eigen's normalized()); finite[l] = 1 when x's nine values surely are.
  void (*normalize)(std::size_t n, const double (*x)[loop_lanes], double (*lambda)[loop_lanes], double* finite);
  // The law kernel's 26 input columns (as Law::evaluate forms them); ok[l] = 1 when every check of
  // Law::evaluate surely passes (the gains' structure aside).
  void (*inputs)(std::size_t n, const LaneFront& f, double (*in)[loop_lanes], double* ok);
  // ẋ (9 columns): (5.1), Euler's equations, the state rates; ok[l] = 1 when the kernel's outputs
  // are finite.
  void (*rates)(std::size_t n, const LaneBack& b, double (*xdot)[loop_lanes], double* ok);
  // y = 1·x + Σ_{m<count} (coef[m]·dt) k[m] (x null: without the 1·x term), left to right, 9 columns.
  void (*combine)(std::size_t n, const double (*x)[loop_lanes], const double* dt, const double* coef, std::size_t count,
                  const double (*const* k)[loop_lanes], double (*y)[loop_lanes]);
};

const LoopLaneFunctions& loop_lane_functions(InstructionSet set);

}  // namespace etalon
