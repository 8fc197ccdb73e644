#include "runtime/flight/law.hpp"

#include "generated/catalogue.hpp"
#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/require.hpp"

#include <cmath>
#include <stdexcept>

namespace etalon {

namespace {

generated::LawInputs inputs(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                            const ProgramSample& program, const Eigen::Vector3d& M) {
  generated::LawInputs in{};
  to_array(lambda, in.lambda);
  to_array(program.lambda, in.lambda_p);
  for (int i = 0; i < 3; ++i) {
    in.omega_x[i] = omega_x[i];
    in.omega_z[i] = program.omega_z[i];
    in.eps_z[i] = program.eps_z[i];
    in.M[i] = M[i];
  }
  return in;
}

template <class V>
void require_finite_output(const V& v, const char* name, const Law& law) {
  if (!v.allFinite())
    throw std::runtime_error(std::string("law ") + law.equations() + " returned non-finite " + name +
                             " " + format_vector(v));
}

// x·0 is 0 for a finite x and NaN otherwise: one test for many values. The usual case passes it
// cheaply; otherwise the per-value checks run and name the bad one.
template <class... V>
bool all_finite(const V&... v) {
  double zero = 0;
  ((zero += (v * 0.0).sum()), ...);
  return zero == 0;
}

// |‖q‖ − 1| ≤ |‖q‖² − 1|, so this accepts only quaternions require_unit accepts (half its
// tolerance covers rounding) without its square root; require_unit decides the rest.
bool surely_unit(const Eigen::Quaterniond& q) {
  return std::abs(q.squaredNorm() - 1.0) <= 0.5 * unit_quaternion_tolerance;
}

}  // namespace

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

void Law::require_inputs(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                         const ProgramSample& program, const LawStates& states,
                         const LawGains& gains) const {
  const bool usual = all_finite(lambda.coeffs(), omega_x, program.lambda.coeffs(), program.omega_z,
                                program.eps_z, states) &&
                     surely_unit(lambda) && surely_unit(program.lambda);
  if (!usual) {
    require_unit(lambda, "lambda");
    require_finite(omega_x, "omega_x");
    require_unit(program.lambda, "program lambda");
    require_finite(program.omega_z, "program omega_z");
    require_finite(program.eps_z, "program eps_z");
  }
  if (state_count() == 2) {
    require_positive(states[0], "s");
    if (!usual) require_finite(states[1], "omega0");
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
  require_inputs(lambda, omega_x, program, states, gains);
  if (!all_finite(M)) require_finite(M, "M");
  // Within unit_quaternion_tolerance the kernel sees the normalized quaternions.
  const ProgramSample p{program.lambda.normalized(), program.omega_z, program.eps_z};
  generated::LawInputs in = inputs(lambda.normalized(), omega_x, p, M);
  const auto J = inertia.packed();
  for (int i = 0; i < 6; ++i) in.J[i] = J[i];
  generated::LawOutputs out{};
  entry_->kernel(in, gains.packed(), states.data(), &out);
  LawOutput r{Eigen::Vector3d(out.eps_x[0], out.eps_x[1], out.eps_x[2]),
              Eigen::Vector3d(out.torque[0], out.torque[1], out.torque[2]), Eigen::Vector2d::Zero()};
  for (int i = 0; i < state_count(); ++i) r.state_rate[i] = out.state_rate[i];
  if (!all_finite(r.eps_x, r.torque, r.state_rate)) {
    require_finite_output(r.eps_x, "eps_x", *this);
    require_finite_output(r.torque, "torque", *this);
    require_finite_output(r.state_rate, "state rates", *this);
  }
  return r;
}

ErrorState Law::error(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                      const ProgramSample& program, const LawStates& states,
                      const LawGains& gains) const {
  require_inputs(lambda, omega_x, program, states, gains);
  const ProgramSample p{program.lambda.normalized(), program.omega_z, program.eps_z};
  const generated::LawInputs in = inputs(lambda.normalized(), omega_x, p, Eigen::Vector3d::Zero());
  generated::ErrorOutputs out{};
  entry_->error_kernel(in, gains.packed(), states.data(), &out);
  ErrorState e{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
  for (int i = 0; i < error_dimension(); ++i) e.x[i] = out.x[i], e.x_dot[i] = out.x_dot[i];
  require_finite_output(e.x, "error variable", *this);
  require_finite_output(e.x_dot, "error variable rate", *this);
  return e;
}

}  // namespace etalon
