#pragma once
// `etalon design`: scalar gains p0, q0 of (5.1)-(5.6)/(5.7)-(5.12) from specifications.
//
//   etalon design --zeta Z --wn W                       damping ratio and natural frequency
//   etalon design --settling T [--band 2|5] (--overshoot PCT | --zeta Z)
//   etalon design --max-rate R --max-accel A --max-torque U  (any of them)
//                 [--zeta Z | --overshoot PCT | --zeta-range LO,HI [--zeta-points N]]
//   scenario: [--scenario FILE] [--algorithm delta|Delta] [--angle DEG] [--axis X,Y,Z]
//             [--rate-error X,Y,Z] [--program rest|coning] [--coning A1,B1,W1,A2,B2,W2]
//             [--inertia J11,J22,J33,J12,J13,J23] [--disturbance M1,M2,M3]
//   output:   [--json FILE]
// Limits together with --wn or --settling are a check: the design must meet them, else the
// request is unattainable and the fastest design within the limits at the same ζ is reported.
// Prints the gains and the predicted figures (canonical settling time and overshoot; peak rate
// error, |ε_X| and |U_X| along the scenario's exact transient). --json FILE writes
//   {"p": [p0, 0, 0, 0], "q": [q0, 0, 0, 0],
//    "predicted": {"settling_s", "overshoot" (fraction), "peak_rate", "peak_accel", "peak_torque"},
//    ...details}
// or, when the specification is unattainable, {"error", "closest": {"p", "q", "predicted"}}.
//
// Exit status: 0 designed; 2 bad input (the message names the value); 3 a request only a
// marginal or unstable loop could meet; 4 unattainable specification (with the closest figures).
#include "app/cli/exit_status.hpp"
#include <CLI/CLI.hpp>

namespace etalon::app {

inline constexpr int kDesignBadInput = kBadInput;

// Adds the `design` subcommand to app. Its callback (run by app.parse) prints the report, or the
// error on stderr and then throws CLI::RuntimeError(status), which CLI::App::exit turns into the
// exit status without printing anything more: main's usual
//   try { app.parse(argc, argv); } catch (const CLI::ParseError& e) { return app.exit(e); }
// returns it.
CLI::App* add_design_command(CLI::App& app);

}  // namespace etalon::app
