#pragma once
// The generated law closing the loop on Simbody's rigid-body dynamics.
//
// One MobilizedBody::Free in a MultibodySystem, gravity off, body inertia the full (non-diagonal)
// tensor J about the mass centre at the body origin. Two Force::Custom elements act on it:
//   - the control: at every evaluation it reads λ and ω_X from Simbody's state, asks the program for
//     (λ°, ω_Z°, ε_Z°)(t), evaluates the generated law through etalon::Law::evaluate and applies U_X;
//     it allocates the controller states (s, ω0; zero for a law without states) as Simbody z variables in realizeTopology and
//     supplies their derivatives (ṡ, ω̇0) from the same law evaluation, so Simbody's integrator
//     advances body and controller together under one error control;
//   - the disturbance M_X(t, λ, ω_X), which the control is told so it compensates it.
// Simbody types stay inside the .cpp; see simbody_frames.hpp for the frame conventions. The
// configuration, samples and counts are the engines' common ones (closed_loop.hpp).
#include "verify/closed_loop.hpp"

namespace etalon {

// Builds the Simbody system for `config` and integrates it with `config.integrator` to
// `config.accuracy`. Throws std::invalid_argument for a bad configuration
// (require_valid_closed_loop) and whatever the law or Simbody throw during the run.
ClosedLoopStats run_closed_loop(const ClosedLoopConfig& config, const ClosedLoopObserver& observer);

}  // namespace etalon
