#define BOOST_TEST_MODULE runtime_campaign_store
// A campaign on disk against the campaign in memory: exact percentiles by radix selection against
// sorting, tallies merged in any order and any partition against one tally, shards merged against
// run_campaign + summarize of the same runs, the run table's bits read back, and the refusals of
// shards that are missing, doubled or of another campaign.
#include "etalon/runtime/campaign/campaign_merge.hpp"
#include "etalon/runtime/campaign/campaign_record.hpp"
#include "etalon/runtime/campaign/campaign_shard.hpp"
#include "etalon/runtime/campaign/exact_percentiles.hpp"
#include "etalon/runtime/campaign/law_tally.hpp"
#include "etalon/runtime/campaign/run_table.hpp"
#include "tests/test_runtime_support.hpp"
#include <boost/test/unit_test.hpp>

#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  std::string path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "etalon-store-test-XXXXXX").string();
    BOOST_REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

void require_same(const Percentiles& a, const Percentiles& b, const std::string& what) {
  BOOST_TEST(a.count == b.count, what);
  for (std::size_t l = 0; l < a.values.size(); ++l)
    // Equal as numbers (−0 and +0 are one value to a sort, the order statistic may be either).
    BOOST_TEST((a.values[l] == b.values[l] || (std::isnan(a.values[l]) && std::isnan(b.values[l]))), what << " level " << Percentiles::levels[l] << ": " << a.values[l] << " vs " << b.values[l]);
}

CampaignFile campaign(const std::string& name, std::uint64_t runs) {
  CampaignFile f = load_campaign(std::string(ETALON_SOURCE_DIR) + "/tests/campaigns/" + name);
  f.runs = runs;
  return f;
}

// The JSON of every law's summary: every figure, list and count a reader sees.
nlohmann::json summaries_json(const CampaignHeader& h, const std::vector<LawSummary>& laws) {
  return campaign_summary_json(h, laws, nullptr);
}

}  // namespace

BOOST_AUTO_TEST_CASE(exact_percentiles_equal_those_of_the_sorted_values_in_any_order) {
  std::mt19937_64 rng(7);
  for (std::size_t n : {1u, 2u, 7u, 100u, 1000u, 65537u}) {
    // Duplicates, infinities, negatives, values sharing their high bits (the digits of a pass).
    std::vector<std::vector<double>> figures(4);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < n; ++i) {
      figures[0].push_back(std::round(u(rng) * 5));                       // few distinct values
      figures[1].push_back(i % 13 == 0 ? INFINITY : 10 + u(rng) * 1e-9);  // one exponent, close values
      figures[2].push_back(std::ldexp(u(rng), static_cast<int>(rng() % 200) - 100));
      figures[3].push_back(i % 3 ? -INFINITY : u(rng));
    }
    std::vector<std::uint64_t> counts;
    for (const auto& f : figures) counts.push_back(f.size());
    int passes = 0;
    const auto scan = [&](const FigureVisit& visit) {
      ++passes;
      std::vector<std::pair<std::size_t, double>> shown;
      for (std::size_t f = 0; f < figures.size(); ++f)
        for (double x : figures[f]) shown.emplace_back(f, x);
      std::shuffle(shown.begin(), shown.end(), rng);  // a different order every pass
      for (const auto& [f, x] : shown) visit(f, x);
    };
    const std::vector<Percentiles> exact = exact_percentiles(counts, scan);
    BOOST_TEST(passes == 4);
    for (std::size_t f = 0; f < figures.size(); ++f)
      require_same(exact[f], percentiles(figures[f]), "n " + std::to_string(n) + ", figure " + std::to_string(f));
  }
  // A figure without values has no percentiles; a scan that shows another number of values is refused.
  const std::vector<Percentiles> none = exact_percentiles({0}, [](const FigureVisit&) {});
  BOOST_TEST(none[0].count == 0u);
  BOOST_TEST(std::isnan(none[0].values[0]));
  require_throw_naming<std::logic_error>([] { exact_percentiles({3}, [](const FigureVisit& v) { v(0, 1.0), v(0, 2.0); }); },
                                         {"showed 2 values, expected 3"});
}

BOOST_AUTO_TEST_CASE(shard_file_names_are_read_exactly) {
  using Named = std::optional<std::pair<std::uint64_t, std::uint64_t>>;
  BOOST_TEST((shard_of_file_name("shard-3-of-8.h5") == Named({3, 8})));
  BOOST_TEST((shard_of_file_name(shard_file_name(999999999999998, 999999999999999)) ==
              Named({999999999999998, 999999999999999})));   // 15 digits each, the most
  BOOST_TEST((shard_of_file_name("shard-03-of-8.h5") == Named({3, 8})));   // named so; complete_shards refuses it
  for (const char* other : {"shard-3-of-8.h5.partial-x", ".shard-3-of-8.h5.partial-abc", "shard-3-of-8.h", "shard--of-8.h5",
                            "shard-3-of-.h5", "shard-3of-8.h5", "shard-+3-of-8.h5", "shard-1000000000000000-of-8.h5",
                            "shard-3-of-1000000000000000.h5",
                            "shard-3-of-8.h5x", "Shard-3-of-8.h5", "shard-3-of-8", ""})
    BOOST_TEST(!shard_of_file_name(other), other);
}

