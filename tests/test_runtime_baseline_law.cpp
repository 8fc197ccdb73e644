#define BOOST_TEST_MODULE runtime_baseline_law
// The classical baselines (runtime/flight/baseline_law.hpp) against torques worked by hand at fixed
// states (a program at rest, and a moving one for every kind), Basilisk's mrpPD against that module's
// published unit-test case, the shadow-set switch, the hysteresis, and the classic failure they are
// known for: near 180° a small measurement noise makes the memoryless quaternion PD switch sign again
// and again, which the hysteretic law does not (Mayhew, Sanfelice, Teel 2011). The loop is
// held-torque at 100 Hz with the plant of runtime/simulation/plant_step.hpp.
#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

constexpr double kPi = 3.14159265358979323846;
const InertiaTensor kJ(Eigen::Vector3d(2, 3, 4).asDiagonal().toDenseMatrix());
const ProgramSample kRest{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

Eigen::Quaterniond about_x(double deg) { return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kPi / 180, Eigen::Vector3d::UnitX())); }
Eigen::Quaterniond about_z(double deg) { return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kPi / 180, Eigen::Vector3d::UnitZ())); }
// v given in the frame ν turns into, re-expressed in the frame ν starts from: ν∘v∘ν̄ (the inverse
// of rotate_by_conjugate).
Eigen::Vector3d rotate(const Eigen::Quaterniond& nu, const Eigen::Vector3d& v) { return (nu * pure(v) * nu.conjugate()).vec(); }

}  // namespace

BOOST_AUTO_TEST_CASE(torques_at_fixed_states_are_the_hand_computed_ones) {
  // ζ = 0.5, ω_n = 1: k = 2, c = 1 (quaternion), K = 4, P = 1 (MRP). λ: 90° about x, ω = (0.1, 0.2, 0),
  // J = diag(2, 3, 4): ω × Jω = (0, 0, 0.02); q_v = (√2/2, 0, 0), σ = (tan 22.5°, 0, 0).
  const Eigen::Vector3d w(0.1, 0.2, 0);
  BaselineLaw pd("quaternion_pd", 0.5, 1.0, kJ);
  const Eigen::Vector3d U = pd.torque(about_x(90), w, kRest, Eigen::Vector3d::Zero());
  const double qx = std::sqrt(0.5);
  BOOST_TEST((U - Eigen::Vector3d(-2 * (2 * qx + 0.1), -3 * 0.2, 0.02)).norm() < 1e-14);
  BaselineLaw mrp("mrp_pd_j_scaled", 0.5, 1.0, kJ);
  const Eigen::Vector3d V = mrp.torque(about_x(90), w, kRest, Eigen::Vector3d(0.5, 0, 0));
  BOOST_TEST((V - Eigen::Vector3d(-2 * (4 * std::tan(kPi / 8) + 0.1) - 0.5, -0.6, 0.02)).norm() < 1e-14);
  // Basilisk's form, K = 4 I3 ω_n² = 16, P = 2 I3 ζω_n = 4 (I3 = 4): −K σ − P ω + 0 × Jω + J(0 − ω × 0) − M.
  BaselineLaw bsk("basilisk_mrp_pd", 0.5, 1.0, kJ);
  const Eigen::Vector3d B = bsk.torque(about_x(90), w, kRest, Eigen::Vector3d(0.5, 0, 0));
  BOOST_TEST((B - Eigen::Vector3d(-16 * std::tan(kPi / 8) - 0.4 - 0.5, -0.8, 0)).norm() < 1e-14);
  BOOST_TEST(pd.position_gain() == 2.0);
  BOOST_TEST(mrp.position_gain() == 4.0);
  BOOST_TEST(bsk.position_gain() == 16.0);
  BOOST_TEST(bsk.rate_gain() == 4.0);
  require_throw_naming<std::invalid_argument>([] { BaselineLaw("mrp_pd_j_scaled", 0, 1, kJ); }, {"zeta"});
  require_throw_naming<std::invalid_argument>(
      [&] { pd.torque(Eigen::Quaterniond(2, 0, 0, 0), w, kRest, Eigen::Vector3d::Zero()); }, {"lambda"});
}

