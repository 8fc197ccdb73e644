#pragma once
// One run of a campaign, reduced to the figures a reviewer reads. The continuous loop hands every
// accepted integrator step (fly_closed_loop), the sampled loop every control step (fly_onboard);
// the figures are taken there, never at forced output stops, and nothing of the run is stored.
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/scenario/fly.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

namespace etalon {

enum class RunOutcome {
  converged,      // flown to the end, final φ and |Δω_X| within the criteria
  not_converged,  // flown to the end, outside the criteria
  failed,         // an exception during the run (LoopDivergence, ControllerDivergence, a law's
                  // refusal of a state it reached): counted with its message, the campaign goes on
  refused,        // the run's inputs were refused before it flew (unstable drawn gains, a start a
                  // singular law refuses, a body or program a model refuses): never flown
};
const char* to_string(RunOutcome outcome);

struct RunResult {
  std::uint64_t run = 0;
  RunOutcome outcome = RunOutcome::refused;
  std::string message;            // the refusal or exception; empty otherwise
  double phi0_deg = 0;            // initial error angle φ(0), degrees in [0, 180]
  double rate0 = 0;               // |Δω_X(0)|, rad/s
  double settling_time = INFINITY;  // s; infinite when φ never stays under settle_deg
  double peak_rate = 0;           // max |Δω_X|, rad/s (the body's rate relative to the program)
  double peak_torque = 0;         // max |U_X|, N m
  double max_mu_error = 0;        // max |μ − μ_exact| over the samples (continuous: the exactness
                                  // claim; sampled: the offset the finite rate costs); 0 for a
                                  // baseline, which has no exact transient (max_phi_deviation_deg)
  double final_error_deg = 0;     // φ at the end (or at the failure)
  double final_rate = 0;          // |Δω_X| at the end
  double end_time = 0;            // s: the duration, or the time of the failure
  std::uint64_t samples = 0;      // accepted steps or control steps observed
  double saturated_time = 0;      // s the actuators delivered less than commanded (0: never)
  // The settling time the law predicts for itself (the same criterion on the predicted φ(t)): of the
  // exact transient for the paper's laws (exact_transient.hpp, φ by error_angle_deg), of the
  // small-angle linearization for a baseline (small_angle_prediction.hpp, approximate). INFINITY if
  // the predicted φ is still above settle_deg at the end.
  double predicted_settling_time = INFINITY;
  double max_phi_deviation_deg = 0;  // max |φ − φ_predicted| over the samples, degrees
  std::uint64_t sign_switches = 0;   // changes of a baseline's sign (LoopSample::sign); 0 for the paper's laws
  bool flown() const noexcept { return outcome != RunOutcome::refused; }
};

// The gyro the sampled controller reads in run `draw`: the campaign's GyroErrors with the drawn
// bias added, its normals from the run's stream "gyro.noise"; a fresh one restarts the sequence.
RateSensor campaign_gyro(const Campaign& campaign, const RunDraw& draw);
// The attitude sensor of run `draw` (campaign.fix_noise_rad, normals from the run's stream
// "attitude_sensor.noise"); empty when the campaign has none.
std::function<Eigen::Quaterniond(double, const Eigen::Quaterniond&)> campaign_attitude(const Campaign& campaign,
                                                                                      const RunDraw& draw);

// The run of law `law` on `draw` (draw_run): built (build_run; a refusal gives
// RunOutcome::refused), flown by fly() with the run's own gyro and attitude-sensor streams,
// reduced. Never throws for anything the run meets. `rows`: the flight itself, its rows every
// output_interval kept (--replay: the rows of the flight the figures come from). `seat`: the
// lockstep group whose lanes take the continuous loop's steps (lockstep.hpp), the same figures.
RunResult fly_run(const Campaign& campaign, std::size_t law, const RunDraw& draw, FlownRun* rows = nullptr,
                  StepSeat* seat = nullptr);

}  // namespace etalon
