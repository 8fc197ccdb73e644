#pragma once
// The unit-norm constraints ‖λ‖ = ‖λ°‖ = 1 as algebra: reduction of a polynomial modulo
// x0² = 1 − x1² − x2² − x3² (its remainder on division by the monic x0² + … − 1), and exact rational
// points of the sphere for the independent numeric witness.
#include <ginac/ginac.h>

#include <array>
#include <random>
#include <utility>
#include <vector>

namespace etalon::symbolic {

// Remainder of the polynomial p on division by x0² − rest (monic in x0): degree ≤ 1 in x0.
GiNaC::ex reduce_modulo(const GiNaC::ex& p, const GiNaC::symbol& x0, const GiNaC::ex& rest);
// Successive reduction by every constraint, in order (λ0 first, then λ°0).
GiNaC::ex reduce_modulo(const GiNaC::ex& p,
                        const std::vector<std::pair<GiNaC::symbol, GiNaC::ex>>& constraints);

// The exact value of e with every symbol replaced by its value in `point`: the number
// e.subs(point) evaluates to, computed bottom-up in exact rational arithmetic with each shared
// subexpression (the closed loop's derivatives share their factors) evaluated once, not once per
// occurrence. Throws std::logic_error when e keeps a symbol that `point` does not give, and as subs
// does where a denominator vanishes at the point.
GiNaC::numeric exact_value(const GiNaC::ex& e, const GiNaC::exmap& point);

// Random non-zero rationals with small numerators and denominators.
class RationalSampler {
 public:
  explicit RationalSampler(unsigned seed) : rng_(seed) {}
  GiNaC::numeric uniform(int lo, int hi);   // p/q, not an integer, lo ≤ p/q ≤ hi
  // A rational point of the unit 3-sphere by inverse stereographic projection of a rational 3-point.
  std::array<GiNaC::numeric, 4> unit_quaternion();

 private:
  std::mt19937 rng_;
};

}  // namespace etalon::symbolic