BOOST_AUTO_TEST_CASE(torques_on_a_moving_program_are_the_hand_computed_ones_for_every_kind) {
  // λ° = 90° about z, ω_Z° = (0.1, 0.2, 0.3), ε_Z° = (0.01, 0.02, 0.03) (Z axes); λ = λ°∘ν* with
  // ν* = 90° about x, so ν̄*∘v∘ν* = (v1, v3, −v2): ω_r = (0.1, 0.3, −0.2), ε_r = (0.01, 0.03, −0.02).
  // ω_X = (0.2, 0.1, −0.1): Δω_X = (0.1, −0.2, 0.1); M = (0.05, −0.02, 0.01); J = diag(2, 3, 4).
  //   Δω_X × ω_r = ω_X × ω_r = (0.01, 0.03, 0.05), ω̇_r = ε_r − Δω_X × ω_r = (0, 0, −0.07),
  //   J ω_X = (0.4, 0.3, −0.4), ω_X × J ω_X = (−0.01, 0.04, 0.02), ω_r × J ω_X = (−0.06, −0.04, −0.09).
  // ζ = 0.5, ω_n = 1. J-scaled laws, rate gain 1: J(ω̇_r − Δω_X) + ω_X × Jω_X − M = (−0.26, 0.66, −0.67),
  // less J times the position term on x: quaternion k q_v = 2 (√½, 0, 0) (h = +1, ν0 = √½ > 0),
  // MRP K σ = 4 (√2 − 1, 0, 0). Basilisk's (K = 16, P = 4): −P Δω_X + ω_r × Jω_X + J(ε_r − ω_X × ω_r) − M
  // = (−0.4, 0.8, −0.4) + (−0.06, −0.04, −0.09) + (0, 0, −0.28) − M = (−0.51, 0.78, −0.78), less 16 σ.
  const Eigen::Quaterniond lp = about_z(90);
  const ProgramSample moving{lp, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.01, 0.02, 0.03)};
  const Eigen::Quaterniond lambda = lp * about_x(90);
  const Eigen::Vector3d w(0.2, 0.1, -0.1), M(0.05, -0.02, 0.01);
  const double qx = std::sqrt(0.5), sx = std::sqrt(2.0) - 1;
  for (const std::string& kind : baseline_ids()) {
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    if (kind == "quaternion_pd" || kind == "hysteretic_quaternion_pd") expected = {-0.26 - 2 * 2 * qx, 0.66, -0.67};
    else if (kind == "mrp_pd_j_scaled") expected = {-0.26 - 2 * 4 * sx, 0.66, -0.67};
    else if (kind == "basilisk_mrp_pd") expected = {-0.51 - 16 * sx, 0.78, -0.78};
    else BOOST_FAIL("no torque by hand for baseline " + kind);
    BaselineLaw law(kind, 0.5, 1.0, kJ);
    const Eigen::Vector3d U = law.torque(lambda, w, moving, M);
    BOOST_TEST_MESSAGE(kind << ": |U - U_hand| " << (U - expected).norm() << " N m");
    BOOST_TEST((U - expected).norm() < 9e-15, kind);
    BOOST_TEST(law.last_sign() == 1);
  }
}

