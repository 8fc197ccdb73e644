#define BOOST_TEST_MODULE runtime_lockstep
// The campaign engine's lockstep lanes (runtime/campaign/lockstep_group.hpp,
// runtime/simulation/lockstep.hpp): every run of a campaign flown in lanes has the figures, verdict
// and message of the same run flown alone (its own Odeint steppers and scalar right-hand sides), to
// the bit, for every dispersion, plant imperfection, sensor, program and law family, on the
// continuous and the sampled loop;
// the lanes do take the steps (the comparison is not the fallback against itself); a run the lanes
// cannot take to the bit (a diverging state) leaves its steps to the run and reports the same
// divergence; and fly_in_lockstep flies every run once, in any lane count, refusing a bad one.
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/lockstep_group.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

// A campaign file written from its text (the laws and the keys that make the case).
// Continuous for 30 s, 20 runs; or the sampled controller at 50 Hz for 6 s, 6 runs.
CampaignFile campaign_of(const std::string& name, const std::string& keys, bool sampled = false) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("etalon_lockstep_" + std::to_string(::getpid()) + "_" + name + ".json"))
          .string();
  std::ofstream(path) << "{\n" << keys << ",\n  \"inertia\": [12, 9, 7, -1.5, 0.8, -0.6],\n"
                      << (sampled ? "  \"controller\": {\"rate_hz\": 50}, \"duration\": 6,\n"
                                  : "  \"controller\": \"continuous\", \"duration\": 30,\n")
                      << "  \"criteria\": {\"final_error_deg\": 1, \"final_rate_rad_s\": 1e-2, \"settle_deg\": 1},\n"
                      << "  \"runs\": " << (sampled ? 6 : 20) << ", \"seed\": 29\n}\n";
  CampaignFile f = load_campaign(path);
  std::filesystem::remove(path);
  return f;
}

const char* const regular_laws = R"J("laws": [
    {"law": "(2.17)", "gains": {"p": [1.0, 0.05, -0.03, 0.02], "q": [0.25, 0.01, 0.02, -0.01]}},
    {"law": "(2.22)+(2.23)", "gains": {"p": [1.0, 0.05, -0.03, 0.02], "q": [0.25, 0.01, 0.02, -0.01]}},
    {"law": "(5.1)-(5.6)", "gains": {"p0": 1.0, "q0": 0.25}},
    {"law": "(5.7)-(5.12)", "gains": {"p0": 1.0, "q0": 0.25}}])J";

const char* const singular_laws = R"J("laws": [
    {"law": "(2.1)+(2.5)", "gains": {"P0": [1, 1, 1], "p_v": [0, 0, 0], "Q0": [0.25, 0.25, 0.25], "q_v": [0, 0, 0]}},
    {"law": "(2.4)+(2.6)", "gains": {"P0": [1, 1.2, 0.9], "p_v": [0.1, 0, 0], "Q0": [0.25, 0.3, 0.25], "q_v": [0, 0.05, 0]}},
    {"law": "(2.11)", "gains": {"p0": 1.0, "q0": 0.25}},
    {"law": "(2.14)", "gains": {"p0": 1.0, "q0": 0.25}}])J";

struct Case {
  std::string name, keys;
  bool sampled;
};

