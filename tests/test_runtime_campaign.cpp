#define BOOST_TEST_MODULE runtime_campaign
// The campaign library (runtime/campaign/): its random streams against the distributions they
// claim (SO(3) by the Haar law of the angle, each quaternion component's S³ marginal and the axes
// uniform on the sphere, Kolmogorov–Smirnov), the independence of the streams,
// the physical bodies, the order statistics against the binomial tail computed here, the figures of
// a run against a dense run of the same loop, and the results' independence of the thread count.
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/campaign_summary.hpp"
#include "etalon/runtime/campaign/distributed_campaign.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string outcome(const RunResult& r) { return to_string(r.outcome); }

Eigen::Matrix3d body() {
  Eigen::Matrix3d J;
  J << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  return J;
}

// The nominal run of `law` on the rest program: from the identity at rest, on body(), no torque,
// 60 s, continuous, at the campaign runs' tolerance 1e-10.
RunSpec rest_run(const char* law, const LawGains& gains, const std::shared_ptr<const ProgramMotion>& program) {
  RunSpec spec(LoopSetup{Law::find(law), gains, InertiaTensor(body())});
  spec.program = program;
  spec.torque = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
  spec.initial = BodyState{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};
  spec.duration = 60;
  spec.tolerances = {1e-10, 1e-10};
  return spec;
}

Campaign rest_campaign(const char* law, const LawGains& gains) {
  Campaign c;
  const auto program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
  c.laws = {rest_run(law, gains, program)};
  c.environment = [program](const std::vector<std::pair<std::string, double>>&, const InertiaTensor&) {
    return Environment{program, [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); }, {}};
  };
  c.seed = 42;
  return c;
}

// P(X ≥ x) for X ~ Binomial(n, p), summed here from the terms (lgamma).
double binomial_upper_tail(std::uint64_t n, std::uint64_t x, double p) {
  double sum = 0;
  for (std::uint64_t k = x; k <= n; ++k) {
    const double lc = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
    sum += std::exp(lc + k * std::log(p) + (n - k) * std::log1p(-p));
  }
  return sum;
}

// The Kolmogorov–Smirnov statistic sup |F_n − F| of a sample against the CDF F.
template <class Cdf>
double ks_statistic(std::vector<double> x, Cdf F) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double f = F(x[k]);
    d = std::max({d, std::abs(f - static_cast<double>(k) / n), std::abs(f - static_cast<double>(k + 1) / n)});
  }
  return d;
}

// What a uniform draw on SO(3) (the unit quaternion uniform on S³) implies, beyond its angle's law:
// each quaternion component has the S³ marginal, density (2/π) √(1 − x²) on [−1, 1], CDF
// 1/2 + (x √(1 − x²) + asin x)/π; the rotation axis e (the vector part normalized) and the image
// R u of a fixed unit vector are uniform on S², so each of their components is uniform on [−1, 1]
// (Archimedes), mean 0.
struct So3Figures {
  std::array<double, 4> component_ks{};             // w, x, y, z against the S³ marginal
  std::array<double, 3> axis_ks{}, image_ks{};      // against uniform on [−1, 1]
  std::array<double, 3> axis_mean{}, image_mean{};
  double angle_ks = 0;                              // φ against (φ − sin φ)/π
};

So3Figures so3_figures(const std::vector<Eigen::Quaterniond>& draws) {
  const auto marginal = [](double x) {
    x = std::clamp(x, -1.0, 1.0);
    return 0.5 + (x * std::sqrt(1 - x * x) + std::asin(x)) / kPi;
  };
  const auto uniform = [](double x) { return std::clamp((x + 1) / 2, 0.0, 1.0); };
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.8, 0.52).normalized();
  const double n = static_cast<double>(draws.size());
  So3Figures f;
  std::array<std::vector<double>, 4> component;
  std::array<std::vector<double>, 3> axis, image;
  std::vector<double> phi;
  for (const Eigen::Quaterniond& q : draws) {
    const Eigen::Vector4d c(q.w(), q.x(), q.y(), q.z());
    const Eigen::Vector3d e = q.vec().normalized(), r = q * u;
    for (std::size_t i = 0; i < 4; ++i) component[i].push_back(c[static_cast<Eigen::Index>(i)]);
    for (std::size_t i = 0; i < 3; ++i) {
      axis[i].push_back(e[static_cast<Eigen::Index>(i)]);
      image[i].push_back(r[static_cast<Eigen::Index>(i)]);
      f.axis_mean[i] += e[static_cast<Eigen::Index>(i)] / n;
      f.image_mean[i] += r[static_cast<Eigen::Index>(i)] / n;
    }
    phi.push_back(error_angle(q, Eigen::Quaterniond::Identity()));
  }
  for (std::size_t i = 0; i < 4; ++i) f.component_ks[i] = ks_statistic(component[i], marginal);
  for (std::size_t i = 0; i < 3; ++i) {
    f.axis_ks[i] = ks_statistic(axis[i], uniform);
    f.image_ks[i] = ks_statistic(image[i], uniform);
  }
  f.angle_ks = ks_statistic(phi, [](double x) { return (x - std::sin(x)) / kPi; });
  return f;
}

}  // namespace

