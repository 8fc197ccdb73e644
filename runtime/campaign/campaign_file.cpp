#include "etalon/runtime/campaign/campaign_file.hpp"

#include "etalon/runtime/campaign/dispersion.hpp"

#include "etalon/runtime/scenario/design_scenario.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/scenario/input_files.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"
#include "etalon/runtime/scenario/scenario_fields.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/euler_rotation_program.hpp"
#include "etalon/runtime/flight/orbital_frame_program.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace etalon {

namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;
namespace ce = campaign_envelope;

// The campaign's own top-level keys; everything else is the scenario's.
const std::set<std::string> campaign_keys{"laws", "dispersions", "criteria", "runs", "seed",
                                          "confidence", "integration_tolerance"};

// The "dispersions" object: each key a registered dispersion's (dispersion.hpp), read by it.
Dispersions read_dispersions(const FileError& err, const json& v, const json& file) {
  if (!v.is_object()) err.bad_value("dispersions", v, "an object");
  for (const auto& item : v.items())
    if (!find_dispersion(item.key()))
      err.fail("unknown key \"" + terminal_text("dispersions." + item.key()) + "\" (known: " + dispersion_names() + ")");
  Dispersions d;
  for (const Dispersion* x : registered_dispersions())
    if (v.contains(x->key())) x->parse(err, v.at(x->key()), file, d);
  return d;
}

ConvergenceCriteria read_criteria(const FileError& err, const json& v) {
  err.object("criteria", v, {"final_error_deg", "final_rate_rad_s", "settle_deg"}, {});
  ConvergenceCriteria c;
  if (v.contains("final_error_deg")) c.final_error_deg = err.number_in("criteria.final_error_deg", v.at("final_error_deg"), 0, 180, "deg", true);
  if (v.contains("final_rate_rad_s")) c.final_rate_error = err.number_in("criteria.final_rate_rad_s", v.at("final_rate_rad_s"), 0, envelope::max_rate, "rad/s", true);
  if (v.contains("settle_deg")) c.settle_deg = err.number_in("criteria.settle_deg", v.at("settle_deg"), 0, 180, "deg", true);
  return c;
}

std::array<double, 6> packed_inertia(const Eigen::Matrix3d& J) {
  return {J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)};
}

// The program (and its torque) of a run: the scenario's program object with the drawn parameters
// written into it and read by the scenario reader, so a drawn value meets the same refusals as a
// file's. Without program parameters and without a body-dependent torque, the nominal one.
class ProgramModel {
 public:
  ProgramModel(std::string path, json base, const ScenarioCase& nominal)
      : path_(std::move(path)), base_(std::move(base)), nominal_{nominal.program, nominal.torque, {}},
        body_dependent_(nominal.spec.gravity_gradient) {}

  Environment operator()(const std::vector<std::pair<std::string, double>>& parameters, const InertiaTensor& inertia) const {
    if (parameters.empty() && !body_dependent_) return nominal_;
    json j = base_;
    const auto J = packed_inertia(inertia.matrix());
    j["inertia"] = json::array({J[0], J[1], J[2], J[3], J[4], J[5]});
    for (const auto& [name, value] : parameters) write(j, name, value);
    ScenarioSpec s;
    read_scenario_json(path_, j, s);
    const DesignScenario d = build_scenario(s);
    Environment env{d.program, d.disturbance, read_back(*d.program, parameters)};
    if (!env.torque)
      env.torque = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
    return env;
  }

