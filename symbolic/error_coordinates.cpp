#include "symbolic/error_coordinates.hpp"

#include "symbolic/helper_faults.hpp"
#include "symbolic/unit_sphere.hpp"

#include <optional>
#include <sstream>

namespace etalon::symbolic {
using GiNaC::symbol;

namespace {
symbol as_symbol(const ex& e) { return GiNaC::ex_to<symbol>(e); }
Quat subs(const Quat& q, const GiNaC::exmap& m) {
  return {q.w.subs(m), {{q.v[0].subs(m), q.v[1].subs(m), q.v[2].subs(m)}}};
}
Vec3 subs(const Vec3& v, const GiNaC::exmap& m) {
  return {{v[0].subs(m), v[1].subs(m), v[2].subs(m)}};
}
}  // namespace

ErrorCoordinates::ErrorCoordinates(const ControlledBody& b)
    : b_(&b),
      inertial_(inertial_error(b.shape.variable)),
      n_(b.n),
      d_(b.d) {
  if (inertial_) {
    // δ: λ° = n̄∘λ, δω_X = λ̄∘d∘λ, ω_X = δω_X + ω_Z°.
    const Quat lambda_p = conj(n_) * b.lambda;
    for (int i = 0; i < 4; ++i) to_error_[b.lambda_p[i]] = lambda_p[i];
    const Vec3 w = rotate_by_conjugate(b.lambda, d_) + b.omega_z;
    for (int i = 0; i < 3; ++i) to_error_[b.omega_x[i]] = w[i];
    const Quat nu = b.lambda * conj(b.lambda_p);
    const Vec3 d = (b.lambda * Quat::from_vector(b.omega_x - b.omega_z) * conj(b.lambda)).v;
    for (int i = 0; i < 4; ++i) to_body_[n_[i]] = nu[i];
    for (int i = 0; i < 3; ++i) to_body_[d_[i]] = d[i];
  } else {
    // Δ: λ = λ°∘n, ω_X = d + n̄∘ω_Z°∘n.
    const Quat lambda = b.lambda_p * n_;
    for (int i = 0; i < 4; ++i) to_error_[b.lambda[i]] = lambda[i];
    const Vec3 w = d_ + rotate_by_conjugate(n_, b.omega_z);
    for (int i = 0; i < 3; ++i) to_error_[b.omega_x[i]] = w[i];
    const Quat nu = conj(b.lambda_p) * b.lambda;
    const Vec3 d = b.omega_x - rotate_by_conjugate(nu, b.omega_z);
    for (int i = 0; i < 4; ++i) to_body_[n_[i]] = nu[i];
    for (int i = 0; i < 3; ++i) to_body_[d_[i]] = d[i];
  }
  if (const HelperFaults* f = helper_faults(); f && f->to_error) f->to_error(to_error_, b);
}

std::vector<std::string> ErrorCoordinates::round_trip_failures() const {
  std::vector<std::string> failures;
  auto check = [&](const GiNaC::exmap& there, const GiNaC::exmap& back, const char* way,
                   const std::vector<std::pair<symbol, ex>>& spheres) {
    for (const auto& [x, value] : there)
      if (!vanishes_on(value.subs(back) - x, spheres)) {
        std::ostringstream os;
        os << way << " " << x;
        failures.push_back(os.str());
      }
  };
  check(to_body_, to_error_, "error -> body -> error:", constraints());
  check(to_error_, to_body_, "body -> error -> body:", b_->unit_constraints());
  return failures;
}

Quat ErrorCoordinates::nu_star() const {
  // δ: ν* = λ̄∘n∘λ, written as n0 + λ̄∘n_v∘λ (equal where ‖λ‖ = 1, and the scalar part stays n0
  // rather than n0‖λ‖², which would put ‖λ‖ into every denominator of a law that divides by ν0).
  return inertial_ ? Quat{n_.w, rotate_by_conjugate(b_->lambda, n_.v)} : n_;
}

Vec3 ErrorCoordinates::rate_error_x() const {
  return inertial_ ? rotate_by_conjugate(b_->lambda, d_) : d_;
}

Vec3 ErrorCoordinates::omega_x() const { return subs(b_->omega_x, to_error_); }

std::vector<std::pair<symbol, ex>> ErrorCoordinates::constraints() const {
  return {{as_symbol(n_.w), 1 - dot(n_.v, n_.v)}, fixed_sphere()};
}

std::pair<symbol, ex> ErrorCoordinates::fixed_sphere() const {
  const Quat& other = inertial_ ? b_->lambda : b_->lambda_p;
  return {as_symbol(other.w), 1 - dot(other.v, other.v)};
}

ex ErrorCoordinates::reduce_on_fixed_sphere(const ex& e) const {
  const auto [x0, rest] = fixed_sphere();
  const ex x = GiNaC::expand(e);
  // reduce_modulo splits x by its powers x0^k, k ≥ 0: x0 in a denominator would be lost.
  if (!x.is_polynomial(x0)) return e;
  return reduce_modulo(x, x0, rest);
}

VectorField ErrorCoordinates::field(const Vec3& u, const std::vector<ex>& state_rates) const {
  const Quat dq = Quat::from_vector(d_);
  const Quat n_dot = ex(1) / 2 * (inertial_ ? dq * n_ : n_ * dq);   // (L2)
  VectorField f;
  for (int i = 0; i < 4; ++i) f.emplace_back(as_symbol(n_[i]), n_dot[i]);
  for (int i = 0; i < 3; ++i) f.emplace_back(as_symbol(d_[i]), u[i]);   // (L3)
  const auto states = b_->state_symbols();
  for (std::size_t i = 0; i < states.size(); ++i) f.emplace_back(states[i], state_rates.at(i));
  return f;
}

Vec3 ErrorCoordinates::stabilizing(const Vec3& u) const {
  const Vec3 w = omega_x();
  if (inertial_) return rotate_by_conjugate(b_->lambda, u) - cross(w, rate_error_x());   // (2.5)
  return u + cross(w, d_);                                                              // (2.6)
}

Vec3 ErrorCoordinates::control(const Vec3& stab) const {
  const Vec3 w = omega_x();
  if (inertial_) {
    const Vec3 body = stab + cross(w, rate_error_x());
    return (b_->lambda * Quat::from_vector(body) * conj(b_->lambda)).v;
  }
  return stab - cross(w, d_);
}

namespace {

// e at one exact rational point of the spheres (each constraint's quaternion a rational point of
// S³), every other symbol a random non-integer rational; nullopt where a denominator vanishes.
std::optional<GiNaC::numeric> value_at_a_point(const ex& e,
                                               const std::vector<std::pair<symbol, ex>>& constraints) {
  RationalSampler r(1957);
  GiNaC::exmap point;
  for (const auto& [x0, rest] : constraints) {
    std::vector<symbol> others;
    for (auto it = rest.preorder_begin(); it != rest.preorder_end(); ++it)
      if (GiNaC::is_a<symbol>(*it)) {
        const symbol s = GiNaC::ex_to<symbol>(*it);
        bool seen = false;
        for (const auto& o : others) seen = seen || o.is_equal(s);
        if (!seen) others.push_back(s);
      }
    if (others.size() != 3) return std::nullopt;
    const auto u = r.unit_quaternion();
    point[x0] = u[0];
    for (int i = 0; i < 3; ++i) point[others[i]] = u[i + 1];
  }
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<symbol>(*it) && point.find(*it) == point.end()) point[*it] = r.uniform(-3, 3);
  try {
    const ex v = e.subs(point);
    if (GiNaC::is_a<GiNaC::numeric>(v)) return GiNaC::ex_to<GiNaC::numeric>(v);
  } catch (const std::exception&) {   // a vanishing denominator at this point
  }
  return std::nullopt;
}

// Each negative integer power of a non-polynomial base (1 + Θ², Θ = ν_v/ν0) written over the
// base's own fraction: (a/b)^-k = a^-k b^k, a, b polynomials (an identity of rational functions).
ex denest_inverses(const ex& e) {
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    const ex base = denest_inverses(e.op(0));
    const ex k = e.op(1);
    if (GiNaC::is_exactly_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_negative() &&
        GiNaC::ex_to<GiNaC::numeric>(k).is_integer() && !base.info(GiNaC::info_flags::polynomial)) {
      const ex nd = GiNaC::normal(base).numer_denom();
      return GiNaC::pow(nd.op(0), k) * GiNaC::pow(nd.op(1), -k);
    }
    return GiNaC::pow(base, k);
  }
  if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) return e.map(denest_inverses);
  return e;
}

