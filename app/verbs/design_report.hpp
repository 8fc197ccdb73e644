#pragma once
// What `etalon design` prints of a design (design_command.hpp), on stdout and as the --json objects:
// a scalar design's gains, ζ and ω_n, predicted settling time and overshoot and peaks along the
// scenario's exact transient; quaternion gains of chosen roots slowed to a torque limit.
#include "etalon/runtime/design/limit_design.hpp"
#include "etalon/runtime/design/torque_bounded_gains.hpp"
#include "etalon/runtime/scenario/design_scenario.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace etalon::app {

// A figure as the design prints it ("%.6g").
std::string design_figure(double x);

// {"p", "q", "predicted", "zeta", "omega_n", "regime", "band", "peak_times_s", "horizon_s"}.
nlohmann::json figures_json(const GainDesign& d);
// The finite limits only ({} when none is given).
nlohmann::json limits_json(const Limits& l);
nlohmann::json scenario_json(const ScenarioSpec& s);

// The report on stdout: `mode`, the scenario, the gains and the predicted figures against `limits`.
void print_design(const std::string& mode, const ScenarioSpec& spec, const GainDesign& d, const Limits& limits);

// The roots' gains scaled by c until the peak |U_X| on the scenario file's case is within max_torque.
void print_torque_bounded_design(const ScaledQuaternionGains& g, double max_torque, const std::string& scenario_file,
                                 const char* law);
nlohmann::json torque_bounded_json(const ScaledQuaternionGains& g, double max_torque);

}  // namespace etalon::app