BOOST_AUTO_TEST_CASE(basilisk_mrp_pd_reproduces_the_published_unit_test_of_mrpPD) {
  // Basilisk's src/fswAlgorithms/attControl/mrpPD/_UnitTest/test_mrpPD.py: K = 0.15, P = 150,
  // I = diag(1000, 800, 800), σ_BR = (0.3, −0.5, 0.7), ω_BR_B = (0.01, −0.02, 0.015),
  // ω_RN_B = (−0.02, −0.01, 0.005), dω_RN_B = (0.0002, 0.0003, 0.0001), known torque L = 0 or
  // (0.1, 0.2, 0.3); the commanded torque must match per component to its accuracy 1e-12 (absolute).
  // Worked by hand: ω_BN = (−0.01, −0.03, 0.02), I ω_BN = (−10, −24, 16), ω_RN × I ω_BN =
  // (−0.04, 0.27, 0.38), dω_RN − ω_BN × ω_RN = (1.5e-4, 6.5e-4, 6e-4), so
  // −L_r = −(K σ + P ω_BR − ω_RN × I ω_BN − I(dω_RN − ω_BN × ω_RN) + L)
  //      = (−1.435, 3.865, −1.495) − L.
  // Etalon's state: B = X, R = Z, N = ξ; β_BR = ν* from σ ((1 − σ²) + 2σ)/(1 + σ²), any λ°; ω_Z°, ε_Z°
  // the body-axis rates re-expressed in Z axes (ν*∘v∘ν̄*); M_X = L. ζ, ω_n give K, P on I3 = 1000.
  const InertiaTensor I(Eigen::Vector3d(1000, 800, 800).asDiagonal().toDenseMatrix());
  const double K = 0.15, P = 150, omega_n = std::sqrt(K / (4 * 1000)), zeta = P / (2 * 1000 * omega_n);
  const Eigen::Vector3d sigma(0.3, -0.5, 0.7), omega_br(0.010, -0.020, 0.015), omega_rn(-0.02, -0.01, 0.005),
      domega_rn(0.0002, 0.0003, 0.0001);
  const double s2 = sigma.squaredNorm();
  const Eigen::Quaterniond nu = make_quaternion((1 - s2) / (1 + s2), 2 * sigma / (1 + s2));
  const Eigen::Quaterniond lp(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 2).normalized()));
  const ProgramSample reference{lp, rotate(nu, omega_rn), rotate(nu, domega_rn)};
  const Eigen::Quaterniond lambda = lp * nu;
  BaselineLaw bsk("basilisk_mrp_pd", zeta, omega_n, I);
  BOOST_TEST(std::abs(bsk.position_gain() - K) < 1e-15 * K);
  BOOST_TEST(std::abs(bsk.rate_gain() - P) < 1e-15 * P);
  for (const Eigen::Vector3d& L : {Eigen::Vector3d::Zero().eval(), Eigen::Vector3d(0.1, 0.2, 0.3)}) {
    const Eigen::Vector3d published = Eigen::Vector3d(-1.435, 3.865, -1.495) - L;
    const Eigen::Vector3d U = bsk.torque(lambda, omega_br + omega_rn, reference, L);
    const double worst = (U - published).cwiseAbs().maxCoeff();
    BOOST_TEST_MESSAGE("mrpPD unit test, L = " << L.transpose() << ": max |U - U_published| " << worst << " N m");
    BOOST_TEST(worst < 1e-12);  // the published accuracy
    BOOST_TEST(worst < 4e-15);  // what it measures here: rounding
    BOOST_TEST(bsk.last_sign() == 1);  // |σ| = 0.91 < 1: no shadow set
  }
  // The J-scaled form with the same gains on the axis of I3 (K/I3, P/I3) is another law here: it
  // scales σ and ω_BR by J and puts ω_X, not ω_r, in the gyroscopic term.
  BaselineLaw scaled("mrp_pd_j_scaled", zeta, omega_n, I);
  const Eigen::Vector3d published(-1.435, 3.865, -1.495);
  const Eigen::Vector3d V = scaled.torque(lambda, omega_br + omega_rn, reference, Eigen::Vector3d::Zero());
  const Eigen::Vector3d relative = (V - published).cwiseQuotient(published).cwiseAbs();
  BOOST_TEST_MESSAGE("mrp_pd_j_scaled at that state: " << V.transpose() << ", relative difference "
                                                        << relative.transpose());
  BOOST_TEST(relative.maxCoeff() > 0.1);
}

BOOST_AUTO_TEST_CASE(the_registry_lists_every_baseline_in_rank_order_and_the_old_mrp_pd_is_gone) {
  BOOST_TEST(baseline_names() == "quaternion_pd, hysteretic_quaternion_pd, mrp_pd_j_scaled, basilisk_mrp_pd");
  for (const Baseline* b : baselines()) {
    BOOST_TEST(find_baseline(b->id()) == b);
    BOOST_TEST(&baseline(b->id()) == b);
    // One file each, named by its id, with its description and citation.
    BOOST_TEST(baseline_source_file(*b).find("runtime/flight/baselines/" + b->id() + ".cpp") != std::string::npos,
               baseline_source_file(*b));
    BOOST_TEST(!b->description().empty());
    BOOST_TEST(!b->citation().empty());
    BOOST_TEST(b->has_hysteresis() == (b->id() == "hysteretic_quaternion_pd"));
  }
  // "mrp_pd" was etalon's J-scaled law under the name of Basilisk's mrpPD: refused now, so that no
  // file flies either law by the other's name.
  BOOST_TEST(!find_baseline("mrp_pd"));
  require_throw_naming<std::invalid_argument>([] { baseline("mrp_pd"); }, {"mrp_pd", "basilisk_mrp_pd"});
  require_throw_naming<std::invalid_argument>([] { BaselineLaw("mrp_pd", 1, 1, kJ); }, {"mrp_pd"});
}

