#pragma once
// etalon's flight library, the main header: every flight header, and the conventions they share.
// Installed as <etalon/runtime/flight/flight.hpp> (find_package(etalon) COMPONENTS flight, or
// pkg-config etalon-flight); the simulation and design libraries have their own headers under
// <etalon/runtime/simulation/...> and <etalon/runtime/design/...>.
//
// Conventions (Chelnokov 2002; the README's "Conventions" section says the same)
//   Quaternions   scalar first, q = q0 + q1 i1 + q2 i2 + q3 i3, Hamilton product
//                 a∘b = a0 b0 − a_v·b_v + a0 b_v + b0 a_v + a_v × b_v, which is Eigen's
//                 Quaternion product; Eigen stores (x, y, z, w), so raw arrays go through
//                 to_vector4 / from_array (quaternion.hpp). A 3-vector is the quaternion with zero
//                 scalar part.
//   Frames        ξ inertial, X body, Z program (the desired motion). A subscript names the axes
//                 the components are in: ω_X is the body's absolute rate in body axes.
//                 v_ξ = λ∘v_X∘λ̄.
//   Attitude      λ, the unit quaternion of X relative to ξ, with 2λ̇ = λ∘ω_X (5.1); the program
//                 λ°(t) with 2λ̇° = λ°∘ω_Z°, ω̇_Z° = ε_Z° (4.1), ω_Z°, ε_Z° in program axes
//                 (ProgramSample: lambda, omega_z, eps_z).
//   Dynamics      J ω̇_X + ω_X × J ω_X = U_X + M_X: J the full symmetric tensor in body axes about
//                 the mass centre (InertiaTensor; packed J11 J22 J33 J12 J13 J23 in files), U_X the
//                 control torque and M_X the external torque the law compensates, both body axes.
//   Errors        ν = λ∘λ̄° (inertial components), ν* = λ̄°∘λ (body components),
//                 ν0 = cos(φ/2), φ ∈ [0, π] the error angle (error_angle(λ, λ°), quaternion.hpp);
//                 δω_X = ω_X − ω_Z°, Δω_X = ω_X − ν̄*∘ω_Z°∘ν* (the rate relative to the program, in
//                 X); the Gibbs vector Θ = ν_v/ν0 = e tan(φ/2); the regular laws' non-normalized
//                 N* with s = 1/|N*| and ω0 (sec. 5).
//   Units         SI: rad, rad/s, rad/s², kg m², N m, s. Scenario files take angles in degrees
//                 where a key says _deg.
//   Unit quaternions
//                 An attitude counts as unit when | |q| − 1 | ≤ unit_quaternion_tolerance = 1e-9
//                 (quaternion.hpp); every entry point refuses one beyond it (std::invalid_argument
//                 naming it) and works with q/|q| within it. A caller's own integrator must
//                 therefore normalize λ after each step and each Runge–Kutta stage it hands to a
//                 law (λ + h k is not unit to 1e-9 for h|ω| beyond about 1e-4), or use
//                 rotation_increment(ω, dt), which is unit by construction.
//   Sign          λ and −λ are one attitude; OnboardController takes λ(0) on λ°(0)'s hemisphere
//                 (ν0 ≥ 0), so the body turns the short way.
//   OnboardController(law, gains, J, lambda0): lambda0 is the attitude at the first update's
//                 time (the controller integrates the measured rate from there); s(0) = 1,
//                 ω0(0) = 0.
// Errors: a caller's mistake is std::invalid_argument naming the value; the controller's own
// divergence is etalon::ControllerDivergence (controller_divergence.hpp); after either, reset().
#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/euler_rotation_program.hpp"
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/gravity_gradient.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/kepler_orbit.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/orbital_frame_program.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/reference_program.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"
#include "etalon/runtime/flight/tracking_program.hpp"
