#include "symbolic/unit_sphere.hpp"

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
