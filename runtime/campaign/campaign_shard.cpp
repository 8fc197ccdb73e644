#include "etalon/runtime/campaign/campaign_shard.hpp"

#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/run_table.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace etalon {

namespace fs = std::filesystem;
using nlohmann::json;

ShardRange shard_range(std::uint64_t runs, std::uint64_t shard, std::uint64_t shards) {
  if (shards < 1 || shards > runs)
    throw std::invalid_argument("the shard count must be in [1, " + std::to_string(runs) + "] (the runs), got " + std::to_string(shards));
  if (shard >= shards)
    throw std::invalid_argument("shard " + std::to_string(shard) + " is no shard of " + std::to_string(shards) + " (0 to " +
                                std::to_string(shards - 1) + ")");
  // ⌊I·runs/N⌋ without overflow: runs < 2^53 and N ≤ runs, in 128 bits.
  const auto at = [&](std::uint64_t i) {
    return static_cast<std::uint64_t>(static_cast<unsigned __int128>(i) * runs / shards);
  };
  return {at(shard), at(shard + 1) - at(shard)};
}

std::string shard_file_name(std::uint64_t shard, std::uint64_t shards) {
  return "shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".h5";
}

namespace {

// At most 15 decimal digits from name[at] on, the next character not a digit; advances `at`.
bool read_count(const std::string& name, std::size_t& at, std::uint64_t& value) {
  const std::size_t from = at;
  value = 0;
  while (at < name.size() && name[at] >= '0' && name[at] <= '9') {
    if (at - from == 15) return false;
    value = value * 10 + static_cast<std::uint64_t>(name[at++] - '0');
  }
  return at > from;
}

}  // namespace

std::optional<std::pair<std::uint64_t, std::uint64_t>> shard_of_file_name(const std::string& name) {
  static const std::string head = "shard-", middle = "-of-", tail = ".h5";
  std::uint64_t shard = 0, shards = 0;
  std::size_t at = head.size();
  if (name.compare(0, head.size(), head) != 0 || !read_count(name, at, shard) ||
      name.compare(at, middle.size(), middle) != 0)
    return std::nullopt;
  at += middle.size();
  if (!read_count(name, at, shards) || name.compare(at, std::string::npos, tail) != 0) return std::nullopt;
  return std::make_pair(shard, shards);
}

namespace {

json identity_json(const CampaignIdentity& id) {
  return {{"digest", id.digest}, {"version", id.version}, {"runs", id.runs}, {"seed", id.seed}};
}

std::vector<TableLaw> table_laws(const Campaign& c, const CampaignHeader& h) {
  std::vector<TableLaw> laws;
  for (std::size_t l = 0; l < h.laws.size(); ++l)
    laws.push_back({h.laws[l].law, h.laws[l].equations, h.laws[l].baseline, table_draw_columns(c, l)});
  return laws;
}

// The numbers of a dry-run cell: a number, or a quoted list of them separated by spaces.
std::vector<double> cell_numbers(std::string cell) {
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
  std::vector<double> out;
  const char* p = cell.c_str();
  while (*p) {
    while (*p == ' ') ++p;
    if (!*p) break;
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p) return {};  // text, not numbers
    out.push_back(x);
    p = end;
  }
  return out;
}

std::string temporary_name(const std::string& dir, const std::string& name) {
  std::random_device rd;
  const std::uint64_t r = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "%012llx", static_cast<unsigned long long>(r & 0xffffffffffffULL));
  return (fs::path(dir) / ("." + name + ".partial-" + suffix)).string();
}

void sync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

struct ShardWriter::Impl {
  std::string dir, temporary;
  std::uint64_t shard = 0, shards = 0;
  ShardRange range;
  std::uint64_t next = 0;  // the next run expected
  CampaignIdentity identity;
  CampaignHeader header;
  std::vector<LawTally> tallies;
  std::unique_ptr<RunTableWriter> table;
};

ShardWriter::ShardWriter(const std::string& dir, const CampaignFile& f, const CampaignIdentity& id, std::uint64_t shard,
                         std::uint64_t shards)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.range = shard_range(f.runs, shard, shards);
  m.dir = dir, m.shard = shard, m.shards = shards, m.next = m.range.first, m.identity = id;
  m.header = campaign_header(f);
  m.tallies.assign(f.campaign.laws.size(), LawTally{});
  const std::string name = shard_file_name(shard, shards);
  final_ = (fs::path(dir) / name).string();
  m.temporary = temporary_name(dir, name);
  m.table = std::make_unique<RunTableWriter>(m.temporary, table_laws(f.campaign, m.header), m.range.count);
}