// e over one denominator L without gcds: the expanded terms' denominators are products of powers of
// polynomial bases (after denest_inverses); L is the product of each base to its highest power, and
// the numerator Σ t·L is built term by term, so that each base cancels against its own power in L.
// L must not vanish on the spheres (then e = numerator / L wherever e is defined there); otherwise, or
// when a term keeps a non-polynomial factor, e itself comes back (not a polynomial: the caller falls
// back to the normal form).
ex numerator_over_factors(const ex& e, const std::vector<std::pair<symbol, ex>>& constraints) {
  const ex x = GiNaC::expand(denest_inverses(e));
  std::vector<std::pair<ex, GiNaC::numeric>> bases;
  auto note = [&](const ex& f) {
    if (!GiNaC::is_exactly_a<GiNaC::power>(f) || !GiNaC::is_exactly_a<GiNaC::numeric>(f.op(1))) return;
    const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
    if (!k.is_integer() || !k.is_negative()) return;
    for (auto& [b, m] : bases)
      if (b.is_equal(f.op(0))) {
        if (-k > m) m = -k;
        return;
      }
    bases.emplace_back(f.op(0), -k);
  };
  auto note_term = [&](const ex& t) {
    if (GiNaC::is_exactly_a<GiNaC::mul>(t))
      for (const auto& f : t) note(f);
    else
      note(t);
  };
  if (GiNaC::is_exactly_a<GiNaC::add>(x))
    for (const auto& t : x) note_term(t);
  else
    note_term(x);
  ex L = 1;
  for (const auto& [b, m] : bases) {
    if (!b.info(GiNaC::info_flags::polynomial)) return e;
    L *= GiNaC::pow(b, m);
  }
  if (reduce_modulo(GiNaC::expand(L), constraints).is_zero()) return e;
  GiNaC::exvector terms;
  if (GiNaC::is_exactly_a<GiNaC::add>(x))
    for (const auto& t : x) terms.push_back(GiNaC::expand(t * L));
  else
    terms.push_back(GiNaC::expand(x * L));
  return GiNaC::add(terms);
}

}  // namespace

