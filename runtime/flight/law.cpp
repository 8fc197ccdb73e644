#include "etalon/runtime/flight/law.hpp"

#include "etalon/generated/catalogue.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace etalon {

namespace {

// q/‖q‖ for a q that passed require_unit (|‖q‖ − 1| ≤ 1e-9): one Newton step of 1/√(q·q) from 1,
// whose error 3/8 (q·q − 1)² < 2e-18 is below rounding, without a square root or a division.
void store_normalized(const Eigen::Quaterniond& q, double out[4]) {
  const double n = 1.5 - 0.5 * q.squaredNorm();
  out[0] = q.w() * n;
  out[1] = q.x() * n;
  out[2] = q.y() * n;
  out[3] = q.z() * n;
}

void store(const Eigen::Vector3d& v, double out[3]) {
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}

// The kernel's inputs; the quaternions, already checked unit, enter normalized.
generated::LawInputs inputs(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                            const ProgramSample& program, const Eigen::Vector3d& M) {
  generated::LawInputs in;
  store_normalized(lambda, in.lambda);
  store_normalized(program.lambda, in.lambda_p);
  store(omega_x, in.omega_x);
  store(program.omega_z, in.omega_z);
  store(program.eps_z, in.eps_z);
  store(M, in.M);
  return in;
}

// The kernel stores its outputs one double at a time; a paired (16-byte) load of two of them, which
// the compiler would otherwise emit, cannot be forwarded from those stores and waits until they
// reach the cache (a third of the front end's time in `etalon bench`). Volatile reads stay scalar.
template <int N>
Eigen::Matrix<double, N, 1> scalar_loads(const double* p) {
  const volatile double* q = p;
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = q[i];
  return v;
}

template <class V>
void require_finite_output(const V& v, const char* name, const Law& law) {
  if (!v.allFinite())
    throw std::runtime_error(std::string("law ") + law.equations() + " returned non-finite " + name +
                             " " + format_vector(v));
}

// One test for many values without a branch per value: a sum of squares is finite only if every
// entry is (NaN and ±∞ propagate). Finite entries beyond ~1e154 overflow it and fail the test too;
// the per-value checks that follow a failed test accept them.
template <class... V>
bool surely_finite(const V&... v) {
  return (v.squaredNorm() + ...) <= std::numeric_limits<double>::max();
}

// |‖q‖ − 1| ≤ |‖q‖² − 1|, so this accepts only quaternions require_unit accepts (half its
// tolerance covers rounding) without its square root; require_unit decides the rest. A q it
// accepts is finite.
bool surely_unit(const Eigen::Quaterniond& q) {
  return std::abs(q.squaredNorm() - 1.0) <= 0.5 * unit_quaternion_tolerance;
}

}  // namespace

const char* to_string(ErrorVariable variable) {
  switch (variable) {
    case ErrorVariable::nu_v: return "nu_v";
    case ErrorVariable::theta_xi: return "theta_xi";
    case ErrorVariable::nu_star_v: return "nu_star_v";
    case ErrorVariable::theta_x: return "theta_x";
    case ErrorVariable::N: return "N";
    case ErrorVariable::N_star: return "N_star";
  }
  return "unknown";
}

Law Law::find(const std::string& key) {
  std::string known;
  for (const auto& entry : generated::catalogue) {
    if (key == entry.id || key == entry.equations) return Law(entry);
    known += (known.empty() ? "" : ", ") + std::string(entry.id);
  }
  throw std::invalid_argument("unknown law '" + key + "' (the catalogue has " + known + ")");
}

std::vector<Law> Law::catalogue() {
  std::vector<Law> out;
  for (const auto& entry : generated::catalogue) out.emplace_back(entry);
  return out;
}

Law Law::with_singularity_margin(double margin) const {
  if (!(std::isfinite(margin) && margin >= 0 && margin < 1))
    throw std::invalid_argument(std::string("singularity margin of law ") + id() +
                                " must be finite and in [0, 1), got " + format_number(margin));
  Law out = *this;
  out.margin_ = margin;
  return out;
}