ShardWriter::~ShardWriter() {
  if (impl_ && impl_->table) {
    impl_->table.reset();
    std::error_code ec;
    fs::remove(impl_->temporary, ec);
  }
}

void ShardWriter::add(const std::vector<std::uint64_t>& runs, const CampaignResults& results,
                      const std::vector<std::vector<DrawRow>>& draws) {
  Impl& m = *impl_;
  if (results.by_law.size() != m.tallies.size()) throw std::invalid_argument("shard: results of another number of laws");
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i] != m.next + i || runs[i] >= m.range.first + m.range.count)
      throw std::logic_error("shard " + std::to_string(m.shard) + ": run " + std::to_string(runs[i]) + " out of order (expected " +
                             std::to_string(m.next + i) + ")");
  for (std::size_t law = 0; law < m.tallies.size(); ++law) {
    if (results.by_law[law].size() != runs.size()) throw std::invalid_argument("shard: a law's results differ in number from the runs");
    for (const RunResult& r : results.by_law[law]) m.tallies[law].add(r);
    m.table->append(law, results.by_law[law], draws.at(law));
  }
  m.next += runs.size();
}

ShardInfo ShardWriter::commit() {
  Impl& m = *impl_;
  if (m.next != m.range.first + m.range.count)
    throw std::logic_error("shard " + std::to_string(m.shard) + ": " + std::to_string(m.next - m.range.first) + " of " +
                           std::to_string(m.range.count) + " runs added");
  json tallies = json::array();
  for (const LawTally& t : m.tallies) tallies.push_back(to_json(t));
  m.table->set_attribute("etalon_shard", json{{"shard", m.shard}, {"shards", m.shards}, {"first", m.range.first},
                                              {"count", m.range.count}, {"identity", identity_json(m.identity)}}
                                             .dump());
  m.table->set_attribute("campaign_header", to_json(m.header).dump());
  m.table->set_attribute("tallies", tallies.dump());
  m.table->close();
  m.table.reset();
  std::error_code ec;
  fs::rename(m.temporary, final_, ec);
  if (ec) {
    fs::remove(m.temporary);
    throw std::runtime_error("shard '" + final_ + "' cannot be put in place: " + ec.message());
  }
  sync_directory(m.dir);
  return {final_, m.shard, m.shards, m.range, m.identity, m.header, m.tallies};
}

ShardInfo read_shard(const std::string& path) {
  try {
    const RunTableReader t(path);
    if (!t.has_attribute("etalon_shard")) throw std::runtime_error("it holds no shard record");
    const json s = json::parse(t.attribute("etalon_shard"));
    ShardInfo info;
    info.path = path;
    info.shard = s.at("shard").get<std::uint64_t>(), info.shards = s.at("shards").get<std::uint64_t>();
    info.range = {s.at("first").get<std::uint64_t>(), s.at("count").get<std::uint64_t>()};
    const json& id = s.at("identity");
    info.identity = {id.at("digest").get<std::string>(), id.at("version").get<std::string>(), id.at("runs").get<std::uint64_t>(),
                     id.at("seed").get<std::uint64_t>()};
    info.header = header_from_json(json::parse(t.attribute("campaign_header")));
    for (const json& j : json::parse(t.attribute("tallies"))) info.tallies.push_back(tally_from_json(j));
    const ShardRange expected = shard_range(info.identity.runs, info.shard, info.shards);
    if (expected.first != info.range.first || expected.count != info.range.count)
      throw std::runtime_error("its range is not that of shard " + std::to_string(info.shard) + " of " + std::to_string(info.shards));
    if (info.tallies.size() != info.header.laws.size() || t.laws().size() != info.header.laws.size())
      throw std::runtime_error("its laws do not match its header");
    for (std::size_t l = 0; l < info.tallies.size(); ++l)
      if (t.rows(l) != info.range.count || info.tallies[l].runs != info.range.count)
        throw std::runtime_error("law " + info.header.laws[l].law + " has " + std::to_string(t.rows(l)) + " rows, expected " +
                                 std::to_string(info.range.count));
    return info;
  } catch (const json::exception& e) {
    throw std::runtime_error("'" + path + "' is not a complete shard: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("'" + path + "' is not a complete shard: " + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.find(path) != std::string::npos ? what : "'" + path + "' is not a complete shard: " + what);
  }
}

std::vector<std::string> table_draw_columns(const Campaign& c, std::size_t law) {
  const std::vector<std::string> names = dry_run_columns(c.dispersions);
  const std::vector<std::string> nominal = dry_run_cells(c.dispersions, RunDraw{}, &c.laws.at(law));
  std::vector<std::string> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::size_t n = k < nominal.size() ? cell_numbers(nominal[k]).size() : 1;
    if (n <= 1) out.push_back(names[k]);
    else
      for (std::size_t i = 0; i < n; ++i) out.push_back(names[k] + "." + std::to_string(i));
  }
  return out;
}