bool vanishes_on(const ex& e, const std::vector<std::pair<symbol, ex>>& constraints) {
  // A non-zero exact value at a point of the spheres settles it at once (a wrong law's residual);
  // a zero is then confirmed by the reduction below.
  if (const auto v = value_at_a_point(e, constraints); v && !v->is_zero()) return false;
  // A numerator by clearing the denominators of the expanded terms (powers of s, ν0 or n0, and of
  // 1 + Θ² over its own fraction): polynomial work only, without the multivariate gcds normal()
  // would compute.
  ex numerator = numerator_over_factors(e, constraints);
  // Otherwise (a denominator that vanishes on the spheres, a factor not a power of a polynomial):
  // the full normal form.
  if (!numerator.info(GiNaC::info_flags::polynomial)) numerator = GiNaC::normal(e).numer();
  return reduce_modulo(numerator, constraints).is_zero();
}

std::vector<LemmaReport> prove_error_lemmas(const ControlledBody& b) {
  // In body coordinates: n, d as their definitions; λ, λ° on their spheres.
  const ErrorCoordinates ec(b);
  const bool inertial = ec.inertial();
  const std::string variant = inertial ? "delta" : "Delta";
  const auto spheres = b.unit_constraints();
  const Quat nu = subs(ec.n(), ec.to_body());
  const Vec3 d = subs(ec.d(), ec.to_body());
  const Vec3 u{{symbol("u1"), symbol("u2"), symbol("u3")}};
  // ε_X of (2.5)+(2.7) or (2.6)+(2.8) with the free control u.
  const Vec3 rate_x = inertial ? b.omega_x - b.omega_z : d;
  const Vec3 eps = inertial ? b.eps_z + rotate_by_conjugate(b.lambda, u) - cross(b.omega_x, rate_x)
                            : (conj(nu) * Quat::from_vector(b.eps_z) * nu).v + u + cross(b.omega_x, d);
  const VectorField field = closed_loop_field(b, eps, std::vector<ex>(b.state_symbols().size(), ex(0)));
  const Quat dq = Quat::from_vector(d);
  const Quat l2 = time_derivative(nu, field) - ex(1) / 2 * (inertial ? dq * nu : nu * dq);
  bool l2_holds = true, l3_holds = true;
  for (int i = 0; i < 4; ++i) l2_holds = l2_holds && vanishes_on(l2[i], spheres);
  for (int i = 0; i < 3; ++i) l3_holds = l3_holds && vanishes_on(time_derivative(d[i], field) - u[i], spheres);
  return {{"(L2)", variant, l2_holds}, {"(L3)", variant, l3_holds}};
}

}  // namespace etalon::symbolic