BOOST_AUTO_TEST_CASE(the_shadow_set_and_the_memoryless_sign_turn_the_short_way) {
  // 190° about x is 170° the other way: σ = tan(47.5°) > 1 switches to the shadow set
  // −q_v/(1 − q0), |σ_s| = tan(42.5°), and both memoryless laws push +x (the short way).
  BaselineLaw mrp("mrp_pd_j_scaled", 1.0, 1.0, kJ);
  const Eigen::Vector3d U = mrp.torque(about_x(190), Eigen::Vector3d::Zero(), kRest, Eigen::Vector3d::Zero());
  BOOST_TEST(mrp.last_sign() == -1);
  BOOST_TEST(std::abs(U[0] - 2 * 4 * std::tan(42.5 * kPi / 180)) < 1e-12);
  BaselineLaw bsk("basilisk_mrp_pd", 1.0, 1.0, kJ);  // K = 4 I3 = 16
  const Eigen::Vector3d S = bsk.torque(about_x(190), Eigen::Vector3d::Zero(), kRest, Eigen::Vector3d::Zero());
  BOOST_TEST(bsk.last_sign() == -1);
  BOOST_TEST(std::abs(S[0] - 16 * std::tan(42.5 * kPi / 180)) < 1e-12);
  BaselineLaw pd("quaternion_pd", 1.0, 1.0, kJ);
  const Eigen::Vector3d P = pd.torque(about_x(190), Eigen::Vector3d::Zero(), kRest, Eigen::Vector3d::Zero());
  BOOST_TEST(pd.last_sign() == -1);
  BOOST_TEST(P[0] > 0);
  mrp.torque(about_x(170), Eigen::Vector3d::Zero(), kRest, Eigen::Vector3d::Zero());
  BOOST_TEST(mrp.last_sign() == 1);
}

BOOST_AUTO_TEST_CASE(the_hysteresis_switches_only_beyond_its_width) {
  BaselineLaw h("hysteretic_quaternion_pd", 1.0, 1.0, kJ, 0.2);
  auto at_q0 = [](double q0) { return Eigen::Quaterniond(q0, std::sqrt(1 - q0 * q0), 0, 0); };
  const Eigen::Vector3d w = Eigen::Vector3d::Zero();
  h.torque(at_q0(0.1), w, kRest, w);
  BOOST_TEST(h.hysteresis_state() == 1);
  h.torque(at_q0(-0.1), w, kRest, w);  // h q0 = −0.1 > −0.2: kept (the long way, by design)
  BOOST_TEST(h.hysteresis_state() == 1);
  h.torque(at_q0(-0.3), w, kRest, w);  // beyond the width: switched
  BOOST_TEST(h.hysteresis_state() == -1);
  h.torque(at_q0(0.1), w, kRest, w);
  BOOST_TEST(h.hysteresis_state() == -1);
  h.torque(at_q0(0.3), w, kRest, w);
  BOOST_TEST(h.hysteresis_state() == 1);
}

BOOST_AUTO_TEST_CASE(noise_near_180_deg_chatters_the_memoryless_switch_not_the_hysteretic_one) {
  // From 179.5° at rest, attitude measured with 0.02 rad of noise per axis at 100 Hz, 1 s, slow
  // gains (ω_n = 0.2): q0 starts at 0.0044 with noise of about 0.01. Count the sign switches.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -1).normalized();
  auto switches = [&](const std::string& kind) {
    BaselineLaw law(kind, 1.0, 0.2, kJ, 0.2);
    const Eigen::Quaterniond l0(Eigen::AngleAxisd(179.5 * kPi / 180, axis));
    PlantState x{l0.w(), l0.x(), l0.y(), l0.z(), 0, 0, 0};
    std::mt19937_64 engine(5);
    std::normal_distribution<double> noise(0.0, 0.02);
    const ExternalTorque none = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
    int count = 0, last = 0;
    for (int k = 0; k < 100; ++k) {
      const Eigen::Quaterniond truth = Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
      const Eigen::Vector3d theta(noise(engine), noise(engine), noise(engine));
      const Eigen::Quaterniond measured = truth * rotation_increment(theta, 1.0);
      const Eigen::Vector3d U = law.torque(measured, Eigen::Vector3d(x[4], x[5], x[6]), kRest, Eigen::Vector3d::Zero());
      if (k > 0 && law.last_sign() != last) ++count;
      last = law.last_sign();
      propagate_plant(kJ, none, U, x, 0.01 * k, 0.01 * (k + 1), {});
    }
    return count;
  };
  const int memoryless = switches("quaternion_pd");
  const int hysteretic = switches("hysteretic_quaternion_pd");
  BOOST_TEST_MESSAGE("sign switches in the first second: memoryless " << memoryless << ", hysteretic " << hysteretic);
  BOOST_TEST(memoryless > 1);
  BOOST_TEST(hysteretic <= 1);
}
