#pragma once
// `etalon roots --p P0,P1,P2,P3 --q Q0,Q1,Q2,Q3 [--json FILE]`: the quaternion gains p, q of (1.3)/(1.7).
// Prints the two roots of (3.9) (by (3.10)-(3.13)), the verdict of each stability test of sec. 3.2,
// the eight eigenvalues of the 8×8 first-order form of (1.11) (EigenSolver), and the decay rates
// −z_i0 and frequencies |z_iv| of the transient (3.8). --json FILE writes
//   {"roots": [[z10, z11, z12, z13], [z20, …]], "eigenvalues": [[re, im], …], "stable": bool,
//    "tests": {"roots": bool, "routh_hurwitz": bool, "sufficient_3_15": bool}, …details}
// "stable" is the printed Routh–Hurwitz verdict (coefficients only, no root finding).
// Exit status: 0 for every well-formed pair, stable or not; 2 malformed input (the message names the
// option and the value).
#include "app/cli/exit_status.hpp"
#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <string>

namespace etalon::app {

inline constexpr int kRootsBadInput = kBadInput;

// "a,b,c,d": exactly four comma-separated finite numbers, else std::invalid_argument naming
// `option` and the offending text.
Eigen::Vector4d parse_quaternion(const std::string& text, const std::string& option);

// The report for p, q on stdout (and in json_path unless empty); returns the exit status.
int run_roots(const Eigen::Vector4d& p, const Eigen::Vector4d& q, const std::string& json_path);

// Adds the `roots` subcommand to app. Its callback (run by app.parse) prints the report, or the
// error on stderr and then throws CLI::RuntimeError(status), which CLI::App::exit turns into the
// exit status without printing more, through main's usual
//   try { app.parse(argc, argv); } catch (const CLI::ParseError& e) { return app.exit(e); }
CLI::App* add_roots_command(CLI::App& app);

}  // namespace etalon::app
