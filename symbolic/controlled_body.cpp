#include "symbolic/controlled_body.hpp"

#include <stdexcept>

namespace etalon::symbolic {
using GiNaC::symbol;

ControlledBody::ControlledBody(const LawShape& law_shape) : shape(law_shape) {
  // Every symbol comes from the kernel's argument description, in signature order.
  auto add = [this](const KernelStruct& st) {
    std::vector<symbol> made;
    for (const auto& f : st.fields)
      for (std::size_t i = 0; i < f.symbols.size(); ++i) {
        inputs_.push_back({symbol(f.symbols[i]), c_component(st, f, static_cast<int>(i))});
        made.push_back(inputs_.back().symbol);
      }
    return made;
  };
  auto take = [](const std::vector<symbol>& all, std::size_t& at, int n) {
    std::vector<ex> out(all.begin() + at, all.begin() + at + n);
    at += n;
    return out;
  };
  auto vec = [](const std::vector<ex>& c) { return Vec3{{c[0], c[1], c[2]}}; };
  auto quat = [](const std::vector<ex>& c) { return Quat{c[0], {{c[1], c[2], c[3]}}}; };

  const std::vector<symbol> in = add(instant_inputs());
  std::size_t at = 0;
  lambda = quat(take(in, at, 4));
  omega_x = vec(take(in, at, 3));
  lambda_p = quat(take(in, at, 4));
  omega_z = vec(take(in, at, 3));
  eps_z = vec(take(in, at, 3));
  const auto j = take(in, at, 6);
  for (int i = 0; i < 6; ++i) J[i] = j[i];
  M = vec(take(in, at, 3));

  gains_ = add(gain_inputs(shape.gains));
  at = 0;
  switch (shape.gains) {
    case GainStructure::scalar: {
      p0 = gains_[0], q0 = gains_[1];
      p = Quat::from_scalar(p0), q = Quat::from_scalar(q0);   // (2.10)
      P0 = Vec3{{p0, p0, p0}}, Q0 = Vec3{{q0, q0, q0}};
      break;
    }
    case GainStructure::matrix:
      P0 = vec(take(gains_, at, 3)), p_v = vec(take(gains_, at, 3));
      Q0 = vec(take(gains_, at, 3)), q_v = vec(take(gains_, at, 3));
      break;
    case GainStructure::quaternion:
      p = quat(take(gains_, at, 4)), q = quat(take(gains_, at, 4));
      p0 = p.w, q0 = q.w;
      break;
  }
  n = Quat{symbol("n0"), {{symbol("n1"), symbol("n2"), symbol("n3")}}};
  d = Vec3{{symbol("d1"), symbol("d2"), symbol("d3")}};
  if (const KernelStruct* st = state_inputs(shape.states())) {
    states_ = add(*st);
    s = states_[0], omega0 = states_[1];
  }
}

const symbol& ControlledBody::sym(const std::string& c_name) const {
  for (const auto& i : inputs_)
    if (i.c_name == c_name) return i.symbol;
  throw std::out_of_range("no input " + c_name);
}

std::vector<symbol> ControlledBody::state_symbols() const { return states_; }
std::vector<symbol> ControlledBody::gain_symbols() const { return gains_; }

std::vector<std::pair<symbol, ex>> ControlledBody::unit_constraints() const {
  auto rest = [](const Quat& x) { return 1 - dot(x.v, x.v); };
  return {{GiNaC::ex_to<symbol>(lambda.w), rest(lambda)},
          {GiNaC::ex_to<symbol>(lambda_p.w), rest(lambda_p)}};
}

Vec3 ControlledBody::angular_acceleration(const Vec3& torque) const {
  GiNaC::matrix Jm = {{J[0], J[3], J[4]}, {J[3], J[1], J[5]}, {J[4], J[5], J[2]}};
  const Vec3 rhs = torque + M - cross(omega_x, symmetric_times(J, omega_x));
  GiNaC::matrix b = {{rhs[0]}, {rhs[1]}, {rhs[2]}};
  GiNaC::matrix x = Jm.inverse().mul(b);
  return {{GiNaC::normal(x(0, 0)), GiNaC::normal(x(1, 0)), GiNaC::normal(x(2, 0))}};
}

ex time_derivative(const ex& f, const VectorField& field) {
  ex d = 0;
  for (const auto& [x, xdot] : field) d += f.diff(x) * xdot;
  return d;
}

Quat time_derivative(const Quat& f, const VectorField& field) {
  return {time_derivative(f.w, field),
          {{time_derivative(f.v[0], field), time_derivative(f.v[1], field),
            time_derivative(f.v[2], field)}}};
}

VectorField closed_loop_field(const ControlledBody& b, const Vec3& omega_dot,
                              const std::vector<ex>& state_rates) {
  const auto states = b.state_symbols();
  if (state_rates.size() != states.size())
    throw std::logic_error("closed_loop_field: " + std::to_string(state_rates.size()) +
                           " state rates for " + std::to_string(states.size()) + " states");
  const Quat lambda_dot = ex(1) / 2 * (b.lambda * Quat::from_vector(b.omega_x));      // (5.1)
  const Quat lambda_p_dot = ex(1) / 2 * (b.lambda_p * Quat::from_vector(b.omega_z));  // (4.1)
  auto s = [](const ex& e) { return GiNaC::ex_to<symbol>(e); };
  VectorField f;
  for (int i = 0; i < 4; ++i) f.emplace_back(s(b.lambda[i]), lambda_dot[i]);
  for (int i = 0; i < 3; ++i) f.emplace_back(s(b.omega_x[i]), omega_dot[i]);
  for (int i = 0; i < 4; ++i) f.emplace_back(s(b.lambda_p[i]), lambda_p_dot[i]);
  for (int i = 0; i < 3; ++i) f.emplace_back(s(b.omega_z[i]), b.eps_z[i]);
  for (std::size_t i = 0; i < states.size(); ++i) f.emplace_back(states[i], state_rates[i]);
  return f;
}

}  // namespace etalon::symbolic