std::vector<std::vector<DrawRow>> table_draws(const Campaign& c, const std::vector<std::uint64_t>& runs, int threads) {
  const std::vector<std::string> names = dry_run_columns(c.dispersions);
  std::vector<std::vector<std::size_t>> arity(c.laws.size());  // numbers per dry-run cell, per law
  std::vector<std::vector<DrawRow>> out(c.laws.size());
  for (std::size_t law = 0; law < c.laws.size(); ++law) {
    const std::vector<std::string> nominal = dry_run_cells(c.dispersions, RunDraw{}, &c.laws[law]);
    std::size_t width = 0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      arity[law].push_back(std::max<std::size_t>(1, k < nominal.size() ? cell_numbers(nominal[k]).size() : 1));
      width += arity[law].back();
    }
    out[law].assign(runs.size(), DrawRow(width, NAN));
  }
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
      const DrawOrRefusal d = draw_or_refuse(c, runs[i]);
      if (!d.draw) return;
      for (std::size_t law = 0; law < c.laws.size(); ++law) {
        std::optional<RunSpec> built;
        try {
          built.emplace(build_run(c, law, *d.draw));
        } catch (const std::exception&) {  // refused: the draw's own cells only
        }
        const std::vector<std::string> cells = dry_run_cells(c.dispersions, *d.draw, built ? &*built : nullptr);
        DrawRow& row = out[law][i];
        std::size_t at = 0;
        for (std::size_t k = 0; k < names.size(); ++k) {
          const std::vector<double> x = k < cells.size() ? cell_numbers(cells[k]) : std::vector<double>{};
          if (x.size() == arity[law][k]) std::copy(x.begin(), x.end(), row.begin() + static_cast<std::ptrdiff_t>(at));
          at += arity[law][k];
        }
      }
    });
  });
  return out;
}

ShardInfo fly_shard(const CampaignFile& f, const CampaignIdentity& id, std::uint64_t shard, std::uint64_t shards,
                    const std::string& dir, int threads, std::size_t lanes, const ShardProgress& progress) {
  const ShardRange range = shard_range(f.runs, shard, shards);
  const std::string final_path = (fs::path(dir) / shard_file_name(shard, shards)).string();
  if (fs::exists(final_path)) throw std::invalid_argument("shard file '" + final_path + "' exists already");
  // This shard's temporaries a killed process left (never another shard's: those may be being
  // written by other processes sharing the directory, a job array's tasks).
  const std::string stale = "." + shard_file_name(shard, shards) + ".partial-";
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(stale, 0) == 0) {
      std::error_code ec;
      fs::remove(e.path(), ec);
    }
  ShardWriter w(dir, f, id, shard, shards);
  for (std::uint64_t done = 0; done < range.count;) {
    const std::uint64_t n = std::min(shard_block_runs, range.count - done);
    std::vector<std::uint64_t> runs(n);
    for (std::uint64_t k = 0; k < n; ++k) runs[k] = range.first + done + k;
    const CampaignResults r = run_campaign(f.campaign, runs, threads, lanes);
    w.add(runs, r, table_draws(f.campaign, runs, threads));
    done += n;
    if (progress) progress(done, range.count);
  }
  return w.commit();
}

std::vector<bool> complete_shards(const std::string& dir, const CampaignIdentity& id, std::uint64_t shards) {
  std::vector<bool> complete(shards, false);
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!shard_of_file_name(name)) continue;
    const std::string path = e.path().string();
    ShardInfo info;
    try {
      info = read_shard(path);
    } catch (const std::runtime_error& err) {
      throw std::invalid_argument(err.what());
    }
    if (info.shards != shards)
      throw std::invalid_argument("shard '" + path + "' is one of " + std::to_string(info.shards) + " shards, not of " +
                                  std::to_string(shards));
    if (!(info.identity == id))
      throw std::invalid_argument("shard '" + path + "' is of another campaign or version (digest " + info.identity.digest.substr(0, 12) +
                                  ", " + info.identity.version + ", " + std::to_string(info.identity.runs) + " runs, seed " +
                                  std::to_string(info.identity.seed) + "; this campaign: " + id.digest.substr(0, 12) + ", " +
                                  id.version + ", " + std::to_string(id.runs) + " runs, seed " + std::to_string(id.seed) + ")");
    if (info.shard >= shards || name != shard_file_name(info.shard, info.shards))
      throw std::invalid_argument("shard file '" + path + "' holds shard " + std::to_string(info.shard) + ", not the one it is named");
    complete[info.shard] = true;
  }
  return complete;
}

}  // namespace etalon
