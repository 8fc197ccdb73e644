#include "symbolic/program_equations.hpp"

#include <sstream>
#include <utility>

namespace etalon::symbolic {

namespace {

using GiNaC::lst;
using GiNaC::symbol;

// d/dt along (4.1) by the chain rule: Σ ∂f/∂x · ẋ over the state symbols and their rates.
class TimeDerivative {
 public:
  void rate(const symbol& x, const ex& x_dot) { rates_.emplace_back(x, x_dot); }
  ex operator()(const ex& f) const {
    ex d = 0;
    for (const auto& [x, x_dot] : rates_) d += f.diff(x) * x_dot;
    return d;
  }
  Vec3 operator()(const Vec3& v) const { return {{(*this)(v[0]), (*this)(v[1]), (*this)(v[2])}}; }
  Quat operator()(const Quat& q) const { return {(*this)(q.w), (*this)(q.v)}; }

 private:
  std::vector<std::pair<symbol, ex>> rates_;
};

Quat inverse(const Quat& a) { return (1 / norm(a)) * conj(a); }

// Zero modulo the relations (x² = … substituted algebraically into the numerator)?
ex reduce(const ex& x, const lst& relations) {
  ex n = GiNaC::normal(x).numer().expand();
  if (relations.nops() > 0) n = n.subs(relations, GiNaC::subs_options::algebraic).expand();
  return GiNaC::normal(n);
}

std::string shown(const std::vector<ex>& residual) {
  std::ostringstream os;
  bool zero = true;
  for (const ex& r : residual) zero = zero && r.is_zero();
  if (zero) return "0";
  os << "[";
  for (std::size_t i = 0; i < residual.size(); ++i) os << (i ? ", " : "") << residual[i];
  os << "]";
  std::string s = os.str();
  if (s.size() > 400) s = s.substr(0, 400) + " ...";
  return s;
}

ProgramEquationCheck row(std::string equation, std::string part, const std::vector<ex>& residual,
                         std::string reading, std::string checked) {
  bool zero = true;
  for (const ex& r : residual) zero = zero && r.is_zero();
  return {std::move(equation), std::move(part), zero ? "agrees" : "differs", shown(residual),
          std::move(reading), std::move(checked)};
}

std::vector<ex> components(const Vec3& v, const lst& relations) {
  return {reduce(v[0], relations), reduce(v[1], relations), reduce(v[2], relations)};
}
std::vector<ex> components(const Quat& q, const lst& relations) {
  return {reduce(q.w, relations), reduce(q.v[0], relations), reduce(q.v[1], relations),
          reduce(q.v[2], relations)};
}

Quat quat(const symbol& a0, const symbol& a1, const symbol& a2, const symbol& a3) {
  return {a0, {{a1, a2, a3}}};
}

}  // namespace

Vec3 printed_gibbs_program_acceleration(const Vec3& th, const Vec3& w, const Vec3& u, const ex& p,
                                        const ex& q) {
  const ex n = 1 + dot(th, th);
  // ε_Z° = −2q°(1 + Θ²)⁻¹Θ − (p° + Θ·ω_Z°)ω_Z° + 2(1 + Θ²)⁻¹(u° − Θ × u°)
  return (-2 * q / n) * th - (p + dot(th, w)) * w + (2 / n) * (u - cross(th, u));
}

Quat printed_quaternion_program_acceleration(const Quat& N, const Quat& Om, const Quat& U,
                                             const Quat& p, const Quat& q) {
  const Quat one = Quat::from_scalar(1);
  // E_Z° = −2(1 − N⁻¹)∘q° − Ω_Z°∘p° − ½Ω_Z°∘Ω_Z° + 2N⁻¹∘U°
  return ex(-2) * ((one - inverse(N)) * q) - Om * p - ex(GiNaC::numeric(1, 2)) * (Om * Om) +
         ex(2) * (inverse(N) * U);
}

ex printed_orbital_program_acceleration(const ex& c, const ex& e, const ex& p, const ex& r,
                                        const ex& sin_theta, const ex&) {
  return -2 * (e * c * c / p) * GiNaC::pow(r, -3) * sin_theta;  // ε_Z° = −2(e c²/p) r⁻³ sin ϑ i2
}

ProgramEquationCheck check_gibbs_reference_program(const GibbsProgramAcceleration& eps) {
  const symbol l0("l0"), l1("l1"), l2("l2"), l3("l3"), w1("w1"), w2("w2"), w3("w3"), u1("u1"),
      u2("u2"), u3("u3"), p("p"), q("q");
  const Quat lambda = quat(l0, l1, l2, l3);
  const Vec3 w{{w1, w2, w3}}, u{{u1, u2, u3}};
  const Vec3 theta = (1 / ex(l0)) * lambda.v;  // Θ_Z° = λ°_v/λ°_0
  const Quat lambda_dot = ex(GiNaC::numeric(1, 2)) * (lambda * Quat::from_vector(w));  // (4.1)
  const Vec3 e = eps(theta, w, u, p, q);
  TimeDerivative D;
  D.rate(l0, lambda_dot.w);
  for (int i = 0; i < 3; ++i) D.rate(std::array<symbol, 3>{l1, l2, l3}[i], lambda_dot.v[i]);
  for (int i = 0; i < 3; ++i) D.rate(std::array<symbol, 3>{w1, w2, w3}[i], e[i]);
  const Vec3 theta_dot = D(theta);
  const Vec3 residual = D(theta_dot) + p * theta_dot + q * theta - u;
  return row("(4.4)", "eps_Z after (4.4)", components(residual, lst{}),
             "overdots restored: (Theta)'' + p (Theta)' + q Theta = u",
             "with the printed eps_Z after (4.4), (4.1) gives Theta'' + p Theta' + q Theta - u = 0 "
             "for Theta = lambda_v/lambda_0 (any lambda, omega, u, p, q)");
}

ProgramEquationCheck check_quaternion_reference_program(const QuaternionProgramAcceleration& E) {
  const symbol n0("n0"), n1("n1"), n2("n2"), n3("n3"), o0("o0"), o1("o1"), o2("o2"), o3("o3"),
      U0("U0"), U1("U1"), U2("U2"), U3("U3"), p0("p0"), p1("p1"), p2("p2"), p3("p3"), q0("q0"),
      q1("q1"), q2("q2"), q3("q3");
  const Quat N = quat(n0, n1, n2, n3), Om = quat(o0, o1, o2, o3), U = quat(U0, U1, U2, U3),
             p = quat(p0, p1, p2, p3), q = quat(q0, q1, q2, q3);
  const Quat N_dot = ex(GiNaC::numeric(1, 2)) * (N * Om);  // 2Ṅ = N∘Ω_Z°
  const Quat e = E(N, Om, U, p, q);
  TimeDerivative D;
  const std::array<symbol, 4> ns{n0, n1, n2, n3}, os{o0, o1, o2, o3};
  for (int i = 0; i < 4; ++i) D.rate(ns[i], N_dot[i]), D.rate(os[i], e[i]);
  const Quat residual = D(D(N)) + D(N) * p + (N - Quat::from_scalar(1)) * q - U;
  return row("(4.5)", "E_Z after (4.5)", components(residual, lst{}),
             "overdots restored: N'' + N' o p + (N - 1) o q = U",
             "with the printed E_Z after (4.5), 2N' = N o Omega, Omega' = E give "
             "N'' + N' o p + (N - 1) o q - U = 0 (any N != 0, Omega, U, quaternion p, q)");
}

std::vector<ProgramEquationCheck> check_orbital_program(const OrbitalProgramAcceleration& eps) {
  const symbol c("c"), e("e"), p("p"), C("cos_theta"), S("sin_theta"), ch("cos_half"),
      sh("sin_half"), a0("a0"), a1("a1"), a2("a2"), a3("a3");
  const ex r = p / (1 + e * C);
  const ex theta_dot = c / (r * r);  // ϑ̇ = c r⁻² (the printed "φ_rr = c r⁻²" without its overdot)
  TimeDerivative D;
  D.rate(C, -S * theta_dot);
  D.rate(S, C * theta_dot);
  D.rate(ch, -theta_dot * sh / 2);  // cos((ϑ − ϑ0)/2)
  D.rate(sh, theta_dot * ch / 2);
  const Quat lambda = quat(a0, a1, a2, a3) * Quat{ch, {{0, sh, 0}}};
  const Quat omega = Quat::from_vector({{0, theta_dot, 0}});
  const Quat kin = ex(2) * D(lambda) - lambda * omega;
  const ex eps_derived = D(theta_dot);  // d(c r⁻²)/dt along the true-anomaly ODE
  const ex residual = eps(c, e, p, r, S, theta_dot) - eps_derived;
  const std::string rate_reading = "theta' = c r^-2 for the printed 'phi_rr = c r^-2' (overdot lost)";
  return {row("sec. 4 orbital frame", "lambda, omega_Z", components(kin, lst{}), rate_reading,
              "lambda = lambda(t0) o [cos(dtheta/2) + i2 sin(dtheta/2)] satisfies (4.1) with "
              "omega_Z = c r^-2 i2 along theta' = c r^-2"),
          row("sec. 4 orbital frame", "eps_Z", {reduce(residual, lst{})}, rate_reading,
              "the printed eps_Z = -2 (e c^2/p) r^-3 sin(theta) i2 is d(c r^-2)/dt along "
              "theta' = c r^-2, r = p/(1 + e cos theta)")};
}

std::vector<ProgramEquationCheck> check_euler_rotation(const EulerRotationReading& reading) {
  const symbol w1("w1"), w2("w2"), w3("w3"), W("W"), C("cos_half"), S("sin_half"),
      Cs("cos_half_star"), Ss("sin_half_star"), b0("b0"), b1("b1"), b2("b2"), b3("b3");
  const Vec3 w{{w1, w2, w3}};
  const Quat e = Quat::from_vector((1 / ex(W)) * w);  // e_Z = ω_Z°/|ω°|
  const Quat star = quat(b0, b1, b2, b3);              // λ*°
  const Quat lambda0 = star * (Quat::from_scalar(Cs) + ex(reading.initial_sign) * (Ss * e));  // (4.3)
  const Quat turn = Quat::from_scalar(C) + S * e;      // cos(φ/2) + e_Z sin(φ/2)
  // |ω°|² = ω·ω, |λ*°| = 1, cos² + sin² = 1.
  const lst relations{GiNaC::pow(w1, 2) == GiNaC::pow(W, 2) - GiNaC::pow(w2, 2) - GiNaC::pow(w3, 2),
                      GiNaC::pow(b0, 2) == 1 - GiNaC::pow(b1, 2) - GiNaC::pow(b2, 2) - GiNaC::pow(b3, 2),
                      GiNaC::pow(S, 2) == 1 - GiNaC::pow(C, 2),
                      GiNaC::pow(Ss, 2) == 1 - GiNaC::pow(Cs, 2)};
  TimeDerivative D;  // φ = |ω°|(t − t0)
  D.rate(C, -W * S / 2);
  D.rate(S, W * C / 2);
  const Quat lambda = lambda0 * turn;
  const Quat kin = ex(2) * D(lambda) - lambda * Quat::from_vector(w);
  const Quat e_xi = reading.xi_by_conjugate ? conj(star) * e * star : star * e * conj(star);
  const Quat xi_form = (Quat::from_scalar(C) + S * e_xi) * lambda0 - lambda0 * turn;
  const Quat reach = lambda0 * (Quat::from_scalar(Cs) + Ss * e) - star;  // φ(t0 + T) = φ*
  return {row("(4.2)", "e_Z form", components(kin, relations), "",
              "lambda(t0) o [cos(phi/2) + e_Z sin(phi/2)], phi = |omega|(t - t0), satisfies (4.1) "
              "with omega_Z = |omega| e_Z constant, eps_Z = 0 (mod |omega|^2 = omega.omega)"),
          row("(4.2)", "e_xi form", components(xi_form, relations),
              "the last factor 'lambda_0^*' of the printed omega*_Z read as lambda*",
              "[cos(phi/2) + e_xi sin(phi/2)] o lambda(t0) is the same motion for "
              "e_xi = lambda* o e_Z o conj(lambda*), i.e. omega*_Z = conj(lambda*) o omega*_xi o lambda* "
              "(mod |lambda*| = 1)"),
          row("(4.3)", "lambda(t0)", components(reach, relations), "",
              "lambda(t0) = lambda* o [cos(phi*/2) - e_Z sin(phi*/2)], phi* = |omega| T, gives "
              "lambda(t0 + T) = lambda* (mod cos^2 + sin^2 = 1)")};
}

std::vector<ProgramEquationCheck> check_program_equations() {
  std::vector<ProgramEquationCheck> out;
  for (const auto& r : check_orbital_program()) out.push_back(r);
  for (const auto& r : check_euler_rotation()) out.push_back(r);
  out.push_back(check_gibbs_reference_program());
  out.push_back(check_quaternion_reference_program());
  return out;
}

}  // namespace etalon::symbolic