// The cases: each dispersion of a campaign, the plant's imperfections, the sensors, moving programs
// and the disturbances the law compensates, over the regular and the singular laws, both loops.
std::vector<Case> cases() {
  const std::string rest = R"J("program": {"type": "rest", "attitude": [1, 0, 0, 0]}, "angle_deg": 0, "axis": [1, 0, 0])J";
  return {
      {"regular_so3_body", std::string(regular_laws) + ",\n" + rest + R"J(, "disturbance": "none",
  "dispersions": {"attitude": "so3", "rate": {"magnitude": [0, 1]},
                  "inertia": {"distribution": "uniform", "relative": [-0.2, 0.2], "axes": "so3"}})J", false},
      {"singular_to_179", std::string(singular_laws) + ",\n" + rest + R"J(, "disturbance": "none",
  "dispersions": {"attitude": {"angle_deg": [120, 179.8]}, "rate": {"magnitude": [0, 0.5]}})J", false},
      {"gains_model_limits", std::string(regular_laws) + ",\n" + rest + R"J(, "disturbance": [0.01, -0.02, 0.005],
  "model": {"inertia": [11, 9.5, 7.2, -1.4, 0.7, -0.5], "unmodelled_disturbance": {"constant": [0.002, 0.001, -0.003]}},
  "actuator": {"max_torque": 2.0, "limit": "box"},
  "dispersions": {"attitude": {"angle_deg": [0, 170]}, "rate": {"magnitude": [0, 0.3]},
                  "gains": {"p0": [0.8, 1.2], "q0": [0.2, 0.3], "relative": 0.1},
                  "inertia": {"distribution": "normal", "sigma": 0.05}})J", false},
      {"coning_program", std::string(regular_laws) + R"J(,
  "program": {"type": "coning", "attitude": [1, 0, 0, 0], "theta1": [0.01, 0.2, 0.3], "theta2": [-0.02, 0.1, 0.5]},
  "angle_deg": 0, "axis": [1, 0, 0], "disturbance": "none", "actuator": {"max_torque": 3.0, "limit": "norm"},
  "dispersions": {"attitude": "so3", "rate": {"magnitude": [0, 0.5]},
                  "program": {"theta1.amplitude": [0.1, 0.3], "theta2.frequency": [0.2, 0.6]}})J", false},
      {"orbital_gravity_gradient", std::string(singular_laws) + R"J(,
  "program": {"type": "orbital", "parameter_m": 7.0e6, "eccentricity": 0.1, "attitude0": [1, 0, 0, 0]},
  "angle_deg": 0, "axis": [1, 0, 0], "disturbance": "gravity_gradient",
  "dispersions": {"attitude": {"angle_deg": [0, 150]}, "rate": {"magnitude": [0, 0.2]},
                  "program": {"eccentricity": [0, 0.2]}})J", false},
      {"sampled_gyro_fixes", std::string(regular_laws) + ",\n" + rest + R"J(, "disturbance": "none",
  "gyro": {"noise_rad_s": 1e-4, "bias_walk_rad_s_per_sqrt_s": 1e-6},
  "attitude_sensor": {"rate_hz": 10, "noise_rad": 4.8e-5, "fix_gain": 1, "bias_gain": 0.25},
  "dispersions": {"attitude": {"angle_deg": [10, 120]}, "rate": {"magnitude": [0, 0.3]},
                  "gyro_bias": {"magnitude": [5e-4, 1e-3]}})J", true},
      {"sampled_limits_model_coning", std::string(regular_laws) + R"J(,
  "program": {"type": "coning", "attitude": [1, 0, 0, 0], "theta1": [0.01, 0.2, 0.3], "theta2": [-0.02, 0.1, 0.5]},
  "angle_deg": 0, "axis": [1, 0, 0], "disturbance": [0.01, -0.02, 0.005],
  "model": {"inertia": [11, 9.5, 7.2, -1.4, 0.7, -0.5], "unmodelled_disturbance": {"constant": [0.002, 0.001, -0.003]}},
  "actuator": {"max_torque": 2.0, "limit": "box", "max_rate": 20},
  "dispersions": {"attitude": "so3", "rate": {"magnitude": [0, 0.5]}, "gains": {"relative": 0.1},
                  "inertia": {"distribution": "uniform", "relative": [-0.1, 0.1], "axes": "so3"},
                  "program": {"theta1.amplitude": [0.1, 0.3]}})J", true},
      {"sampled_singular", std::string(singular_laws) + ",\n" + rest + R"J(, "disturbance": "none",
  "gyro": {"noise_rad_s": 1e-4},
  "dispersions": {"attitude": {"angle_deg": [100, 179.8]}, "rate": {"magnitude": [0, 0.3]}})J", true},
  };
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void require_same_runs(const CampaignResults& alone, const CampaignResults& lanes, const std::string& what) {
  BOOST_TEST_REQUIRE(alone.by_law.size() == lanes.by_law.size());
  std::size_t compared = 0, flown = 0;
  for (std::size_t law = 0; law < alone.by_law.size(); ++law)
    for (std::size_t i = 0; i < alone.by_law[law].size(); ++i) {
      const RunResult &a = alone.by_law[law][i], &b = lanes.by_law[law][i];
      const bool equal = a.run == b.run && a.outcome == b.outcome && a.message == b.message &&
                         same(a.phi0_deg, b.phi0_deg) && same(a.rate0, b.rate0) &&
                         same(a.settling_time, b.settling_time) && same(a.peak_rate, b.peak_rate) &&
                         same(a.peak_torque, b.peak_torque) && same(a.max_mu_error, b.max_mu_error) &&
                         same(a.final_error_deg, b.final_error_deg) && same(a.final_rate, b.final_rate) &&
                         same(a.end_time, b.end_time) && a.samples == b.samples &&
                         same(a.saturated_time, b.saturated_time) &&
                         same(a.predicted_settling_time, b.predicted_settling_time) &&
                         same(a.max_phi_deviation_deg, b.max_phi_deviation_deg) && a.sign_switches == b.sign_switches;
      BOOST_TEST(equal, what << ": law " << law << " run " << a.run << " differs in lanes (" << to_string(a.outcome)
                             << " " << a.max_mu_error << " vs " << to_string(b.outcome) << " " << b.max_mu_error << ")");
      ++compared;
      flown += a.flown();
    }
  BOOST_TEST(compared > 0u);
  BOOST_TEST(flown > compared / 2, what << ": " << flown << " of " << compared << " runs flown");
}

std::size_t failed_runs(const CampaignResults& r) {
  std::size_t failed = 0;
  for (const auto& law : r.by_law)
    for (const RunResult& run : law) failed += run.outcome == RunOutcome::failed;
  return failed;
}

// A seat that counts the steps its group took and left.
struct CountingSeat final : StepSeat {
  StepSeat* inner = nullptr;
  std::size_t taken = 0, left = 0;
  void await(LockstepStep& step) override {
    inner->await(step);
    (taken_by_group(step) ? taken : left) += 1;
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(every_continuous_case_is_the_same_run_in_lanes) {
  for (const auto& [name, keys, sampled] : cases()) {
    BOOST_TEST_CONTEXT(name) {
      const CampaignFile f = campaign_of(name, keys, sampled);
      const std::vector<std::uint64_t> runs = run_indices(f.runs);
      const CampaignResults alone = run_campaign(f.campaign, runs, 1, 1);
      require_same_runs(alone, run_campaign(f.campaign, runs, 2, max_lockstep_lanes), name + ", 64 lanes");
      require_same_runs(alone, run_campaign(f.campaign, runs, 1, 3), name + ", 3 lanes");
    }
  }
}

// Both loops: every step the run tries is its group's (a continuous run's accepted and rejected
// RKF78 steps; a sampled run's plant steps, at least one per control interval).
BOOST_AUTO_TEST_CASE(the_lanes_take_the_steps) {
  for (const bool sampled : {false, true}) {
  const CampaignFile f = campaign_of(sampled ? "taken_sampled" : "taken", std::string(regular_laws) + R"J(,
  "program": {"type": "rest", "attitude": [1, 0, 0, 0]}, "angle_deg": 0, "axis": [1, 0, 0], "disturbance": "none",
  "dispersions": {"attitude": "so3", "rate": {"magnitude": [0, 1]}})J", sampled);
  for (std::size_t law = 0; law < f.campaign.laws.size(); ++law) {
    std::vector<CountingSeat> seats(12);
    std::vector<RunResult> results(seats.size());
    fly_in_lockstep(seats.size(), 8, [&](std::size_t i, StepSeat& seat) {
      seats[i].inner = &seat;
      results[i] = fly_run(f.campaign, law, *draw_or_refuse(f.campaign, i).draw, nullptr, &seats[i]);
    });
    for (std::size_t i = 0; i < seats.size(); ++i) {
      const RunResult alone = fly_run(f.campaign, law, *draw_or_refuse(f.campaign, i).draw);
      BOOST_TEST(seats[i].left == 0u);
      BOOST_TEST(seats[i].taken >= alone.samples - 1, "every accepted step or control interval is a group's");
      BOOST_TEST(same(results[i].max_mu_error, alone.max_mu_error));
      BOOST_TEST(results[i].samples == alone.samples);
    }
  }
  }
}

// A run leaving the finite numbers: the lanes leave its steps to it, and it meets the divergence
// it meets alone (the same state, time and message); the runs beside it are not disturbed.
BOOST_AUTO_TEST_CASE(a_diverging_run_is_left_to_itself) {
  const CampaignFile f = campaign_of("diverging", std::string(regular_laws) + R"J(,
  "program": {"type": "rest", "attitude": [1, 0, 0, 0]}, "angle_deg": 0, "axis": [1, 0, 0], "disturbance": "none",
  "model": {"unmodelled_disturbance": {"constant": [1e9, 0, 0]}},
  "dispersions": {"attitude": "so3", "rate": {"magnitude": [0, 1]}})J");
  const std::vector<std::uint64_t> runs = run_indices(8);
  const CampaignResults alone = run_campaign(f.campaign, runs, 1, 1);
  BOOST_TEST(failed_runs(alone) > 0u, "the unmodelled torque drives runs out of the finite numbers");
  require_same_runs(alone, run_campaign(f.campaign, runs, 1, 16), "diverging, 16 lanes");
  std::vector<CountingSeat> seats(4);
  fly_in_lockstep(seats.size(), 4, [&](std::size_t i, StepSeat& seat) {
    seats[i].inner = &seat;
    fly_run(f.campaign, 0, *draw_or_refuse(f.campaign, i).draw, nullptr, &seats[i]);
  });
  for (const CountingSeat& s : seats) BOOST_TEST(s.left > 0u, "a diverging stage is left to the run");
}

// The sampled loop's plant under a torque it cannot hold in the finite numbers: the same.
BOOST_AUTO_TEST_CASE(a_diverging_sampled_run_is_left_to_itself) {
  const CampaignFile f = campaign_of("diverging_sampled", std::string(regular_laws) + R"J(,
  "program": {"type": "rest", "attitude": [1, 0, 0, 0]}, "angle_deg": 0, "axis": [1, 0, 0], "disturbance": "none",
  "model": {"unmodelled_disturbance": {"constant": [1e5, 0, 0]}},
  "dispersions": {"attitude": "so3", "rate": {"magnitude": [0, 1]}})J", true);
  const std::vector<std::uint64_t> runs = run_indices(6);
  const CampaignResults alone = run_campaign(f.campaign, runs, 1, 1);
  BOOST_TEST(failed_runs(alone) > 0u, "the unmodelled torque drives runs out of the finite numbers");
  require_same_runs(alone, run_campaign(f.campaign, runs, 1, 16), "diverging sampled, 16 lanes");
}

BOOST_AUTO_TEST_CASE(fly_in_lockstep_flies_every_run_once) {
  for (std::size_t lanes : {std::size_t{1}, std::size_t{2}, std::size_t{7}, max_lockstep_lanes}) {
    std::vector<int> flown(23, 0);
    fly_in_lockstep(flown.size(), lanes, [&](std::size_t i, StepSeat&) { ++flown[i]; });
    for (int n : flown) BOOST_TEST(n == 1);
  }
  fly_in_lockstep(0, 4, [](std::size_t, StepSeat&) { throw std::logic_error("no run to fly"); });
  require_throw_naming([] { fly_in_lockstep(3, 0, [](std::size_t, StepSeat&) {}); }, {"lanes", "0"});
  require_throw_naming([] { fly_in_lockstep(3, max_lockstep_lanes + 1, [](std::size_t, StepSeat&) {}); },
                       {"lanes", std::to_string(max_lockstep_lanes + 1)});
  // What a run lets out comes back once every run has ended, the first by index.
  std::vector<int> ended(6, 0);
  require_throw_naming<std::runtime_error>(
      [&] {
        fly_in_lockstep(ended.size(), 3, [&](std::size_t i, StepSeat&) {
          ++ended[i];
          if (i == 2 || i == 4) throw std::runtime_error("run " + std::to_string(i) + " failed");
        });
      },
      {"run 2 failed"});
  for (int n : ended) BOOST_TEST(n == 1);
  require_throw_naming([] { run_campaign(Campaign{}, run_indices(1), 1, 0); }, {"lanes", "0"});
}
