#include "etalon/runtime/campaign/campaign_merge.hpp"

#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/exact_percentiles.hpp"
#include "etalon/runtime/campaign/run_table.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace etalon {

namespace fs = std::filesystem;

std::vector<ShardInfo> shards_to_merge(const std::vector<std::string>& places) {
  std::vector<std::string> files;
  for (const std::string& p : places) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> here;
      for (const fs::directory_entry& e : fs::directory_iterator(p))
        if (shard_of_file_name(e.path().filename().string())) here.push_back(e.path().string());
      if (here.empty()) throw std::invalid_argument("--merge '" + p + "' holds no shard file (shard-I-of-N.h5)");
      std::sort(here.begin(), here.end());
      files.insert(files.end(), here.begin(), here.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      throw std::invalid_argument("--merge '" + p + "' is neither a directory nor a shard file");
    }
  }
  std::map<std::uint64_t, ShardInfo> by_index;
  const ShardInfo* first = nullptr;
  for (const std::string& f : files) {
    ShardInfo info;
    try {
      info = read_shard(f);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
    if (first && !(info.identity == first->identity && info.shards == first->shards))
      throw std::invalid_argument("shard '" + f + "' is not of the campaign of '" + first->path + "' (" +
                                  std::to_string(info.shards) + " shards, digest " + info.identity.digest.substr(0, 12) +
                                  ", version " + info.identity.version + "; there: " + std::to_string(first->shards) +
                                  " shards, digest " + first->identity.digest.substr(0, 12) + ", version " +
                                  first->identity.version + ")");
    const auto [at, fresh] = by_index.emplace(info.shard, info);
    if (!fresh) throw std::invalid_argument("shard " + std::to_string(info.shard) + " is given twice: '" + at->second.path + "' and '" + f + "'");
    if (!first) first = &at->second;
  }
  std::vector<ShardInfo> out;
  const std::uint64_t n = first->shards;
  std::string missing;
  std::uint64_t missing_count = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto it = by_index.find(i);
    if (it != by_index.end()) {
      out.push_back(it->second);
    } else if (++missing_count <= 5) {
      missing += (missing.empty() ? "" : ", ") + shard_file_name(i, n);
    }
  }
  if (missing_count)
    throw std::invalid_argument(std::to_string(missing_count) + " of " + std::to_string(n) + " shards missing: " + missing +
                                (missing_count > 5 ? ", ..." : "") + " (fly them with --shard I/N or --resume DIR)");
  return out;
}

MergedCampaign merge_shards(const std::vector<ShardInfo>& shards) {
  if (shards.empty()) throw std::invalid_argument("no shard to merge");
  MergedCampaign m;
  m.header = shards.front().header, m.identity = shards.front().identity;
  const std::size_t laws = m.header.laws.size();
  for (std::size_t law = 0; law < laws; ++law) {
    LawTally tally;
    for (const ShardInfo& s : shards) tally.merge(s.tallies.at(law));
    const std::vector<std::uint64_t> counts(summarized_figures, tally.flown());
    const auto scan = [&](const FigureVisit& visit) {
      for (const ShardInfo& s : shards) {
        const RunTableReader t(s.path);
        for (std::uint64_t at = 0; at < s.range.count; at += table_block_rows) {
          const std::uint64_t n = std::min(table_block_rows, s.range.count - at);
          for (const RunResult& r : t.read(law, at, n, nullptr, true)) {
            if (!r.flown()) continue;
            const auto v = summarized_values(r);
            for (std::size_t k = 0; k < v.size(); ++k) visit(k, v[k]);
          }
        }
      }
    };
    m.laws.push_back(summarize(tally, exact_percentiles(counts, scan), m.header.confidence));
  }
  return m;
}


void write_runs_csv(const std::vector<ShardInfo>& shards, std::FILE* f) {
  // max_mu_error is empty for a baseline (no exact transient); "baseline" is 1 for one.
  std::fputs("law,baseline,run,outcome,phi0_deg,rate0,settling_time,predicted_settling_time,peak_rate,peak_torque,"
             "max_mu_error,max_phi_deviation_deg,final_error_deg,final_rate,end_time,samples,saturated_time,sign_switches,"
             "message\n", f);
  if (shards.empty()) return;
  const CampaignHeader& h = shards.front().header;
  for (std::size_t l = 0; l < h.laws.size(); ++l) {
    const bool baseline = h.laws[l].baseline;
    for (const ShardInfo& s : shards) {
      const RunTableReader t(s.path);
      for (std::uint64_t at = 0; at < s.range.count; at += table_block_rows) {
        const std::uint64_t n = std::min(table_block_rows, s.range.count - at);
        for (const RunResult& x : t.read(l, at, n)) {
          char mu[32] = "";
          if (!baseline) std::snprintf(mu, sizeof mu, "%.17g", x.max_mu_error);
          std::fprintf(f, "%s,%d,%llu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%llu,%.17g,%llu,%s\n",
                       h.laws[l].law.c_str(), baseline ? 1 : 0, static_cast<unsigned long long>(x.run), to_string(x.outcome),
                       x.phi0_deg, x.rate0, x.settling_time, x.predicted_settling_time, x.peak_rate, x.peak_torque, mu,
                       x.max_phi_deviation_deg, x.final_error_deg, x.final_rate, x.end_time,
                       static_cast<unsigned long long>(x.samples), x.saturated_time,
                       static_cast<unsigned long long>(x.sign_switches), csv_quoted(x.message).c_str());
        }
      }
    }
  }
}

void write_runs_table(const std::vector<ShardInfo>& shards, const std::string& path) {
  if (shards.empty()) throw std::invalid_argument("no shard to write");
  const CampaignHeader& h = shards.front().header;
  std::vector<TableLaw> laws;
  {
    const RunTableReader first(shards.front().path);
    laws = first.laws();
  }
  std::uint64_t rows = 0;
  for (const ShardInfo& s : shards) rows += s.range.count;
  RunTableWriter w(path, laws, rows);
  w.set_attribute("campaign_header", to_json(h).dump());
  for (std::size_t l = 0; l < laws.size(); ++l)
    for (const ShardInfo& s : shards) {
      const RunTableReader t(s.path);
      for (std::uint64_t at = 0; at < s.range.count; at += table_block_rows) {
        const std::uint64_t n = std::min(table_block_rows, s.range.count - at);
        std::vector<DrawRow> draws;
        const std::vector<RunResult> rows = t.read(l, at, n, &draws);
        w.append(l, rows, draws);
      }
    }
  w.close();
}

}  // namespace etalon