LawStates Law::initial_states() const {
  return state_count() == 2 ? LawStates(1.0, 0.0) : LawStates::Zero();
}

// Every check of require_inputs, decided without a branch per value or a message: true only for
// inputs require_inputs accepts. The usual call passes it and skips require_inputs.
inline bool Law::surely_valid(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                              const ProgramSample& program, const LawStates& states,
                              const LawGains& gains) const {
  bool ok = surely_finite(omega_x, program.omega_z, program.eps_z, states);
  ok &= surely_unit(lambda) & surely_unit(program.lambda);
  ok &= gains.structure() == gain_structure();
  if (state_count() == 2) ok &= states[0] > 0;
  if (singular_at_180()) ok &= std::abs(program.lambda.dot(lambda)) >= margin_;
  return ok;
}

void Law::require_inputs(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                         const ProgramSample& program, const LawStates& states,
                         const LawGains& gains) const {
  require_unit(lambda, "lambda");
  require_finite(omega_x, "omega_x");
  require_unit(program.lambda, "program lambda");
  require_finite(program.omega_z, "program omega_z");
  require_finite(program.eps_z, "program eps_z");
  if (state_count() == 2) {
    require_positive(states[0], "s");
    require_finite(states[1], "omega0");
  }
  if (gains.structure() != gain_structure())
    throw std::invalid_argument(std::string("law ") + id() + " takes " + to_string(gain_structure()) +
                                " gains, got " + gains.describe());
  if (singular_at_180()) {
    // ν0 = (λ̄°∘λ)0 = (λ∘λ̄°)0, the 4-D dot product of the two unit quaternions.
    const double nu0 = program.lambda.dot(lambda);
    if (!(std::abs(nu0) >= margin_))
      throw std::invalid_argument(std::string("law ") + id() +
                                  " is singular at phi = 180 deg: |nu0| = " +
                                  format_number(std::abs(nu0)) + " is below its margin " +
                                  format_number(margin_));
  }
}

LawOutput Law::evaluate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                        const ProgramSample& program, const LawStates& states,
                        const LawGains& gains, const InertiaTensor& inertia,
                        const Eigen::Vector3d& M) const {
  if (!(surely_valid(lambda, omega_x, program, states, gains) & surely_finite(M))) {
    require_inputs(lambda, omega_x, program, states, gains);
    require_finite(M, "M");
  }
  // Within unit_quaternion_tolerance the kernel sees the normalized quaternions.
  generated::LawInputs in = inputs(lambda, omega_x, program, M);
  const std::array<double, 6> J = inertia.packed();
  for (int i = 0; i < 6; ++i) in.J[i] = J[i];
  generated::LawOutputs out;
  entry_->kernel(in, gains.packed(), states.data(), &out);
  const bool with_states = state_count() == 2;
  LawOutput r{scalar_loads<3>(out.eps_x), scalar_loads<3>(out.torque),
              with_states ? scalar_loads<2>(out.state_rate) : Eigen::Vector2d::Zero()};
  if (!surely_finite(r.eps_x, r.torque, r.state_rate)) {
    require_finite_output(r.eps_x, "eps_x", *this);
    require_finite_output(r.torque, "torque", *this);
    require_finite_output(r.state_rate, "state rates", *this);
  }
  return r;
}

ErrorState Law::error(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                      const ProgramSample& program, const LawStates& states,
                      const LawGains& gains) const {
  if (!surely_valid(lambda, omega_x, program, states, gains))
    require_inputs(lambda, omega_x, program, states, gains);
  const generated::LawInputs in = inputs(lambda, omega_x, program, Eigen::Vector3d::Zero());
  generated::ErrorOutputs out{};
  entry_->error_kernel(in, gains.packed(), states.data(), &out);
  ErrorState e{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
  for (int i = 0; i < error_dimension(); ++i) e.x[i] = out.x[i], e.x_dot[i] = out.x_dot[i];
  if (!surely_finite(e.x, e.x_dot)) {
    require_finite_output(e.x, "error variable", *this);
    require_finite_output(e.x_dot, "error variable rate", *this);
  }
  return e;
}

}  // namespace etalon
