#include "symbolic/algebra_anchors.hpp"

#include "symbolic/characteristic_polynomial.hpp"
#include "symbolic/controlled_body.hpp"
#include "symbolic/reference_form.hpp"

namespace etalon::symbolic {
namespace {

Quat quat(const ex& a0, const ex& a1, const ex& a2, const ex& a3) { return Quat{a0, {{a1, a2, a3}}}; }
Vec3 vec(const ex& a1, const ex& a2, const ex& a3) { return Vec3{{a1, a2, a3}}; }
Quat quat_symbols(const std::string& stem) {
  return quat(GiNaC::symbol(stem + "0"), GiNaC::symbol(stem + "1"), GiNaC::symbol(stem + "2"),
              GiNaC::symbol(stem + "3"));
}
Vec3 vec_symbols(const std::string& stem) {
  return vec(GiNaC::symbol(stem + "1"), GiNaC::symbol(stem + "2"), GiNaC::symbol(stem + "3"));
}
bool same(const Quat& a, const Quat& b) {
  for (int i = 0; i < 4; ++i)
    if (!GiNaC::expand(a[i] - b[i]).is_zero()) return false;
  return true;
}
bool same(const Vec3& a, const Vec3& b) { return same(Quat::from_vector(a), Quat::from_vector(b)); }
bool same(const std::vector<ex>& a, const std::vector<ex>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!GiNaC::expand(a[i] - b[i]).is_zero()) return false;
  return true;
}

}  // namespace

std::vector<AnchorReport> algebra_anchors() {
  std::vector<AnchorReport> out;
  const Quat one = quat(1, 0, 0, 0), i = quat(0, 1, 0, 0), j = quat(0, 0, 1, 0), k = quat(0, 0, 0, 1);
  out.push_back({"i o j = k, j o k = i, k o i = j, i o i = -1",
                 same(i * j, k) && same(j * k, i) && same(k * i, j) && same(i * i, ex(-1) * one)});

  const Quat a = quat_symbols("a"), b = quat_symbols("b");
  Quat m_b;
  const GiNaC::matrix m = printed_matrix_1_13(a);
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) m_b[static_cast<int>(r)] += m(r, c) * b[static_cast<int>(c)];
  out.push_back({"a o b = m(a) b, m of (1.13) as printed", same(a * b, m_b)});
  out.push_back({"a o b = the forms' Hamilton product", same(a * b, hamilton_product(a, b))});

  const Vec3 u = vec_symbols("u"), v = vec_symbols("v"), d = vec_symbols("d");
  out.push_back({"u x v = K(u) v, K the right-handed skew matrix", same(cross(u, v), skew_matrix_times(u, v))});
  out.push_back({"matrix_gain_times(d, u, +1, v) = diag(d) v + K(u) v",
                 same(matrix_gain_times(d, u, +1, v), diagonal_times(d, v) + skew_matrix_times(u, v))});
  out.push_back({"matrix_gain_times(d, u, -1, v) = diag(d) v - K(u) v",
                 same(matrix_gain_times(d, u, -1, v), diagonal_times(d, v) - skew_matrix_times(u, v))});

  // The rotation by 90° about z and its matrix [[0, −1, 0], [1, 0, 0], [0, 0, 1]].
  const ex c = GiNaC::sqrt(ex(2)) / 2;
  const Quat rz = quat(c, 0, 0, c);
  const Vec3 x_axis = vec(1, 0, 0), y_axis = vec(0, 1, 0), z_axis = vec(0, 0, 1);
  auto frame_change = [&](const Vec3& w) { return (rz * Quat::from_vector(w) * conj(rz)).v; };
  out.push_back({"rotation by 90 deg about z: lambda o x o lambda-bar = y, y -> -x, z -> z",
                 same(frame_change(x_axis), y_axis) && same(frame_change(y_axis), -x_axis) &&
                     same(frame_change(z_axis), z_axis)});
  out.push_back({"rotate_by_conjugate: lambda-bar o y o lambda = x for that rotation",
                 same(rotate_by_conjugate(rz, y_axis), x_axis)});

  // (5.1) along the prover's field: at λ = 1 with ω_X = z, d(λ∘x∘λ̄)/dt = y.
  {
    const ControlledBody body({ErrorVariable::nu_star_v, GainStructure::scalar});
    const VectorField field = closed_loop_field(body, Vec3{}, {});
    const Vec3 moving = time_derivative(body.lambda * Quat::from_vector(x_axis) * conj(body.lambda), field).v;
    GiNaC::exmap at;
    for (int n = 0; n < 4; ++n) at[body.lambda[n]] = one[n];
    for (int n = 0; n < 3; ++n) at[body.omega_x[n]] = z_axis[n];
    const Vec3 value = vec(moving[0].subs(at), moving[1].subs(at), moving[2].subs(at));
    out.push_back({"(5.1): spinning about z at lambda = 1, the body's x axis moves toward y", same(value, y_axis)});
  }

  // (1.1)-(1.4) at fixed values: x, x', x'' and the gains below; the values by hand.
  const std::vector<ex> y = {1, 3, -2}, y_dot = {4, 5, 6}, y_ddot = {1, -1, 2};
  const FormGains matrix_gains{vec(2, 3, 5), vec(1, 2, 3), vec(7, 11, 13), vec(2, -1, 1), {}, {}};
  // p_v × y' = (−3, 6, −3), q_v × y = (−1, 5, 7), P0 y' = (8, 15, 30), Q0 y = (7, 33, −26).
  out.push_back({"(1.1) at fixed values",
                 same(ReferenceForm(ErrorVariable::nu_v).residual(y, y_dot, y_ddot, matrix_gains), {12, 58, 10})});
  out.push_back({"(1.2) at fixed values",
                 same(ReferenceForm(ErrorVariable::nu_star_v).residual(y, y_dot, y_ddot, matrix_gains), {20, 36, 2})});
  // p∘μ' = (1, 2, 3, 4)∘(5, 6, 7, 8) = (−60, 12, 30, 24), μ'∘p = (−60, 20, 14, 32);
  // q∘μ = (2 + j)∘i = 2i − k, μ∘q = 2i + k.
  const std::vector<ex> mu = {0, 1, 0, 0}, mu_dot = {5, 6, 7, 8}, mu_ddot = {1, 0, 0, 0};
  const FormGains quaternion_gains{{}, {}, {}, {}, quat(1, 2, 3, 4), quat(2, 0, 1, 0)};
  out.push_back({"(1.3) at fixed values",
                 same(ReferenceForm(ErrorVariable::N).residual(mu, mu_dot, mu_ddot, quaternion_gains),
                      {-59, 14, 30, 23})});
  out.push_back({"(1.4) at fixed values",
                 same(ReferenceForm(ErrorVariable::N_star).residual(mu, mu_dot, mu_ddot, quaternion_gains),
                      {-59, 22, 14, 33})});
  return out;
}

}  // namespace etalon::symbolic
