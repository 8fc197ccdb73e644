#include "symbolic/controlled_body.hpp"

#include <stdexcept>

namespace etalon::symbolic {
using GiNaC::symbol;

ControlledBody::ControlledBody() {
  auto in = [this](const std::string& tex, const std::string& c) -> ex {
    inputs_.push_back({symbol(tex), c});
    return inputs_.back().symbol;
  };
  auto quat = [&](const std::string& n, const std::string& c) {
    return Quat{in(n + "0", c + "[0]"), {{in(n + "1", c + "[1]"), in(n + "2", c + "[2]"),
                                          in(n + "3", c + "[3]")}}};
  };
  auto vec = [&](const std::string& n, const std::string& c) {
    return Vec3{{in(n + "1", c + "[0]"), in(n + "2", c + "[1]"), in(n + "3", c + "[2]")}};
  };
  lambda = quat("lambda", "lambda");
  omega_x = vec("omega", "omega_x");
  lambda_p = quat("lambdap", "lambda_p");
  omega_z = vec("omegaz", "omega_z");
  eps_z = vec("epsz", "eps_z");
  s = in("s", "s");
  omega0 = in("omega0", "omega0");
  p0 = in("p0", "p0");
  q0 = in("q0", "q0");
  const char* jn[6] = {"J11", "J22", "J33", "J12", "J13", "J23"};
  for (int i = 0; i < 6; ++i) J[i] = in(jn[i], "J[" + std::to_string(i) + "]");
  M = vec("M", "M");
}

const symbol& ControlledBody::sym(const std::string& c_name) const {
  for (const auto& i : inputs_)
    if (i.c_name == c_name) return i.symbol;
  throw std::out_of_range("no input " + c_name);
}

std::vector<std::pair<symbol, ex>> ControlledBody::unit_constraints() const {
  auto rest = [](const Quat& q) { return 1 - dot(q.v, q.v); };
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

VectorField closed_loop_field(const ControlledBody& b, const Vec3& omega_dot, const ex& s_dot,
                              const ex& omega0_dot) {
  const Quat lambda_dot = ex(1) / 2 * (b.lambda * Quat::from_vector(b.omega_x));      // (5.1)
  const Quat lambda_p_dot = ex(1) / 2 * (b.lambda_p * Quat::from_vector(b.omega_z));  // (4.1)
  auto s = [](const ex& e) { return GiNaC::ex_to<symbol>(e); };
  VectorField f;
  for (int i = 0; i < 4; ++i) f.emplace_back(s(b.lambda[i]), lambda_dot[i]);
  for (int i = 0; i < 3; ++i) f.emplace_back(s(b.omega_x[i]), omega_dot[i]);
  for (int i = 0; i < 4; ++i) f.emplace_back(s(b.lambda_p[i]), lambda_p_dot[i]);
  for (int i = 0; i < 3; ++i) f.emplace_back(s(b.omega_z[i]), b.eps_z[i]);
  f.emplace_back(s(b.s), s_dot);
  f.emplace_back(s(b.omega0), omega0_dot);
  return f;
}

}  // namespace etalon::symbolic