BOOST_AUTO_TEST_CASE(streams_are_keyed_by_seed_name_and_run_alone) {
  RandomStream a(7, "attitude", 3), b(7, "attitude", 3);
  for (int i = 0; i < 10; ++i) BOOST_TEST(a.uniform(0, 1) == b.uniform(0, 1));
  std::set<double> firsts;
  for (const auto& [seed, name, run] : {std::tuple<std::uint64_t, const char*, std::uint64_t>{7, "attitude", 3},
                                        {8, "attitude", 3}, {7, "rate", 3}, {7, "attitude", 4}, {7, "attitud", 3}})
    firsts.insert(RandomStream(seed, name, run).uniform(0, 1));
  BOOST_TEST(firsts.size() == 5u);
}

BOOST_AUTO_TEST_CASE(a_degenerate_interval_draws_its_one_value_and_advances_the_stream) {
  // [170, 170]: a fixed angle about a drawn axis (Boost's distribution would never return).
  RandomStream a(7, "attitude", 3), b(7, "attitude", 3);
  BOOST_TEST(a.uniform(170, 170) == 170.0);
  b.uniform(0, 1);
  BOOST_TEST(a.uniform(0, 1) == b.uniform(0, 1));
  Dispersions d;
  d.attitude = AttitudeDispersion{AttitudeDispersion::Kind::angle, Interval{170, 170}};
  const NominalRun nominal{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                           InertiaTensor(Eigen::Vector3d(3, 4, 5).asDiagonal().toDenseMatrix())};
  for (std::uint64_t run = 0; run < 20; ++run) {
    const RunDraw x = draw_run(11, run, d, nominal);
    BOOST_TEST(std::abs(2 * std::acos(std::min(1.0, std::abs(x.attitude_error.w()))) * 180 / 3.14159265358979323846 - 170) < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(so3_draws_follow_the_haar_law_of_the_angle) {
  // Haar measure on SO(3): the rotation angle φ has CDF (φ − sin φ)/π on [0, π]; both quaternion
  // signs equally likely. KS statistic against it, 20 000 draws: critical value 1.63/√N at 1 %.
  const int n = 20000;
  std::vector<double> phi;
  int negative = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Quaterniond q = RandomStream(1, "attitude", static_cast<std::uint64_t>(k)).rotation();
    BOOST_TEST(std::abs(q.norm() - 1) < 1e-14);
    negative += q.w() < 0;
    phi.push_back(error_angle(q, Eigen::Quaterniond::Identity()));
  }
  std::sort(phi.begin(), phi.end());
  double d = 0;
  for (int k = 0; k < n; ++k) {
    const double F = (phi[static_cast<std::size_t>(k)] - std::sin(phi[static_cast<std::size_t>(k)])) / kPi;
    d = std::max({d, std::abs(F - static_cast<double>(k) / n), std::abs(F - static_cast<double>(k + 1) / n)});
  }
  BOOST_TEST(d < 1.63 / std::sqrt(n));
  BOOST_TEST(std::abs(negative / static_cast<double>(n) - 0.5) < 0.02);
}

BOOST_AUTO_TEST_CASE(so3_draws_are_uniform_on_s3_with_axes_uniform_on_the_sphere) {
  // The campaign's draw (draw_run, attitude "so3"), 20 000 runs at seed 1: each quaternion
  // component against its S³ marginal and each component of the rotation axis and of a rotated
  // fixed vector against uniform on [−1, 1], by Kolmogorov–Smirnov (critical value 1.63/√N =
  // 0.0115 at 1 % for each statistic), their means within 4 standard errors (1/√(3N) = 0.0041)
  // of 0, beside the angle's law. A sampler drawing the same angles about one fixed axis passes
  // the angle's test and fails these.
  const int n = 20000;
  Dispersions d;
  d.attitude = AttitudeDispersion{};
  const NominalRun nominal{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), InertiaTensor(body())};
  std::vector<Eigen::Quaterniond> draws, fixed_axis;
  for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(n); ++k) {
    const Eigen::Quaterniond q = draw_run(1, k, d, nominal).attitude_error;
    draws.push_back(q);
    const double phi = error_angle(q, Eigen::Quaterniond::Identity());
    fixed_axis.push_back(make_quaternion(std::cos(phi / 2), std::sin(phi / 2) * Eigen::Vector3d(0, 0, 1)));
  }
  const double critical = 1.63 / std::sqrt(n), mean_bound = 4 / std::sqrt(3.0 * n);
  const So3Figures f = so3_figures(draws);
  BOOST_TEST_MESSAGE("S3 marginal KS: w " << f.component_ks[0] << ", x " << f.component_ks[1] << ", y "
                     << f.component_ks[2] << ", z " << f.component_ks[3] << "; axis KS " << f.axis_ks[0] << ", "
                     << f.axis_ks[1] << ", " << f.axis_ks[2] << ", means " << f.axis_mean[0] << ", " << f.axis_mean[1]
                     << ", " << f.axis_mean[2] << "; R u KS " << f.image_ks[0] << ", " << f.image_ks[1] << ", "
                     << f.image_ks[2] << "; angle KS " << f.angle_ks << " (critical " << critical << ")");
  for (std::size_t i = 0; i < 4; ++i) BOOST_TEST(f.component_ks[i] < critical, "component " << i);
  for (std::size_t i = 0; i < 3; ++i) {
    BOOST_TEST(f.axis_ks[i] < critical, "axis component " << i);
    BOOST_TEST(f.image_ks[i] < critical, "R u component " << i);
    BOOST_TEST(std::abs(f.axis_mean[i]) < mean_bound, "axis mean " << i);
    BOOST_TEST(std::abs(f.image_mean[i]) < mean_bound, "R u mean " << i);
  }
  BOOST_TEST(f.angle_ks < critical);
  // The fixed-axis sampler: the angle's law holds, the rest does not.
  const So3Figures g = so3_figures(fixed_axis);
  BOOST_TEST_MESSAGE("fixed axis: angle KS " << g.angle_ks << ", x KS " << g.component_ks[1] << ", axis z KS "
                     << g.axis_ks[2] << ", axis z mean " << g.axis_mean[2]);
  BOOST_TEST(g.angle_ks < critical);
  BOOST_TEST(g.component_ks[1] > critical);
  BOOST_TEST(g.axis_ks[2] > critical);
  BOOST_TEST(g.image_ks[0] > critical);
}

