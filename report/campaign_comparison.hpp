#pragma once
// The laws of one campaign side by side on the report's page: each law's own prediction of its
// transient against what it flew, at the nominal start and over the dispersed runs. For the paper's
// laws the prediction is their exact transient (the claim etalon proves); for the classical
// baselines (runtime/flight/baseline_law.hpp) it is the small-angle linearization, which is all
// their designers have. Every baseline is labelled as one and never called proved.
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/campaign_summary.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace etalon::report {

// "law_5_7_5_12 (5.7)-(5.12)" or "baseline:basilisk_mrp_pd (baseline)": a law's legend in figures.
std::string campaign_law_legend(const RunSpec& law);

// One law flown from the campaign's nominal start (no dispersion): its figures as the campaign
// reduces a run (fly_run), and φ(t) every output interval for the figure.
struct NominalFlight {
  RunResult figures;
  std::string data;  // the φ(t) data file, relative to the report directory ("" if it did not fly)
  std::string note;  // why there is no trace
};

// Flies every law of `file` from the nominal start, writes data/<id>_nominal_<k>.dat (t, φ, the
// predicted φ) and appends to `script` the figure plots/<id>_nominal.svg of every law's φ(t)
// (solid) and its prediction (dashed).
std::vector<NominalFlight> fly_nominal(const CampaignFile& file, const std::string& id, const std::filesystem::path& dir,
                                     std::string& script);

// The side-by-side table: per law, its kind and prediction, the nominal start's settling time
// flown and predicted, the dispersed runs' settling p50 flown and predicted, max |φ − φ_predicted|,
// peak torque p50 and p99, and the sign switches of the baselines.
std::string comparison_html(const CampaignFile& file, const std::vector<LawSummary>& summaries,
                            const std::vector<NominalFlight>& nominal, const std::string& id);

}  // namespace etalon::report
