// A campaign from outside etalon, on the installed etalon::campaign (oneTBB): 16 dispersed starts
// of (5.7)-(5.12) flown on one thread and on two. A run is a pure function of (seed, run index), so
// both give the same figures bit for bit; every run converges and settles when the law's own exact
// transient says it does.
#include <etalon/runtime/campaign/campaign_runner.hpp>
#include <etalon/runtime/flight/program_motion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

int main() {
  using namespace etalon;
  Eigen::Matrix3d inertia;
  inertia << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  // The campaign's one law: its nominal run at rest, 60 s, the continuous law at 1e-10.
  RunSpec run(LoopSetup{Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), InertiaTensor(inertia)});
  run.program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
  run.torque = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
  run.initial = BodyState{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};
  run.duration = 60;
  run.tolerances = {1e-10, 1e-10};
  Campaign campaign;
  campaign.laws = {run};
  campaign.seed = 7;
  campaign.dispersions.attitude = AttitudeDispersion{AttitudeDispersion::Kind::angle, {10, 170}};
  campaign.dispersions.rate = RateDispersion{{0, 0.1}};
  require_valid_campaign(campaign);

  const std::vector<std::uint64_t> runs = run_indices(16);
  const CampaignResults one = run_campaign(campaign, runs, 1), two = run_campaign(campaign, runs, 2);
  bool identical = true;
  std::size_t converged = 0;
  double settling_gap = 0, mu_error = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunResult &a = one.by_law[0][i], &b = two.by_law[0][i];
    identical = identical && a.run == b.run && a.settling_time == b.settling_time &&
                a.peak_torque == b.peak_torque && a.max_mu_error == b.max_mu_error && a.samples == b.samples;
    if (a.outcome == RunOutcome::converged) ++converged;
    settling_gap = std::max(settling_gap, std::abs(a.settling_time - a.predicted_settling_time));
    mu_error = std::max(mu_error, a.max_mu_error);
  }
  std::printf("campaign: %zu runs of law_5_7_5_12, %zu converged, settling within %.2g s of the exact "
              "transient's, max |mu - mu_exact| %.2g, 1 and 2 threads identical: %s\n",
              runs.size(), converged, settling_gap, mu_error, identical ? "yes" : "no");
  return identical && converged == runs.size() && settling_gap < 1e-8 && mu_error < 1e-10 ? 0 : 1;
}