 private:
  static void write(json& j, const std::string& name, double value) {
    if (name.rfind("theta", 0) == 0) {
      const int angle = name[5] == '1' ? 0 : 1;
      const std::string field = name.substr(7);
      const int index = field == "rate" ? 0 : field == "amplitude" ? 1 : 2;
      if (j.at("program").is_object()) j["program"][angle == 0 ? "theta1" : "theta2"][static_cast<std::size_t>(index)] = value;
      else j["coning"][static_cast<std::size_t>(3 * angle + index)] = value;
    } else if (name == "eccentricity") {
      j["program"]["eccentricity"] = value;
    } else if (name == "T") {
      j["program"]["T"] = value;
    } else if (name == "final_attitude.angle_deg") {
      const json& q = j["program"]["final_attitude"];
      const Eigen::Vector3d v(q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
      const Eigen::Vector3d axis = v.norm() > 0 ? v.normalized() : Eigen::Vector3d::UnitZ();
      const double h = value * kPi / 360;
      j["program"]["final_attitude"] = json::array({std::cos(h), std::sin(h) * axis[0], std::sin(h) * axis[1], std::sin(h) * axis[2]});
    }
  }

  // What the built program holds, for the dry run's check that a draw reached the run.
  static std::vector<std::pair<std::string, double>> read_back(const ProgramMotion& program,
                                                                const std::vector<std::pair<std::string, double>>& parameters) {
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [name, drawn] : parameters) {
      double held = NAN;
      if (const auto* c = dynamic_cast<const ConingProgram*>(&program); c && name.rfind("theta", 0) == 0) {
        const ConingAngle& a = name[5] == '1' ? c->theta1() : c->theta2();
        const std::string field = name.substr(7);
        held = field == "rate" ? a.rate : field == "amplitude" ? a.amplitude : a.frequency;
      } else if (const auto* o = dynamic_cast<const OrbitalFrameProgram*>(&program); o && name == "eccentricity") {
        held = o->orbit().eccentricity();
      } else if (const auto* r = dynamic_cast<const EulerRotationProgram*>(&program)) {
        if (name == "T") held = r->duration();
        if (name == "final_attitude.angle_deg") {
          const Eigen::Quaterniond& f = r->final_attitude();
          held = 2 * std::atan2(f.vec().norm(), f.w()) * 180 / kPi * (drawn < 0 ? -1 : 1);
        }
      }
      out.emplace_back(name, held);
    }
    return out;
  }

  std::string path_;
  json base_;
  Environment nominal_;
  bool body_dependent_;
};

}  // namespace

CampaignFile load_campaign(const std::string& path) {
  const FileError err(path);
  const json file = read_json_file("campaign file", path);
  if (!file.is_object()) err.fail("must hold a JSON object, got " + echo_json(file));
  if (!file.contains("laws")) err.fail("key \"laws\" is missing (a campaign file lists the laws it compares)");
  if (!file.contains("dispersions")) err.fail("key \"dispersions\" is missing (an object; {} for none)");
  json scenario = file;
  for (const auto& k : campaign_keys) scenario.erase(k);

  CampaignFile out;
  out.path = path;
  out.inputs.push_back(path);
  Campaign& c = out.campaign;
  c.dispersions = read_dispersions(err, file.at("dispersions"), file);
  if (file.contains("criteria")) c.criteria = read_criteria(err, file.at("criteria"));
  if (file.contains("runs")) {
    const double r = err.number_in("runs", file.at("runs"), 1, static_cast<double>(ce::max_runs), "");
    if (r != std::floor(r)) err.bad_value("runs", file.at("runs"), "a whole number of runs");
    out.runs = static_cast<std::uint64_t>(r);
  }
  if (file.contains("seed")) {
    const double s = err.number_in("seed", file.at("seed"), 0, ce::max_seed, "");
    if (s != std::floor(s)) err.bad_value("seed", file.at("seed"), "a whole number");
    c.seed = static_cast<std::uint64_t>(s);
  }
  if (file.contains("confidence")) out.confidence = err.number_in("confidence", file.at("confidence"), 0, 0.999999, "", true);
  IntegrationTolerances tolerances{1e-10, 1e-10};  // a campaign's runs: figures, not the exactness claim
  if (file.contains("integration_tolerance")) {
    const double t = err.number_in("integration_tolerance", file.at("integration_tolerance"), 1e-14, 1e-3, "");
    tolerances = {t, t};
  }

  const json& laws = file.at("laws");
  if (!laws.is_array() || laws.empty()) err.bad_value("laws", laws, "a non-empty array of laws (an id, equation numbers, or {\"law\": ..., \"gains\": {...}})");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < laws.size(); ++i) {
    const std::string key = "laws[" + std::to_string(i) + "]";
    const json& entry = laws[i];
    json one = scenario;
    if (entry.is_string()) {
      one["law"] = entry;
    } else if (entry.is_object()) {
      err.object(key, entry, {"law", "gains"}, {"law"});
      one["law"] = entry.at("law");
      if (entry.contains("gains")) one["gains"] = entry.at("gains");
    } else {
      err.bad_value(key, entry, "a law (an id or equation numbers) or {\"law\": ..., \"gains\": {...}}");
    }
    ScenarioCase sc = [&] {
      try {
        return load_case_json(path, one);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(e.what()) + " (for " + key + ")");
      }
    }();
    if (!seen.insert(sc.law_name()).second) err.bad_value(key, entry, "a law not listed before (each law once)");
    if (!sc.spec.stream_csv.empty()) out.inputs.push_back(sc.spec.stream_csv);
    sc.tolerances = tolerances;
    c.laws.push_back(sc);   // the scenario's run for this law (a RunSpec), nothing copied field by field
    out.cases.push_back(std::move(sc));
  }
  const ScenarioCase& first = out.cases.front();
  if (!c.dispersions.program.empty() && first.spec.stream_csv.size())
    err.fail("key \"dispersions.program\": a tracking program has no parameters to disperse");
  if (first.rate_hz == 0 && c.dispersions.gyro_bias)
    err.fail("key \"dispersions.gyro_bias\" is for the sampled controller (\"controller\": {\"rate_hz\": N}); the continuous law measures the exact rate");
  if (c.dispersions.gains && (c.dispersions.gains->p0 || c.dispersions.gains->q0)) {
    bool scalar = false;
    for (const RunSpec& l : c.laws) scalar = scalar || (!l.baseline && l.setup.law.gain_structure() == GainStructure::scalar);
    if (!scalar) err.fail("key \"dispersions.gains\": p0, q0 disperse scalar gains, and no law of \"laws\" takes them");
  }
  c.environment = ProgramModel(path, scenario, first);
  err.checked("dispersions", [&] { require_valid_campaign(c); return 0; });
  require_campaign_budget(out, out.runs, "key \"runs\"");
  return out;
}

