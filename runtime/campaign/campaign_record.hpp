#pragma once
// A campaign's summary as a record: what it states besides the figures (the header: the campaign,
// its seed and runs, the controller, the criteria, each law's identity and gains), the JSON of the
// summary (docs/montecarlo.md), and the identity a shard carries so that only shards of one
// campaign, flown by one version of etalon, are merged. The header is taken from the campaign file
// once and travels in every shard, so a merge needs no campaign file and states what one process
// would.
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/campaign_summary.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace etalon {

// The version of etalon that flies: the project's version and the source revision it was built
// from (git describe at configure time; "unknown" outside a git checkout).
std::string etalon_version();

// SHA-256 (OpenSSL's libcrypto), in hex, of the bytes of every input the campaign reads (its file,
// a program stream) and of the runs and seed it flies with, which the command line may change.
std::string campaign_digest(const CampaignFile& f);

struct CampaignIdentity {
  std::string digest, version;
  std::uint64_t runs = 0, seed = 0;
  bool operator==(const CampaignIdentity& o) const {
    return digest == o.digest && version == o.version && runs == o.runs && seed == o.seed;
  }
};
CampaignIdentity campaign_identity(const CampaignFile& f);

// What a law's summary states besides its figures, and what its printed lines depend on.
struct LawHeader {
  std::string law, equations;
  bool baseline = false;
  nlohmann::json gains;            // the law's gains (a baseline's ζ, ω_n and hysteresis)
  bool limits_actuators = false;   // a torque or rate limit: saturation is reported
  bool singular_at_180 = false;    // a law singular at φ = 180°: the failure rate by φ0 is reported
};

struct CampaignHeader {
  std::string campaign;            // the campaign file as given
  std::uint64_t seed = 0, runs = 0;
  double confidence = 0.9;
  nlohmann::json controller;       // "continuous" or {rate_hz, gyro_noise_rad_s}
  double duration_s = 0;
  nlohmann::json criteria;
  std::vector<LawHeader> laws;
};
CampaignHeader campaign_header(const CampaignFile& f);
nlohmann::json to_json(const CampaignHeader& h);
CampaignHeader header_from_json(const nlohmann::json& j);  // std::runtime_error if malformed

// A law's summary as JSON (the figures, the statement, the worst runs, the φ0 bins, the first
// runs that did not converge) with its header's keys.
nlohmann::json law_summary_json(const LawHeader& law, const LawSummary& s);
// The campaign's summary: the header's keys, "laws", and "timing" as given.
nlohmann::json campaign_summary_json(const CampaignHeader& h, const std::vector<LawSummary>& laws,
                                     const nlohmann::json& timing);

// The tally of a law as JSON and back, exactly (figures as their ordered bits).
nlohmann::json to_json(const LawTally& t);
LawTally tally_from_json(const nlohmann::json& j);  // std::runtime_error if malformed

}  // namespace etalon
