// The benchmarks' hand-written Eigen laws (bench/handwritten_laws.cpp, written from the printed
// formulas) against the generated kernels (derived and proved by symbolic/): two independent
// implementations must agree at random states, and a twin with a dropped term must not.
#define BOOST_TEST_MODULE bench_twins
#include <boost/test/unit_test.hpp>

#include "bench/handwritten_laws.hpp"
#include "etalon/generated/catalogue.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace {
using namespace etalon;

struct Sample {
  generated::LawInputs in{};
  double gains[generated::max_gains]{};
  double states[generated::max_states]{};
};

void put(const Eigen::Quaterniond& q, double* a) { a[0] = q.w(), a[1] = q.x(), a[2] = q.y(), a[3] = q.z(); }

// λ° random, λ = λ°∘(rotation by φ < 140°): inside the singular laws' hemisphere.
Sample random_sample(std::mt19937& rng, const generated::LawEntry& law) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto v3 = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  Sample x;
  const Eigen::Quaterniond lp = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  const double phi = (0.5 + 0.5 * u(rng)) * 140.0 * M_PI / 180.0;
  const Eigen::Quaterniond l = lp * Eigen::Quaterniond(Eigen::AngleAxisd(phi, v3().normalized()));
  put(l, x.in.lambda);
  put(lp, x.in.lambda_p);
  const Eigen::Vector3d w = 0.3 * v3(), wz = 0.2 * v3(), ez = 0.05 * v3(), M = 0.01 * v3();
  for (int i = 0; i < 3; ++i) x.in.omega_x[i] = w[i], x.in.omega_z[i] = wz[i], x.in.eps_z[i] = ez[i], x.in.M[i] = M[i];
  const double J[6] = {12, 9, 7, -1.5, 0.8, -0.6};
  std::memcpy(x.in.J, J, sizeof J);
  for (int i = 0; i < law.gain_count; ++i) x.gains[i] = 0.3 * u(rng);
  x.gains[0] = 1 + 0.5 * u(rng);   // p0 > 0 (scalar and quaternion gains)
  if (law.gains == generated::GainStructure::scalar) x.gains[1] = 0.4 + 0.2 * u(rng);
  if (law.gains == generated::GainStructure::quaternion) x.gains[4] = 0.4 + 0.2 * u(rng);
  x.states[0] = 1 + 0.3 * u(rng);
  x.states[1] = 0.2 * u(rng);
  return x;
}

double max_difference(const generated::LawOutputs& a, const generated::LawOutputs& b, int states) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::max({d, std::abs(a.eps_x[i] - b.eps_x[i]), std::abs(a.torque[i] - b.torque[i])});
  for (int i = 0; i < states; ++i) d = std::max(d, std::abs(a.state_rate[i] - b.state_rate[i]));
  return d;
}

const generated::LawEntry& entry(const char* id) {
  for (const auto& e : generated::catalogue)
    if (std::strcmp(e.id, id) == 0) return e;
  BOOST_FAIL("no law " << id << " in the generated catalogue");
  throw;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_generated_law_has_a_twin) {
  for (const auto& law : generated::catalogue)
    BOOST_TEST(bench::find_handwritten(law.id) != nullptr,
               law.id << " " << law.equations << " has no twin");
}

BOOST_AUTO_TEST_CASE(every_twin_agrees_with_its_generated_kernel) {
  BOOST_REQUIRE(!bench::handwritten_laws().empty());
  std::mt19937 rng(2002);
  for (const auto& twin : bench::handwritten_laws()) {
    const generated::LawEntry& law = entry(twin.id);
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
      const Sample x = random_sample(rng, law);
      generated::LawOutputs g{}, h{};
      law.kernel(x.in, x.gains, x.states, &g);
      twin.kernel(x.in, x.gains, x.states, &h);
      worst = std::max(worst, max_difference(g, h, law.state_count));
    }
    BOOST_TEST_MESSAGE(twin.id << " " << twin.printed << ": max difference " << worst);
    // Measured up to 1.8e-14 (README: within 2e-14); asserted at 5e-14.
    BOOST_TEST(worst < 5e-14, twin.id << " differs from its generated kernel by " << worst);
  }
}