BOOST_AUTO_TEST_CASE(ordered_bits_keep_the_order_of_the_numbers) {
  const std::vector<double> xs{-INFINITY, -1e300, -1, -1e-300, -0.0, 0.0, 1e-300, 1, 1e300, INFINITY};
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) BOOST_TEST(ordered_bits(xs[i]) < ordered_bits(xs[i + 1]), xs[i]);
  for (double x : xs) BOOST_TEST(same_bits(from_ordered_bits(ordered_bits(x)), x));
}

BOOST_AUTO_TEST_CASE(tallies_merged_in_any_partition_and_order_equal_one_tally) {
  // Results with ties, failures, refusals and infinite settling times.
  std::mt19937_64 rng(11);
  std::vector<RunResult> runs(500);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RunResult& r = runs[i];
    r.run = i;
    const auto k = rng() % 10;
    r.outcome = k < 6 ? RunOutcome::converged : k < 8 ? RunOutcome::not_converged : k < 9 ? RunOutcome::failed : RunOutcome::refused;
    r.message = r.outcome == RunOutcome::converged ? "" : "run " + std::to_string(i);
    r.phi0_deg = static_cast<double>(rng() % 1800) / 10;
    r.settling_time = static_cast<double>(rng() % 7);
    r.peak_torque = static_cast<double>(rng() % 5);
    r.max_mu_error = static_cast<double>(rng() % 3) * 1e-12;
    r.saturated_time = rng() % 4 == 0 ? 1.5 : 0;
  }
  LawTally one;
  for (const RunResult& r : runs) one.add(r);
  const nlohmann::json expected = to_json(one);
  BOOST_TEST(one.worst_settling.size() == LawTally::worst_kept);
  BOOST_TEST(std::isinf(one.worst_settling.front().figure));  // a run that did not converge never settled
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::size_t> order(runs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<LawTally> parts(1 + rng() % 9);
    for (std::size_t i : order) parts[rng() % parts.size()].add(runs[i]);
    std::shuffle(parts.begin(), parts.end(), rng);
    LawTally merged;
    for (const LawTally& p : parts) merged.merge(p);
    BOOST_TEST(to_json(merged) == expected, "trial " << trial << ": " << to_json(merged).dump() << " vs " << expected.dump());
    BOOST_TEST(to_json(tally_from_json(to_json(merged))) == expected);
  }
}

BOOST_AUTO_TEST_CASE(a_run_table_reads_back_bit_for_bit) {
  TempDir dir;
  std::vector<RunResult> rows(37);
  std::vector<DrawRow> draws(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    RunResult& r = rows[i];
    r.run = 1000 + 3 * i;
    r.outcome = static_cast<RunOutcome>(i % 4);
    r.message = i % 4 ? "quote \" comma , newline \n ü " + std::to_string(i) : "";
    r.settling_time = i % 5 ? 1.0 / static_cast<double>(i + 1) : INFINITY;
    r.peak_torque = std::nextafter(static_cast<double>(i), 1e9);
    r.samples = i * i, r.sign_switches = i % 3;
    draws[i] = {static_cast<double>(i), i % 2 ? NAN : -0.5};
  }
  const std::string path = dir.path + "/t.h5";
  {
    RunTableWriter w(path, {{"law_a", "(5.1)-(5.6)", false, {"x", "y"}}}, rows.size());
    w.append(0, std::vector<RunResult>(rows.begin(), rows.begin() + 10), std::vector<DrawRow>(draws.begin(), draws.begin() + 10));
    w.append(0, std::vector<RunResult>(rows.begin() + 10, rows.end()), std::vector<DrawRow>(draws.begin() + 10, draws.end()));
    w.set_attribute("note", "ü");
    w.close();
  }
  const RunTableReader t(path);
  BOOST_TEST(t.rows(0) == rows.size());
  BOOST_TEST(t.attribute("note") == "ü");
  std::vector<DrawRow> back_draws;
  const std::vector<RunResult> back = t.read(0, 0, rows.size(), &back_draws);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    BOOST_TEST(back[i].run == rows[i].run);
    BOOST_TEST(static_cast<int>(back[i].outcome) == static_cast<int>(rows[i].outcome));
    BOOST_TEST(back[i].message == rows[i].message);
    BOOST_TEST(same_bits(back[i].settling_time, rows[i].settling_time));
    BOOST_TEST(same_bits(back[i].peak_torque, rows[i].peak_torque));
    BOOST_TEST(back[i].samples == rows[i].samples);
    BOOST_TEST(back[i].sign_switches == rows[i].sign_switches);
    for (std::size_t d = 0; d < 2; ++d) BOOST_TEST(same_bits(back_draws[i][d], draws[i][d]));
  }
  require_throw_naming<std::runtime_error>([&] { RunTableWriter again(path, {}, 1); }, {path});
  require_throw_naming<std::runtime_error>([&] { t.read(0, 30, 8); }, {"fewer than asked"});
}

