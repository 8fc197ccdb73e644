#include "symbolic/unit_sphere.hpp"

#include <stdexcept>
#include <unordered_map>

namespace etalon::symbolic {
using GiNaC::ex;

ex reduce_modulo(const ex& p, const GiNaC::symbol& x0, const ex& rest) {
  const ex e = GiNaC::expand(p);
  const int deg = e.degree(x0);
  ex r = 0;
  for (int k = 0; k <= deg; ++k) {
    const ex c = e.coeff(x0, k);
    if (c.is_zero()) continue;
    r += c * GiNaC::pow(rest, k / 2) * GiNaC::pow(x0, k % 2);
  }
  return GiNaC::expand(r);
}

ex reduce_modulo(const ex& p, const std::vector<std::pair<GiNaC::symbol, ex>>& constraints) {
  ex r = p;
  for (const auto& [x0, rest] : constraints) r = reduce_modulo(r, x0, rest);
  return r;
}

namespace {

// Keyed by node; each entry holds its node, so that no address is freed and reused while the memo
// lives (e.op(i) of a sum or product may build a temporary).
using Memo = std::unordered_map<const GiNaC::basic*, std::pair<ex, GiNaC::numeric>>;

GiNaC::numeric value(const ex& e, const GiNaC::exmap& point, Memo& memo) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e);
  const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
  if (const auto it = memo.find(node); it != memo.end()) return it->second.second;
  GiNaC::numeric v;
  if (GiNaC::is_exactly_a<GiNaC::symbol>(e)) {
    const auto it = point.find(e);
    if (it == point.end() || !GiNaC::is_exactly_a<GiNaC::numeric>(it->second))
      throw std::logic_error("exact_value: no value for the symbol " + GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    v = GiNaC::ex_to<GiNaC::numeric>(it->second);
  } else if (GiNaC::is_exactly_a<GiNaC::add>(e)) {
    v = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) v += value(e.op(i), point, memo);
  } else if (GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    v = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) v *= value(e.op(i), point, memo);
  } else if (GiNaC::is_exactly_a<GiNaC::power>(e) && GiNaC::is_exactly_a<GiNaC::numeric>(e.op(1)) &&
             GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
    const GiNaC::numeric base = value(e.op(0), point, memo);
    const GiNaC::numeric& k = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
    // As power::eval: an exact zero to a negative power is a vanishing denominator.
    if (base.is_zero() && k.is_negative()) throw GiNaC::pole_error("exact_value: division by zero", 1);
    v = base.power(k);
  } else {   // anything else (a non-integer power, a function): GiNaC's own evaluation
    const ex s = e.subs(point);
    if (!GiNaC::is_a<GiNaC::numeric>(s)) throw std::logic_error("exact_value: not a number at the point");
    v = GiNaC::ex_to<GiNaC::numeric>(s);
  }
  memo.emplace(node, std::make_pair(e, v));
  return v;
}

}  // namespace

GiNaC::numeric exact_value(const ex& e, const GiNaC::exmap& point) {
  Memo memo;
  return value(e, point, memo);
}

GiNaC::numeric RationalSampler::uniform(int lo, int hi) {
  std::uniform_int_distribution<int> den(2, 9);
  const int q = den(rng_);
  std::uniform_int_distribution<int> num(lo * q, hi * q);
  // Never an integer (so never 0 or ±1): a witness point must be generic — a term times ω0 must not
  // vanish, and a stray factor of s must not hide behind s = 1.
  for (;;)
    if (const int p = num(rng_); p % q != 0) return GiNaC::numeric(p, q);
}

std::array<GiNaC::numeric, 4> RationalSampler::unit_quaternion() {
  const GiNaC::numeric a = uniform(-2, 2), b = uniform(-2, 2), c = uniform(-2, 2);
  const GiNaC::numeric n = a * a + b * b + c * c;
  const GiNaC::numeric d = 1 + n;
  return {(1 - n) / d, 2 * a / d, 2 * b / d, 2 * c / d};
}

}  // namespace etalon::symbolic