BOOST_AUTO_TEST_CASE(adding_a_dispersion_leaves_the_other_draws_unchanged) {
  const NominalRun nominal{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), InertiaTensor(body())};
  Dispersions one;
  one.attitude = AttitudeDispersion{};
  Dispersions more = one;
  more.rate = RateDispersion{{0, 1}};
  more.inertia = InertiaDispersion{InertiaDispersion::Distribution::uniform, {-0.2, 0.2}, 0, true};
  more.gains = GainDispersion{Interval{0.5, 2}, std::nullopt, 0.1};
  for (std::uint64_t run = 0; run < 50; ++run) {
    const RunDraw a = draw_run(5, run, one, nominal), b = draw_run(5, run, more, nominal);
    BOOST_TEST(a.attitude_error.coeffs() == b.attitude_error.coeffs());
    BOOST_TEST(b.rate_error.norm() <= 1.0);
  }
}

BOOST_AUTO_TEST_CASE(dispersed_bodies_are_physical_and_within_their_interval) {
  const InertiaTensor J(body());
  const NominalRun nominal{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), J};
  Dispersions d;
  d.inertia = InertiaDispersion{InertiaDispersion::Distribution::uniform, {-0.5, 0.5}, 0, true};
  const Eigen::Vector3d I0 = J.principal_moments();
  for (std::uint64_t run = 0; run < 2000; ++run) {
    const RunDraw x = draw_run(3, run, d, nominal);
    const InertiaTensor drawn(x.inertia);  // symmetric positive definite, triangle inequalities
    const Eigen::Vector3d I = drawn.principal_moments();
    BOOST_TEST(I[2] <= I[0] + I[1] + 1e-9 * I[2]);
    BOOST_TEST(I.sum() <= 1.5 * I0.sum() + 1e-9);
    BOOST_TEST(I.sum() >= 0.5 * I0.sum() - 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(order_statistics_against_the_binomial_tail) {
  BOOST_TEST(runs_needed(0.99865, 0.9) == 1705u);
  BOOST_TEST(std::pow(1 - 0.9, 1.0 / 1705) >= 0.99865);
  BOOST_TEST(std::pow(1 - 0.9, 1.0 / 1704) < 0.99865);
  BOOST_TEST(std::abs(success_lower_bound(1705, 1705, 0.9) - std::pow(0.1, 1.0 / 1705)) < 1e-15);
  // With failures, the Clopper–Pearson bound p_L solves P(X ≥ x | p_L) = 1 − C.
  for (const auto& [n, x] : {std::pair<std::uint64_t, std::uint64_t>{100, 97}, {500, 499}, {40, 20}}) {
    const double p = success_lower_bound(n, x, 0.9);
    BOOST_TEST(std::abs(binomial_upper_tail(n, x, p) - 0.1) < 1e-9);
  }
  BOOST_TEST(success_lower_bound(10, 0, 0.9) == 0.0);
  require_throw_naming<std::invalid_argument>([] { runs_needed(1.0, 0.9); }, {"p", "(0, 1)"});
  require_throw_naming<std::invalid_argument>([] { success_lower_bound(10, 10, 0.0); }, {"confidence"});
}

BOOST_AUTO_TEST_CASE(percentiles_are_nearest_rank) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Percentiles p = percentiles(v);
  BOOST_TEST(p.values[0] == 50.0);
  BOOST_TEST(p.values[1] == 90.0);
  BOOST_TEST(p.values[2] == 99.0);
  BOOST_TEST(p.values[3] == 100.0);
  BOOST_TEST(p.values[4] == 100.0);
  BOOST_TEST(p.count == 100u);
}

BOOST_AUTO_TEST_CASE(a_run_reduced_on_accepted_steps_agrees_with_a_dense_run) {
  // The settling time and the peaks of fly_run against the same loop sampled every 5 ms.
  Campaign c = rest_campaign("(5.7)-(5.12)", ScalarGains(1.0, 0.25));
  c.dispersions.attitude = AttitudeDispersion{AttitudeDispersion::Kind::angle, {120, 150}};
  c.dispersions.rate = RateDispersion{{0.2, 0.5}};
  for (std::uint64_t run = 0; run < 3; ++run) {
    const RunDraw d = draw_run(c.seed, run, c.dispersions, nominal_run(c.laws.front()));
    const RunResult r = fly_run(c, 0, d);
    BOOST_TEST(outcome(r) == "converged");
    BOOST_TEST(r.max_mu_error < 1e-6);
    const RunSpec rc = build_run(c, 0, d);
    const auto samples = simulate_closed_loop(rc.setup, *rc.program, rc.torque, rc.initial, rc.duration, 0.005,
                                              rc.tolerances);
    double settle = 0, peak_torque = 0;  // the last sample above the threshold, then the next
    for (const LoopSample& s : samples) {
      if (error_angle(s.lambda, Eigen::Quaterniond::Identity()) * 180 / kPi > c.criteria.settle_deg) settle = s.t;
      peak_torque = std::max(peak_torque, s.torque.norm());
    }
    // The crossing lies in the dense grid's 5 ms cell, up to the interpolant's error (≪ 1 ms).
    BOOST_TEST(r.settling_time > settle - 1e-3);
    BOOST_TEST(r.settling_time <= settle + 0.005);
    BOOST_TEST(r.peak_torque >= peak_torque * (1 - 1e-9));
    BOOST_TEST(r.peak_torque <= peak_torque * 1.01);
    BOOST_TEST(std::abs(r.phi0_deg - error_angle(rc.initial.lambda, Eigen::Quaterniond::Identity()) * 180 / kPi) < 1e-9);
    BOOST_TEST(std::abs(r.rate0 - d.rate_error.norm()) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(unstable_drawn_gains_are_refused_never_flown) {
  Campaign c = rest_campaign("(2.17)", LawGains::quaternion({1, 0, 0, 0}, {0.25, 0, 0, 0.4}));
  c.dispersions.gains = GainDispersion{std::nullopt, std::nullopt, 0.9};
  const CampaignResults r = run_campaign(c, run_indices(200), 2);
  std::size_t refused = 0, flown = 0;
  for (const RunResult& x : r.by_law[0]) {
    if (x.outcome == RunOutcome::refused) {
      ++refused;
      BOOST_TEST(x.message.find("quaternion gain") != std::string::npos, x.message);
      BOOST_TEST(x.samples == 0u);
    } else {
      ++flown;
    }
  }
  BOOST_TEST(refused > 0u);
  BOOST_TEST(flown > 0u);
}

BOOST_AUTO_TEST_CASE(a_run_that_throws_is_counted_with_its_message) {
  // A Gibbs-vector law from 178.7 deg turning towards 180 deg: ν0 reaches the law's margin.
  Campaign c = rest_campaign("(2.13)", ScalarGains(1.0, 0.25));
  const Eigen::Vector3d e = Eigen::Vector3d(1, 2, -1).normalized();
  const double phi = 179.8 * kPi / 180;
  RunDraw d;
  d.run = 9;
  d.attitude_error = make_quaternion(std::cos(phi / 2), std::sin(phi / 2) * e);
  d.rate_error = 1.0 * e;  // φ̇ = e·Δω_X > 0: towards 180 deg
  d.inertia = body();
  d.gain_factors.fill(1);
  const RunResult r = fly_run(c, 0, d);
  BOOST_TEST(outcome(r) == "failed");
  BOOST_TEST(r.message.find("singular") != std::string::npos, r.message);
  BOOST_TEST(r.run == 9u);
  BOOST_TEST(r.end_time > 0);
  BOOST_TEST(r.end_time < c.laws[0].duration);
}

BOOST_AUTO_TEST_CASE(results_do_not_depend_on_the_thread_count_or_the_rank_split) {
  Campaign c = rest_campaign("(5.1)-(5.6)", ScalarGains(1.0, 0.25));
  c.dispersions.attitude = AttitudeDispersion{};
  c.dispersions.rate = RateDispersion{{0, 1}};
  c.dispersions.inertia = InertiaDispersion{InertiaDispersion::Distribution::normal, {}, 0.1, true};
  const std::vector<std::uint64_t> runs = run_indices(64);
  const CampaignResults one = run_campaign(c, runs, 1), two = run_campaign(c, runs, 2);
  // Ranks take every n-th run: flying rank 1's of 3 alone gives those runs exactly.
  const std::vector<std::uint64_t> mine = runs_of_rank(runs, 1, 3);
  const CampaignResults part = run_campaign(c, mine, 1);
  BOOST_TEST(mine.size() == 21u);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunResult &a = one.by_law[0][i], &b = two.by_law[0][i];
    BOOST_TEST(a.run == b.run);
    BOOST_TEST(a.settling_time == b.settling_time);
    BOOST_TEST(a.peak_torque == b.peak_torque);
    BOOST_TEST(a.max_mu_error == b.max_mu_error);
    BOOST_TEST(a.samples == b.samples);
  }
  for (std::size_t j = 0; j < mine.size(); ++j) {
    BOOST_TEST(part.by_law[0][j].run == mine[j]);
    BOOST_TEST(part.by_law[0][j].peak_torque == one.by_law[0][mine[j]].peak_torque);
  }
  require_throw_naming<std::invalid_argument>([&] { run_campaign(c, runs, 0); }, {"threads", "0"});
}

BOOST_AUTO_TEST_CASE(a_malformed_campaign_is_refused_before_any_run) {
  Campaign c = rest_campaign("(5.1)-(5.6)", ScalarGains(1.0, 0.25));
  c.dispersions.rate = RateDispersion{{1, 0}};
  require_throw_naming<std::invalid_argument>([&] { run_campaign(c, run_indices(4), 1); }, {"rate magnitude", "lo <= hi"});
  Campaign empty = rest_campaign("(5.1)-(5.6)", ScalarGains(1.0, 0.25));
  empty.laws.clear();
  require_throw_naming<std::invalid_argument>([&] { run_campaign(empty, run_indices(4), 1); }, {"at least one law"});
}
