#pragma once
// The orbital frame on an elliptic orbit as the program (sec. 4): Z3 along the geocentric vertical
// (outward, away from the centre), Z1 in the orbit plane along the track (local horizontal, in
// the direction of motion), Z2 = Z3 × Z1 along the orbit normal. Then
//   λ°(t) = λ°(t0)∘[cos(Δϑ/2) + i2 sin(Δϑ/2)],  Δϑ = ϑ(t) − ϑ(t0),
//   ω_Z° = c r⁻² i2,  ε_Z° = −2 (e c²/p) r⁻³ sin ϑ i2,
// with ϑ̇ = c r⁻² (the paper's "φ_rr = c r⁻²" lost the overdot) and r = p/(1 + e cos ϑ) from
// KeplerOrbit. λ°(t0) fixes the orbit plane and the radius direction at t0 in ξ.
#include "etalon/runtime/flight/kepler_orbit.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

namespace etalon {

class OrbitalFrameProgram final : public ProgramMotion {
 public:
  // lambda0 unit, else std::invalid_argument.
  OrbitalFrameProgram(const KeplerOrbit& orbit, const Eigen::Quaterniond& lambda0);
  ProgramSample at(double t) const override;

  const KeplerOrbit& orbit() const noexcept { return orbit_; }
  // The unit geocentric radius vector (Z3 of the program frame) in ξ at t, and r(t).
  Eigen::Vector3d radial_direction(double t) const;
  double radius(double t) const;

 private:
  KeplerOrbit orbit_;
  Eigen::Quaterniond lambda0_;
};

}  // namespace etalon
