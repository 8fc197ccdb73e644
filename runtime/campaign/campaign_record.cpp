#include "etalon/runtime/campaign/campaign_record.hpp"

#include <openssl/evp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#ifndef ETALON_VERSION
#error "ETALON_VERSION is set by runtime/CMakeLists.txt"
#endif

namespace etalon {

using nlohmann::json;

std::string etalon_version() { return ETALON_VERSION; }

std::string campaign_digest(const CampaignFile& f) {
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) throw std::runtime_error("SHA-256 is not available");
  auto update = [&](const std::string& bytes) {
    const std::string length = std::to_string(bytes.size()) + ":";   // so that inputs cannot run into each other
    EVP_DigestUpdate(ctx.get(), length.data(), length.size());
    EVP_DigestUpdate(ctx.get(), bytes.data(), bytes.size());
  };
  for (const std::string& in : f.inputs) {
    std::ifstream file(in, std::ios::binary);
    if (!file) throw std::invalid_argument("campaign input '" + in + "' cannot be read for its digest");
    update(std::string(std::istreambuf_iterator<char>(file), {}));
  }
  update("runs " + std::to_string(f.runs) + ", seed " + std::to_string(f.campaign.seed));
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  EVP_DigestFinal_ex(ctx.get(), digest, &size);
  std::string hex;
  char byte[3];
  for (unsigned int i = 0; i < size; ++i) std::snprintf(byte, sizeof byte, "%02x", digest[i]), hex += byte;
  return hex;
}

CampaignIdentity campaign_identity(const CampaignFile& f) {
  return {campaign_digest(f), etalon_version(), f.runs, f.campaign.seed};
}

CampaignHeader campaign_header(const CampaignFile& f) {
  const Campaign& c = f.campaign;
  CampaignHeader h;
  h.campaign = f.path, h.seed = c.seed, h.runs = f.runs, h.confidence = f.confidence;
  const RunSpec& run = c.laws.front();
  h.controller = run.rate_hz > 0 ? json{{"rate_hz", run.rate_hz}, {"gyro_noise_rad_s", run.gyro.noise_rad_s}} : json("continuous");
  h.duration_s = run.duration;
  const ConvergenceCriteria& k = c.criteria;
  h.criteria = {{"final_error_deg", k.final_error_deg}, {"final_rate_rad_s", k.final_rate_error}, {"settle_deg", k.settle_deg}};
  for (const RunSpec& l : c.laws) {
    LawHeader lh;
    lh.law = l.law_name(), lh.equations = l.law_equations(), lh.baseline = l.baseline.has_value();
    if (l.baseline) {
      const BaselineSpec& b = *l.baseline;
      lh.gains = {{"zeta", b.zeta}, {"omega_n", b.omega_n}};
      if (b.baseline().has_hysteresis()) lh.gains["hysteresis"] = b.hysteresis;
    } else {
      lh.gains = l.setup.gains.describe();
    }
    lh.limits_actuators = l.setup.plant.actuator.limits_torque() || l.setup.plant.actuator.limits_rate();
    lh.singular_at_180 = !lh.baseline && l.setup.law.singular_at_180();
    h.laws.push_back(lh);
  }
  return h;
}

json to_json(const CampaignHeader& h) {
  json laws = json::array();
  for (const LawHeader& l : h.laws)
    laws.push_back({{"law", l.law}, {"equations", l.equations}, {"baseline", l.baseline}, {"gains", l.gains},
                    {"limits_actuators", l.limits_actuators}, {"singular_at_180", l.singular_at_180}});
  return {{"campaign", h.campaign}, {"seed", h.seed}, {"runs", h.runs}, {"confidence", h.confidence},
          {"controller", h.controller}, {"duration_s", h.duration_s}, {"criteria", h.criteria}, {"laws", laws}};
}

CampaignHeader header_from_json(const json& j) {
  try {
    CampaignHeader h;
    h.campaign = j.at("campaign").get<std::string>();
    h.seed = j.at("seed").get<std::uint64_t>(), h.runs = j.at("runs").get<std::uint64_t>();
    h.confidence = j.at("confidence").get<double>();
    h.controller = j.at("controller"), h.duration_s = j.at("duration_s").get<double>(), h.criteria = j.at("criteria");
    for (const json& l : j.at("laws"))
      h.laws.push_back({l.at("law").get<std::string>(), l.at("equations").get<std::string>(), l.at("baseline").get<bool>(),
                        l.at("gains"), l.at("limits_actuators").get<bool>(), l.at("singular_at_180").get<bool>()});
    return h;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("a campaign header is malformed: ") + e.what());
  }
}

namespace {

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json percentiles_json(const Percentiles& p) {
  json values = json::array();
  for (double v : p.values) values.push_back(finite_or_null(v));
  return {{"count", p.count}, {"values", values}};
}

}  // namespace