// The comparison can fail: every twin evaluated, at each of 200 random states, without ONE term —
// ε_Z° = 0 for the twin only drops the feed-forward term of ε_X (ε_Z° or ν̄*∘ε_Z°∘ν*, e.g. (5.11)),
// M = 0 drops the −M_X of U_X (2.9) — differs from its kernel at every state by far more than the
// agreement above.
BOOST_AUTO_TEST_CASE(a_twin_missing_one_term_is_caught_at_every_state) {
  struct Term {
    const char* name;
    double* (*input)(generated::LawInputs&);
  };
  const Term terms[] = {{"eps_Z feed-forward", [](generated::LawInputs& in) { return in.eps_z; }},
                        {"-M_X of (2.9)", [](generated::LawInputs& in) { return in.M; }}};
  std::mt19937 rng(7);
  for (const auto& twin : bench::handwritten_laws()) {
    const generated::LawEntry& law = entry(twin.id);
    for (const Term& term : terms) {
      double least = 1e300;
      int states = 0;
      for (int k = 0; k < 200; ++k) {
        Sample x = random_sample(rng, law);
        generated::LawOutputs g{}, h{};
        law.kernel(x.in, x.gains, x.states, &g);
        double* v = term.input(x.in);
        v[0] = v[1] = v[2] = 0;
        twin.kernel(x.in, x.gains, x.states, &h);
        least = std::min(least, max_difference(g, h, law.state_count));
        ++states;
      }
      BOOST_TEST_MESSAGE(twin.id << " without its " << term.name << " term: least difference over "
                                 << states << " states " << least);
      BOOST_TEST(states == 200);
      // Measured least 6.6e-4 ((5.7)-(5.12) without M_X, whose entries are ≤ 0.017), asserted
      // above 1e-4: 2000× the agreement bound above.
      BOOST_TEST(least > 1e-4, twin.id << " without its " << term.name << " term differs by only " << least);
    }
  }
}

// The same for the matrix-gain twins (2.1)-(2.4) and the quaternion-gain twin (2.17): each twin
// evaluated with the vector part of one gain zeroed (for the twin only) is caught, i.e. a twin that
// dropped the K(p_v) ẏ or K(q_v) y term of (1.1)/(1.2), or the p_v, q_v parts of p, q in (2.17).
BOOST_AUTO_TEST_CASE(a_twin_missing_a_vector_gain_term_is_caught) {
  struct Case {
    const char* id;
    int p_v, q_v;   // offsets of p_v and q_v in the packed gains
  };
  const Case cases[] = {{"law_2_1_2_5", 3, 9}, {"law_2_2_2_6", 3, 9}, {"law_2_3_2_5", 3, 9},
                        {"law_2_4_2_6", 3, 9}, {"law_2_17", 1, 5}};
  std::mt19937 rng(11);
  for (const Case& c : cases) {
    const generated::LawEntry& law = entry(c.id);
    const auto* twin = bench::find_handwritten(c.id);
    BOOST_REQUIRE(twin);
    for (const int offset : {c.p_v, c.q_v}) {
      double least = 1e300;
      for (int k = 0; k < 20; ++k) {
        Sample x = random_sample(rng, law);
        generated::LawOutputs g{}, h{};
        law.kernel(x.in, x.gains, x.states, &g);
        for (int i = 0; i < 3; ++i) x.gains[offset + i] = 0;
        twin->kernel(x.in, x.gains, x.states, &h);
        least = std::min(least, max_difference(g, h, law.state_count));
      }
      BOOST_TEST_MESSAGE(c.id << " without gains[" << offset << ".." << offset + 2
                              << "]: least difference " << least);
      BOOST_TEST(least > 1e-4, c.id << " with gains[" << offset << ".." << offset + 2
                                    << "] dropped differs by only " << least);
    }
  }
}