#include "symbolic/law.hpp"

namespace etalon::symbolic {

namespace {

// The law's error steps kept as symbols and the map that turns them into error coordinates.
void error_steps(const LawOutputs& out, const ErrorCoordinates& ec, GiNaC::lst& keep,
                 GiNaC::exmap& sub) {
  sub = ec.to_error();
  const Quat nu = ec.nu_star();
  const Vec3 rate = ec.rate_error_x();
  for (int i = 0; i < 4; ++i) keep.append(out.nu_star[i]), sub[out.nu_star[i]] = nu[i];
  for (int i = 0; i < 3; ++i) keep.append(out.rate_error[i]), sub[out.rate_error[i]] = rate[i];
  if (ec.inertial() && out.nu)
    for (int i = 0; i < 4; ++i) keep.append((*out.nu)[i]), sub[(*out.nu)[i]] = ec.n()[i];
  if (ec.inertial() && out.rate_error_xi)
    for (int i = 0; i < 3; ++i) keep.append((*out.rate_error_xi)[i]), sub[(*out.rate_error_xi)[i]] = ec.d()[i];
}

}  // namespace

ex in_error_coordinates(const ex& e, const LawOutputs& out, const Program& prog,
                        const ErrorCoordinates& ec) {
  GiNaC::lst keep;
  GiNaC::exmap sub;
  error_steps(out, ec, keep, sub);
  return prog.flatten_except(e, keep).subs(sub);
}

LawInErrorCoordinates in_error_coordinates(const LawOutputs& out, const Program& prog,
                                           const ErrorCoordinates& ec) {
  GiNaC::lst keep;
  GiNaC::exmap sub;
  error_steps(out, ec, keep, sub);
  auto convert = [&](const ex& e) { return prog.flatten_except(e, keep).subs(sub); };
  LawInErrorCoordinates r;
  for (int i = 0; i < 3; ++i) r.stabilizing[i] = convert(out.stabilizing[i]), r.eps_x[i] = convert(out.eps_x[i]);
  for (const ex& s : out.state_rates) r.state_rates.push_back(convert(s));
  return r;
}

}  // namespace etalon::symbolic