json law_summary_json(const LawHeader& law, const LawSummary& s) {
  json bins = json::array();
  for (const AngleBin& b : s.phi0_bins)
    if (b.runs)
      bins.push_back({{"phi0_deg", {b.lo_deg, b.lo_deg + 10}}, {"runs", b.runs}, {"refused", b.refused},
                      {"failures", b.failures},
                      {"failure_rate", b.runs > b.refused ? finite_or_null(static_cast<double>(b.failures) / static_cast<double>(b.runs - b.refused)) : json(nullptr)}});
  json failures = json::array();
  for (const FailedRun& r : s.first_failures)
    failures.push_back({{"run", r.run}, {"outcome", to_string(r.outcome)}, {"phi0_deg", r.phi0_deg},
                        {"final_error_deg", r.final_error_deg}, {"message", r.message}});
  json j = {{"runs", s.runs}, {"flown", s.flown}, {"converged", s.converged}, {"not_converged", s.not_converged},
            {"failed", s.failed}, {"refused", s.refused}, {"converged_fraction", s.converged_fraction},
            {"confidence", s.confidence}, {"converged_lower_bound", s.converged_lower_bound},
            {"statement", reviewer_statement(s)},
            {"percentile_levels", Percentiles::levels},
            {"settling_time_s", percentiles_json(s.settling_time)}, {"peak_rate_rad_s", percentiles_json(s.peak_rate)},
            {"peak_torque_n_m", percentiles_json(s.peak_torque)}, {"max_mu_error", percentiles_json(s.max_mu_error)},
            {"final_error_deg", percentiles_json(s.final_error_deg)},
            {"predicted_settling_time_s", percentiles_json(s.predicted_settling_time)},
            {"max_phi_deviation_deg", percentiles_json(s.max_phi_deviation_deg)},
            {"sign_switches", percentiles_json(s.sign_switches)},
            {"saturated_runs", s.saturated}, {"saturated_time_s", percentiles_json(s.saturated_time)},
            {"worst_runs", {{"settling_time", s.worst_settling}, {"peak_torque", s.worst_torque}, {"max_mu_error", s.worst_mu_error}}},
            {"phi0_bins", bins}};
  j["law"] = law.law;
  j["equations"] = law.equations;
  j["baseline"] = law.baseline;
  j["prediction"] = law.baseline ? "small-angle linearization (not an exact transient)" : "exact transient";
  j["gains"] = law.gains;
  if (law.baseline) j["max_mu_error"] = nullptr;
  j["not_converged_runs"] = failures;
  return j;
}

json campaign_summary_json(const CampaignHeader& h, const std::vector<LawSummary>& laws, const json& timing) {
  if (laws.size() != h.laws.size()) throw std::invalid_argument("campaign_summary_json: summaries and laws differ in number");
  json out = json::array();
  for (std::size_t l = 0; l < laws.size(); ++l) out.push_back(law_summary_json(h.laws[l], laws[l]));
  return {{"campaign", h.campaign}, {"seed", h.seed}, {"runs", h.runs}, {"controller", h.controller},
          {"duration_s", h.duration_s}, {"criteria", h.criteria}, {"laws", out}, {"timing", timing}};
}

namespace {

json ranked_json(const std::vector<RankedRun>& v) {
  json out = json::array();
  for (const RankedRun& r : v) out.push_back({ordered_bits(r.figure), r.run});
  return out;
}
std::vector<RankedRun> ranked_from(const json& j) {
  std::vector<RankedRun> out;
  for (const json& r : j) out.push_back({from_ordered_bits(r.at(0).get<std::uint64_t>()), r.at(1).get<std::uint64_t>()});
  return out;
}

}  // namespace

json to_json(const LawTally& t) {
  json bins = json::array();
  for (const AngleBin& b : t.phi0_bins) bins.push_back({b.runs, b.refused, b.failures});
  json failures = json::array();
  for (const FailedRun& f : t.first_failures)
    failures.push_back({{"run", f.run}, {"outcome", static_cast<int>(f.outcome)}, {"phi0_deg", ordered_bits(f.phi0_deg)},
                        {"final_error_deg", ordered_bits(f.final_error_deg)}, {"message", f.message}});
  return {{"runs", t.runs}, {"converged", t.converged}, {"not_converged", t.not_converged}, {"failed", t.failed},
          {"refused", t.refused}, {"saturated", t.saturated}, {"phi0_bins", bins},
          {"worst_settling", ranked_json(t.worst_settling)}, {"worst_torque", ranked_json(t.worst_torque)},
          {"worst_mu_error", ranked_json(t.worst_mu_error)}, {"first_failures", failures}};
}

LawTally tally_from_json(const json& j) {
  try {
    LawTally t;
    t.runs = j.at("runs").get<std::uint64_t>(), t.converged = j.at("converged").get<std::uint64_t>();
    t.not_converged = j.at("not_converged").get<std::uint64_t>(), t.failed = j.at("failed").get<std::uint64_t>();
    t.refused = j.at("refused").get<std::uint64_t>(), t.saturated = j.at("saturated").get<std::uint64_t>();
    const json& bins = j.at("phi0_bins");
    if (bins.size() != t.phi0_bins.size()) throw std::runtime_error("a tally has " + std::to_string(bins.size()) + " phi0 bins");
    for (std::size_t b = 0; b < t.phi0_bins.size(); ++b) {
      t.phi0_bins[b].runs = bins[b].at(0).get<std::uint64_t>();
      t.phi0_bins[b].refused = bins[b].at(1).get<std::uint64_t>();
      t.phi0_bins[b].failures = bins[b].at(2).get<std::uint64_t>();
    }
    t.worst_settling = ranked_from(j.at("worst_settling"));
    t.worst_torque = ranked_from(j.at("worst_torque"));
    t.worst_mu_error = ranked_from(j.at("worst_mu_error"));
    for (const json& f : j.at("first_failures")) {
      const int o = f.at("outcome").get<int>();
      if (o < 0 || o > static_cast<int>(RunOutcome::refused)) throw std::runtime_error("a tally names outcome " + std::to_string(o));
      t.first_failures.push_back({f.at("run").get<std::uint64_t>(), static_cast<RunOutcome>(o),
                                  from_ordered_bits(f.at("phi0_deg").get<std::uint64_t>()),
                                  from_ordered_bits(f.at("final_error_deg").get<std::uint64_t>()),
                                  f.at("message").get<std::string>()});
    }
    if (t.converged + t.not_converged + t.failed + t.refused != t.runs) throw std::runtime_error("a tally's counts do not add up");
    return t;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("a tally is malformed: ") + e.what());
  }
}

}  // namespace etalon
