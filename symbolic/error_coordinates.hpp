#pragma once
// Error coordinates (docs/math.md §9): the unit error quaternion n and the rate error d in the frame of
// the law's variant — δ: n = ν = λ∘λ̄°, d = δω_ξ = λ∘(ω_X − ω_Z°)∘λ̄;  Δ: n = ν* = λ̄°∘λ,
// d = Δω_X = ω_X − ν̄*∘ω_Z°∘ν* — as fresh symbols. With the lemmas
//   (L2) 2ṅ = d∘n (δ), 2ṅ = n∘d (Δ);
//   (L3) ḋ = u when ε_X = ε_Z° + λ̄∘u∘λ − ω_X × δω_X (2.5), (2.7)   (δ),
//        ḋ = u when ε_X = ν̄*∘ε_Z°∘ν* + u + ω_X × Δω_X (2.6), (2.8) (Δ),
// proved once in body coordinates, a law's closed loop is a handful of symbols: n, d, s, ω0 and the
// control u, with the body's other coordinates (λ° for Δ, λ for δ; ω_Z°) left free.
#include "symbolic/controlled_body.hpp"
#include "symbolic/law_shape.hpp"

#include <string>
#include <utility>
#include <vector>

namespace etalon::symbolic {

class ErrorCoordinates {
 public:
  explicit ErrorCoordinates(const ControlledBody& body);

  bool inertial() const { return inertial_; }
  const Quat& n() const { return n_; }
  const Vec3& d() const { return d_; }
  // Body symbols in error coordinates — Δ: λ = λ°∘n, ω_X = d + n̄∘ω_Z°∘n; δ: λ° = n̄∘λ,
  // ω_X = λ̄∘d∘λ + ω_Z° — for substitution into a law's expressions.
  const GiNaC::exmap& to_error() const { return to_error_; }
  // n, d in body coordinates (unit_error and the rate error) — the inverse map.
  const GiNaC::exmap& to_body() const { return to_body_; }
  // ν* = λ̄°∘λ and the rate error in body axes (δω_X or Δω_X), in error coordinates.
  Quat nu_star() const;
  Vec3 rate_error_x() const;
  // ω_X in error coordinates.
  Vec3 omega_x() const;
  // The unit constraints: ‖n‖ = 1 and ‖λ°‖ = 1 (Δ) or ‖λ‖ = 1 (δ).
  std::vector<std::pair<GiNaC::symbol, ex>> constraints() const;
  // The unit constraint of the body's quaternion that the field does not move: ‖λ‖ = 1 (δ) or
  // ‖λ°‖ = 1 (Δ), the second of constraints().
  std::pair<GiNaC::symbol, ex> fixed_sphere() const;
  // e reduced modulo fixed_sphere() (equal to e on that sphere); e itself unless e is a polynomial
  // in that quaternion's scalar part (its other factors may be fractions).
  ex reduce_on_fixed_sphere(const ex& e) const;
  // to_error() and to_body() compose to the identity on the spheres both ways: n, d taken to the
  // body and back are n, d (modulo constraints()), and λ (Δ) or λ° (δ), ω_X taken to error
  // coordinates and back are themselves (modulo ‖λ‖ = ‖λ°‖ = 1). The components that are not; empty
  // when it holds. A wrong substitution cancels in the algebraic path, which uses only to_error().
  std::vector<std::string> round_trip_failures() const;
  // The field (L2), (L3) with control u and the states' rates.
  VectorField field(const Vec3& u, const std::vector<ex>& state_rates) const;
  // The stabilizing acceleration δε_X / Δε_X that gives control u by (L3), and back.
  Vec3 stabilizing(const Vec3& u) const;
  Vec3 control(const Vec3& stabilizing) const;

 private:
  const ControlledBody* b_;
  bool inertial_;
  Quat n_;
  Vec3 d_;
  GiNaC::exmap to_error_, to_body_;
};

struct LemmaReport {
  std::string name;      // "(L2)", "(L3)"
  std::string variant;   // "delta" or "Delta"
  bool holds = false;
};
// (L2) and (L3) for the body's variant, proved in body coordinates modulo the unit spheres.
std::vector<LemmaReport> prove_error_lemmas(const ControlledBody& body);

// e (a polynomial over powers of the denominators) reduced modulo `constraints` after clearing
// denominators: zero exactly when e vanishes on the spheres.
bool vanishes_on(const ex& e, const std::vector<std::pair<GiNaC::symbol, ex>>& constraints);

}  // namespace etalon::symbolic

namespace etalon::symbolic {
class Program;
struct LawOutputs;
// A law's outputs in error coordinates: its steps flattened except its ν* and rate-error steps,
// those replaced by their error-coordinate values, and the remaining body symbols by to_error().
struct LawInErrorCoordinates {
  Vec3 stabilizing, eps_x;
  std::vector<ex> state_rates;
};
LawInErrorCoordinates in_error_coordinates(const LawOutputs& out, const Program& program,
                                           const ErrorCoordinates& coordinates);
// Any expression over the law's steps and inputs, converted the same way.
ex in_error_coordinates(const ex& e, const LawOutputs& out, const Program& program,
                        const ErrorCoordinates& coordinates);
}  // namespace etalon::symbolic
