#define BOOST_TEST_MODULE runtime_dispersion_registry
// "A new dispersion is one descriptor" (runtime/campaign/dispersion.hpp): the registry holds the six
// of the campaign files in their order, each with its streams and dry-run columns; and a dispersion
// registered here, in this file alone, reaches a campaign file's parsing (its envelope, unknown keys
// refused naming it among the known ones), the draw (its own stream, every other draw unchanged),
// the built run, the description, the dry run's columns and its check, with no other edit.
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

// The test's dispersion, registered by the file it is compiled from (one_file_dispersion flies the
// same file alone in a scratch tree).
#include "tests/dispersion_fixture/mu_tolerance.cpp"

namespace etalon {
namespace {

using nlohmann::json;

const std::vector<std::string> six{"attitude", "rate", "inertia", "gains", "program", "gyro_bias"};

// tests/campaigns/coning_sampled.json (a sampled law on a coning program, with a gyro) with its
// dispersions replaced by `dispersions`.
std::string campaign_file(const std::string& name, const json& dispersions) {
  std::ifstream in(std::string(ETALON_SOURCE_DIR) + "/tests/campaigns/coning_sampled.json");
  json c = json::parse(in);
  c["dispersions"] = dispersions;
  c["runs"] = 6;
  c["seed"] = 7;
  const std::string path = (std::filesystem::temp_directory_path() / ("etalon_dispersion_registry_" + name + ".json")).string();
  std::ofstream(path) << c.dump(1);
  return path;
}

const json all_six = {{"attitude", {{"angle_deg", json::array({10, 150})}}},
                      {"rate", {{"magnitude", json::array({0, 0.2})}}},
                      {"inertia", {{"distribution", "uniform"}, {"relative", json::array({-0.1, 0.1})}}},
                      {"gains", {{"p0", json::array({0.8, 1.2})}, {"relative", 0.05}}},
                      {"program", {{"theta1.rate", json::array({0.0, 0.02})}}},
                      {"gyro_bias", {{"magnitude", json::array({0, 1e-3})}}}};

std::string refusal(const std::string& path) {
  try {
    load_campaign(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

BOOST_AUTO_TEST_CASE(the_registry_holds_the_six_in_their_order_then_the_test_s) {
  std::vector<std::string> expected = six;
  expected.push_back("mu_tolerance");
  BOOST_TEST(dispersion_keys() == expected, boost::test_tools::per_element());
  BOOST_TEST(dispersion_names() == "attitude, rate, inertia, gains, program, gyro_bias, mu_tolerance");
  for (const Dispersion* d : registered_dispersions()) {
    BOOST_TEST(find_dispersion(d->key()) == d);
    if (d->key() != "mu_tolerance")
      BOOST_TEST(dispersion_source_file(*d).find("runtime/campaign/dispersions/" + d->key() + ".cpp") != std::string::npos,
                 d->key() << " from " << dispersion_source_file(*d));
    BOOST_TEST(d->streams(Dispersions{}).empty(), d->key() << " draws nothing when not configured");
  }
  BOOST_TEST(find_dispersion("attitud") == nullptr);
}

BOOST_AUTO_TEST_CASE(each_descriptor_names_its_streams_and_columns) {
  const CampaignFile f = load_campaign(campaign_file("six", all_six));
  const Dispersions& d = f.campaign.dispersions;
  const std::vector<std::vector<std::string>> streams{{"attitude"}, {"rate"}, {"inertia"}, {"gains.p0", "gains.relative"},
                                                      {"program.theta1.rate"}, {"gyro.bias"}};
  for (std::size_t i = 0; i < six.size(); ++i) {
    const Dispersion* x = find_dispersion(six[i]);
    BOOST_TEST_REQUIRE(x);
    BOOST_TEST(x->configured(d));
    BOOST_TEST(x->streams(d) == streams[i], boost::test_tools::per_element());
    BOOST_TEST(!x->describe(d).empty());
  }
  // The dry run's columns as before the registry: the fixed ones, the gyro bias, the program's last.
  const std::vector<std::string> columns{"phi0_deg", "nu0", "nu1", "nu2", "nu3", "rate_error1", "rate_error2", "rate_error3",
                                         "J11", "J22", "J33", "J12", "J13", "J23", "gains", "gyro_bias1", "gyro_bias2",
                                         "gyro_bias3", "program.theta1.rate"};
  BOOST_TEST(dry_run_columns(d) == columns, boost::test_tools::per_element());
  BOOST_TEST(describe(f).find("dispersed: attitude 10-150 deg, rate 0-0.2 rad/s, inertia, gains, program.theta1.rate, gyro bias") !=
             std::string::npos, describe(f));
}

BOOST_AUTO_TEST_CASE(an_unknown_dispersion_is_refused_naming_the_registered_ones) {
  const std::string what = refusal(campaign_file("unknown", {{"attitud", "so3"}}));
  BOOST_TEST(what.find("unknown key \"dispersions.attitud\" (known: " + dispersion_names() + ")") != std::string::npos, what);
}

BOOST_AUTO_TEST_CASE(a_dispersion_registered_in_one_file_reaches_the_parse_the_draw_the_run_and_the_dry_run) {
  json with = all_six;
  with["mu_tolerance"] = {{"scale", json::array({2, 3})}};
  const CampaignFile f = load_campaign(campaign_file("with", with));
  const CampaignFile g = load_campaign(campaign_file("without", all_six));
  const Campaign& c = f.campaign;
  BOOST_TEST(dispersion_config<MuToleranceScale>(c.dispersions, "mu_tolerance") != nullptr);
  BOOST_TEST(describe(f).find(", gyro bias, mu_tolerance x2-3") != std::string::npos, describe(f));
  // Its envelope, named by the file's key.
  json bad = all_six;
  bad["mu_tolerance"] = {{"scale", json::array({2, 9})}};
  const std::string what = refusal(campaign_file("bad", bad));
  BOOST_TEST(what.find("\"dispersions.mu_tolerance.scale\" must be an interval [lo, hi] within [0.5, 4]") != std::string::npos, what);

  const std::vector<std::string> columns = dry_run_columns(c.dispersions);
  BOOST_TEST(columns.back() == "mu_tolerance_scale");
  BOOST_TEST(dry_run_columns(g.campaign.dispersions).size() + 1 == columns.size());
  for (std::uint64_t run = 0; run < 6; ++run) {
    const RunDraw a = draw_run(c.seed, run, c.dispersions, nominal_run(c.laws.front()));
    const RunDraw b = draw_run(c.seed, run, g.campaign.dispersions, nominal_run(c.laws.front()));
    const std::vector<double>& v = drawn_values(a, "mu_tolerance");
    BOOST_TEST_REQUIRE(v.size() == 1u);
    BOOST_TEST(v[0] == RandomStream(c.seed, "mu_tolerance.scale", run).uniform(2, 3));
    BOOST_TEST(drawn_values(b, "mu_tolerance").empty());
    // Every other draw unchanged, to the bit.
    BOOST_TEST((a.attitude_error.coeffs() == b.attitude_error.coeffs()));
    BOOST_TEST((a.rate_error == b.rate_error));
    BOOST_TEST((a.inertia == b.inertia));
    BOOST_TEST((a.p0 == b.p0 && a.gain_factors == b.gain_factors && a.program == b.program));
    BOOST_TEST((a.gyro_bias == b.gyro_bias));
    // The run: its μ tolerance scaled, the rest as without it.
    const RunSpec ra = build_run(c, 0, a), rb = build_run(g.campaign, 0, b);
    BOOST_TEST(ra.mu_tolerance == c.laws[0].mu_tolerance * v[0]);
    BOOST_TEST(rb.mu_tolerance == c.laws[0].mu_tolerance);
    BOOST_TEST((ra.initial.lambda.coeffs() == rb.initial.lambda.coeffs()));
    BOOST_TEST((ra.initial.omega_x == rb.initial.omega_x));
    BOOST_TEST_REQUIRE(ra.setup.gains.size() == rb.setup.gains.size());
    for (int i = 0; i < ra.setup.gains.size(); ++i) BOOST_TEST(ra.setup.gains.packed()[i] == rb.setup.gains.packed()[i]);
    // The dry run's row: the others' cells as without it, then its own; its check passes.
    const std::vector<std::string> ca = dry_run_cells(c.dispersions, a, &ra), cb = dry_run_cells(g.campaign.dispersions, b, &rb);
    BOOST_TEST_REQUIRE(ca.size() == columns.size());
    BOOST_TEST(std::vector<std::string>(ca.begin(), ca.end() - 1) == cb, boost::test_tools::per_element());
    BOOST_TEST(ca.back() == csv_number(v[0]));
    int checked = 0;
    for (const Dispersion* x : registered_dispersions())
      x->check_reached(c, 0, a, ra, [&](const std::string& name, double drawn, double used) {
        if (name == "mu_tolerance") ++checked;
        BOOST_TEST(std::abs(drawn - used) <= 1e-9 * std::max(1.0, std::abs(drawn)), name);
      });
    BOOST_TEST(checked == 1);
  }
}

BOOST_AUTO_TEST_CASE(docs_campaign_md_lists_every_registered_dispersion_of_the_campaign_files) {
  std::ifstream in(std::string(ETALON_SOURCE_DIR) + "/docs/campaign.md");
  BOOST_TEST_REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  for (const std::string& key : dispersion_keys()) {
    if (key == "mu_tolerance") continue;  // this file's
    BOOST_TEST(doc.find("| `" + key + "` |") != std::string::npos, "docs/campaign.md's dispersion table names " << key);
  }
  // ... and no other key.
  const std::size_t start = doc.find("| key | value | stream |");
  BOOST_TEST_REQUIRE(start != std::string::npos);
  const std::string table = doc.substr(start, doc.find("\n\n", start) - start);
  // Each row "| `key` | ..." (a plain scan: std::regex trips GCC 12's maybe-uninitialized under the sanitizers).
  for (std::size_t at = table.find("\n| `"); at != std::string::npos; at = table.find("\n| `", at + 1)) {
    const std::size_t begin = at + 4, end = table.find('`', begin);
    BOOST_TEST_REQUIRE(end != std::string::npos);
    const std::string key = table.substr(begin, end - begin);
    BOOST_TEST(find_dispersion(key) != nullptr, "docs/campaign.md lists " << key << ", which no file registers");
  }
}

}  // namespace
}  // namespace etalon
