// The generated kernels over lanes (runtime/flight/kernel_lanes.hpp) against the double kernels of
// the catalogue, instant by instant, to the bit: every law, every instruction set that runs here,
// lane counts that fill batches and leave tails, ordinary and extreme magnitudes.
#define BOOST_TEST_MODULE runtime_kernel_lanes
#include <boost/test/unit_test.hpp>

#include "etalon/generated/catalogue.hpp"
#include "etalon/runtime/flight/kernel_lanes.hpp"
#include "etalon/runtime/flight/law.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace etalon {
namespace {

constexpr InstructionSet kSets[] = {InstructionSet::scalar, InstructionSet::sse2, InstructionSet::avx2,
                                    InstructionSet::avx512f};

struct Instants {
  std::vector<generated::LawInputs> in;
  std::vector<double> gains, states;
};

// n instants of `law`: unit attitudes, rates and torques of size `scale`, a positive-definite J.
Instants draw(const Law& law, std::size_t n, double scale, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.1, 3.0);
  Instants r;
  for (std::size_t i = 0; i < n; ++i) {
    generated::LawInputs x{};
    auto unit = [&](double* q) {
      double s = 0;
      for (int k = 0; k < 4; ++k) q[k] = normal(rng), s += q[k] * q[k];
      for (int k = 0; k < 4; ++k) q[k] /= std::sqrt(s);
    };
    unit(x.lambda), unit(x.lambda_p);
    for (int k = 0; k < 3; ++k)
      x.omega_x[k] = scale * normal(rng), x.omega_z[k] = scale * normal(rng), x.eps_z[k] = scale * normal(rng),
      x.M[k] = scale * normal(rng);
    const double J[6] = {12 * uniform(rng), 9 * uniform(rng), 7 * uniform(rng), -0.3, 0.2, -0.1};
    std::memcpy(x.J, J, sizeof J);
    r.in.push_back(x);
    for (int g = 0; g < law.entry().gain_count; ++g) r.gains.push_back(uniform(rng));
    if (law.state_count() == 2) r.states.push_back(uniform(rng)), r.states.push_back(scale * normal(rng));
  }
  return r;
}