double estimated_core_seconds(const CampaignFile& f, std::uint64_t runs) {
  double per_run = 0;  // every law flies every run
  for (const ScenarioCase& c : f.cases)
    per_run += c.rate_hz > 0 ? c.work.controller_steps * ce::control_step_s : c.work.integrator_steps * ce::integrator_step_s;
  return static_cast<double>(runs) * per_run;
}

void require_campaign_budget(const CampaignFile& f, std::uint64_t runs, const std::string& runs_key) {
  const double cost = estimated_core_seconds(f, runs);
  if (cost <= ce::max_core_seconds) return;
  const ScenarioCase& c = f.cases.front();
  const std::string work = c.rate_hz > 0 ? format_number(c.work.controller_steps) + " controller steps a run (\"controller.rate_hz\" " +
                                               format_number(c.rate_hz) + " Hz for \"duration\" " + format_number(c.duration) + " s)"
                                         : format_number(c.work.integrator_steps) + " estimated integrator steps a run (\"duration\" " +
                                               format_number(c.duration) + " s)";
  throw std::invalid_argument("campaign file '" + terminal_text(f.path, kEchoPathChars) + "': " + runs_key + " " +
                              std::to_string(runs) + " x " + std::to_string(f.cases.size()) + " laws (\"laws\") x " + work +
                              " is an estimated " + format_number(cost) + " core-seconds, beyond the campaign budget of " +
                              format_number(ce::max_core_seconds) +
                              " (docs/campaign.md, \"Work budget\"): fewer runs, a lower rate or a shorter duration");
}

std::string describe(const CampaignFile& f) {
  const Campaign& c = f.campaign;
  std::string laws;
  for (const RunSpec& l : c.laws) laws += (laws.empty() ? "" : ", ") + (l.baseline ? l.law_name() : l.law_equations());
  std::string d;
  for (const Dispersion* x : registered_dispersions())
    if (const std::string part = x->describe(c.dispersions); !part.empty()) d += (d.empty() ? "" : ", ") + part;
  const RunSpec& run = c.laws.front();
  return "laws " + laws + "; " + (run.rate_hz > 0 ? "OnboardController at " + format_number(run.rate_hz) + " Hz" +
                                           (run.setup.torque_form == SampledTorque::mid_interval ? " (mid-interval torque)" : "")
                                     : std::string("continuous law")) +
         ", " + format_number(run.duration) + " s; dispersed: " + (d.empty() ? "nothing" : d);
}

}  // namespace etalon