BOOST_AUTO_TEST_CASE(shards_merged_equal_the_campaign_summarized_in_memory) {
  for (const auto& [name, runs] : std::vector<std::pair<std::string, std::uint64_t>>{
           {"small.json", 60}, {"baselines_small.json", 20}, {"all_refused.json", 20}}) {
    const CampaignFile f = campaign(name, runs);
    const CampaignResults memory = run_campaign(f.campaign, run_indices(f.runs), 2);
    std::vector<LawSummary> expected;
    for (const auto& law : memory.by_law) expected.push_back(summarize(law, f.confidence));
    const CampaignHeader header = campaign_header(f);
    const CampaignIdentity id = campaign_identity(f);
    for (std::uint64_t shards : {std::uint64_t{1}, std::uint64_t{3}, std::uint64_t{7}}) {
      TempDir dir;
      // Flown in reverse order, given to the merge as files in reverse order: the same summary.
      std::vector<std::string> files;
      for (std::uint64_t i = shards; i-- > 0;) files.push_back(fly_shard(f, id, i, shards, dir.path, 1, 4).path);
      const MergedCampaign m = merge_shards(shards_to_merge(files));
      BOOST_TEST(summaries_json(m.header, m.laws) == summaries_json(header, expected),
                 name << ", " << shards << " shards:\n" << summaries_json(m.header, m.laws).dump() << "\nvs\n"
                      << summaries_json(header, expected).dump());
      BOOST_TEST((m.identity == id));
    }
  }
}

BOOST_AUTO_TEST_CASE(shards_missing_doubled_or_of_another_campaign_are_refused_by_name) {
  const CampaignFile f = campaign("small.json", 30);
  CampaignFile other = f;
  other.campaign.seed += 1;
  const CampaignIdentity id = campaign_identity(f), other_id = campaign_identity(other);
  BOOST_TEST(id.digest != other_id.digest);  // the seed is part of what a shard is of
  TempDir a, b;
  for (std::uint64_t i = 0; i < 3; ++i) fly_shard(f, id, i, 3, a.path, 1, 1);
  fly_shard(other, other_id, 1, 3, b.path, 1, 1);
  const std::string a0 = a.path + "/shard-0-of-3.h5", a1 = a.path + "/shard-1-of-3.h5", a2 = a.path + "/shard-2-of-3.h5";
  const std::string b1 = b.path + "/shard-1-of-3.h5";
  require_throw_naming<std::invalid_argument>([&] { shards_to_merge({a0, a2}); }, {"1 of 3 shards missing", "shard-1-of-3.h5"});
  require_throw_naming<std::invalid_argument>([&] { shards_to_merge({a0, a1, a2, a1}); }, {"shard 1 is given twice", a1});
  require_throw_naming<std::invalid_argument>([&] { shards_to_merge({a0, b1, a2}); }, {b1, "not of the campaign"});
  // A directory holding shards of another campaign: refused before anything flies into it.
  require_throw_naming<std::invalid_argument>([&] { complete_shards(b.path, id, 3); }, {b1, "another campaign"});
  require_throw_naming<std::invalid_argument>([&] { complete_shards(a.path, id, 4); }, {"one of 3 shards, not of 4"});
  require_throw_naming<std::invalid_argument>([&] { fly_shard(f, id, 1, 3, a.path, 1, 1); }, {a1, "exists already"});
  // A file that is no shard, named as one.
  { std::ofstream(a.path + "/shard-9-of-9.h5") << "not HDF5"; }
  require_throw_naming<std::invalid_argument>([&] { shards_to_merge({a.path}); }, {"shard-9-of-9.h5", "no HDF5 file"});
  fs::remove(a.path + "/shard-9-of-9.h5");
  // A killed flight's temporary is no shard: ignored by the merge, removed by the next flight of its shard.
  { std::ofstream(a.path + "/.shard-1-of-3.h5.partial-0123456789ab") << "half"; }
  BOOST_TEST(shards_to_merge({a.path}).size() == 3u);
  const std::vector<bool> complete = complete_shards(a.path, id, 3);
  BOOST_TEST((complete == std::vector<bool>{true, true, true}));
  fs::remove(a1);
  fly_shard(f, id, 1, 3, a.path, 1, 1);
  BOOST_TEST(!fs::exists(a.path + "/.shard-1-of-3.h5.partial-0123456789ab"));
  // Shard ranges cover the runs once.
  std::uint64_t next = 0;
  for (std::uint64_t i = 0; i < 7; ++i) {
    const ShardRange r = shard_range(100, i, 7);
    BOOST_TEST(r.first == next);
    next += r.count;
  }
  BOOST_TEST(next == 100u);
  require_throw_naming<std::invalid_argument>([] { shard_range(5, 0, 6); }, {"[1, 5]", "6"});
  require_throw_naming<std::invalid_argument>([] { shard_range(5, 3, 3); }, {"shard 3 is no shard of 3"});
}