// Equal to the bit, or both NaN (a NaN's payload is not a result).
bool same(const double* a, const double* b, std::size_t k) {
  for (std::size_t i = 0; i < k; ++i)
    if (!(std::memcmp(&a[i], &b[i], sizeof(double)) == 0 || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

void check_law(const Law& law, std::size_t n, double scale, std::mt19937_64& rng) {
  const Instants x = draw(law, n, scale, rng);
  const double* states = law.state_count() ? x.states.data() : nullptr;
  const auto gc = static_cast<std::size_t>(law.entry().gain_count), sc = static_cast<std::size_t>(law.state_count());
  std::vector<generated::LawOutputs> expected(n);
  std::vector<generated::ErrorOutputs> expected_error(n);
  for (std::size_t i = 0; i < n; ++i) {
    law.entry().kernel(x.in[i], x.gains.data() + i * gc, states ? states + i * sc : nullptr, &expected[i]);
    law.entry().error_kernel(x.in[i], x.gains.data() + i * gc, states ? states + i * sc : nullptr, &expected_error[i]);
  }
  for (InstructionSet set : kSets) {
    if (!runs_here(set)) continue;
    std::vector<generated::LawOutputs> out(n);
    std::vector<generated::ErrorOutputs> error(n);
    // Poisoned first: every field is written.
    if (n > 0) {
      std::memset(static_cast<void*>(out.data()), 0x7f, n * sizeof(generated::LawOutputs));
      std::memset(static_cast<void*>(error.data()), 0x7f, n * sizeof(generated::ErrorOutputs));
    }
    law_kernel_lanes(law, n, x.in.data(), x.gains.data(), states, out.data(), set);
    error_kernel_lanes(law, n, x.in.data(), x.gains.data(), states, error.data(), set);
    // The same instants as columns.
    std::vector<std::vector<double>> in_cols(26, std::vector<double>(n)), gain_cols(gc, std::vector<double>(n)),
        state_cols(sc, std::vector<double>(n)), out_cols(8, std::vector<double>(n, 7.0)), error_cols(8, std::vector<double>(n, 7.0));
    LawColumns columns{};
    OutputColumns law_out{}, error_out{};
    for (std::size_t i = 0; i < n; ++i) {
      double row[26];
      std::memcpy(row, static_cast<const void*>(&x.in[i]), sizeof row);
      for (std::size_t f = 0; f < 26; ++f) in_cols[f][i] = row[f];
      for (std::size_t f = 0; f < gc; ++f) gain_cols[f][i] = x.gains[i * gc + f];
      for (std::size_t f = 0; f < sc; ++f) state_cols[f][i] = x.states[i * sc + f];
    }
    for (std::size_t f = 0; f < 26; ++f) columns.in[f] = in_cols[f].data();
    for (std::size_t f = 0; f < gc; ++f) columns.gains[f] = gain_cols[f].data();
    for (std::size_t f = 0; f < sc; ++f) columns.states[f] = state_cols[f].data();
    for (std::size_t f = 0; f < 8; ++f) law_out.out[f] = out_cols[f].data(), error_out.out[f] = error_cols[f].data();
    law_kernel_columns(law, n, columns, law_out, set);
    error_kernel_columns(law, n, columns, error_out, set);
    for (std::size_t i = 0; i < n; ++i) {
      double rows_law[8], rows_error[8];
      std::memcpy(rows_law, static_cast<const void*>(&out[i]), sizeof rows_law);
      std::memcpy(rows_error, static_cast<const void*>(&error[i]), sizeof rows_error);
      for (std::size_t f = 0; f < 8; ++f) {
        BOOST_TEST(same(&out_cols[f][i], &rows_law[f], 1), law.id() << " " << to_string(set) << " column " << f << ", instant " << i);
        BOOST_TEST(same(&error_cols[f][i], &rows_error[f], 1), law.id() << " " << to_string(set) << " error column " << f);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      BOOST_TEST(same(&out[i].eps_x[0], &expected[i].eps_x[0], 3), law.id() << " " << to_string(set) << " eps_x, instant " << i << " of " << n);
      BOOST_TEST(same(&out[i].torque[0], &expected[i].torque[0], 3), law.id() << " " << to_string(set) << " torque, instant " << i);
      if (law.state_count() == 2)
        BOOST_TEST(same(&out[i].state_rate[0], &expected[i].state_rate[0], 2), law.id() << " " << to_string(set) << " state rates");
      else
        BOOST_TEST((out[i].state_rate[0] == 0 && out[i].state_rate[1] == 0), law.id() << " " << to_string(set) << " unused state rates 0");
      const auto d = static_cast<std::size_t>(law.error_dimension());
      BOOST_TEST(same(error[i].x, expected_error[i].x, d), law.id() << " " << to_string(set) << " x, instant " << i);
      BOOST_TEST(same(error[i].x_dot, expected_error[i].x_dot, d), law.id() << " " << to_string(set) << " x_dot, instant " << i);
    }
  }
}

BOOST_AUTO_TEST_CASE(every_law_every_set_to_the_bit) {
  BOOST_TEST_REQUIRE(runs_here(InstructionSet::scalar));
  BOOST_TEST_REQUIRE(runs_here(widest_instruction_set()));
  BOOST_TEST_MESSAGE("widest instruction set here: " << to_string(widest_instruction_set()) << ", "
                                                     << lane_width(widest_instruction_set()) << " lanes");
  std::mt19937_64 rng(29);
  for (const Law& law : Law::catalogue())
    for (std::size_t n : {0, 1, 2, 3, 5, 8, 9, 16, 17, 63})
      for (double scale : {1.0, 1e-150, 1e150, 1e-310}) check_law(law, n, scale, rng);
}

BOOST_AUTO_TEST_CASE(widths_and_names) {
  BOOST_TEST(lane_width(InstructionSet::scalar) == 1u);
  BOOST_TEST(lane_width(InstructionSet::sse2) == 2u);
  BOOST_TEST(lane_width(InstructionSet::avx2) == 4u);
  BOOST_TEST(lane_width(InstructionSet::avx512f) == 8u);
  BOOST_TEST(std::string(to_string(InstructionSet::avx512f)) == "avx512f");
  // The widest set is wider than every other that runs here.
  for (InstructionSet set : kSets)
    if (runs_here(set)) BOOST_TEST(lane_width(set) <= lane_width(widest_instruction_set()));
}

BOOST_AUTO_TEST_CASE(refusals_name_the_value) {
  const Law law = Law::catalogue().front();
  generated::LawInputs in{};
  generated::LawOutputs out{};
  const double gains[generated::max_gains] = {};
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no refusal");
  };
  BOOST_TEST(message([&] { law_kernel_lanes(law, 1, nullptr, gains, nullptr, &out); }).find("null in") != std::string::npos);
  BOOST_TEST(message([&] { law_kernel_lanes(law, 1, &in, gains, nullptr, nullptr); }).find("null out") != std::string::npos);
  BOOST_TEST(message([&] { law_kernel_lanes(law, 1, &in, nullptr, nullptr, &out); }).find("null gains") != std::string::npos);
  BOOST_CHECK_NO_THROW(law_kernel_lanes(law, 0, nullptr, nullptr, nullptr, nullptr));
  const Law regular = Law::find("law_5_1_5_6");
  BOOST_TEST(message([&] { law_kernel_lanes(regular, 1, &in, gains, nullptr, &out); }).find("null states") != std::string::npos);
  // A copy of a catalogue entry is not of the catalogue: its kernels have no lanes.
  const generated::LawEntry copy = generated::catalogue[0];
  BOOST_TEST(message([&] { law_kernel_lanes(Law(copy), 1, &in, gains, nullptr, &out); }).find("not of the generated catalogue") !=
             std::string::npos);
  LawColumns columns{};
  OutputColumns outputs{};
  BOOST_TEST(message([&] { law_kernel_columns(law, 1, columns, outputs); }).find("null input column 0") != std::string::npos);
  BOOST_CHECK_NO_THROW(law_kernel_columns(law, 0, columns, outputs));
  for (InstructionSet set : kSets)
    if (!runs_here(set))
      BOOST_TEST(message([&] { law_kernel_lanes(law, 1, &in, gains, nullptr, &out, set); }).find(to_string(set)) !=
                 std::string::npos);
}

}  // namespace
}  // namespace etalon
