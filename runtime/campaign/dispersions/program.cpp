// "program": named parameters of the scenario's program, {"NAME": [a, b], ...} each uniform
// (ProgramDispersion, dispersions.hpp): coning theta1.rate, theta1.amplitude, theta1.frequency,
// theta2.…; orbital eccentricity; euler_rotation final_attitude.angle_deg and T. Stream
// "program.NAME". The campaign's environment model (campaign.hpp) builds the run's program and
// torque from the drawn values and the drawn body; the dry run reads them back from what it built.
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"

#include <cmath>
#include <stdexcept>

namespace etalon {
namespace {

using nlohmann::json;

// The program parameters a program object (or the legacy "coning" key) can have dispersed.
std::vector<std::string> program_parameters(const json& j) {
  std::string type;
  if (j.contains("program") && j.at("program").is_object() && j.at("program").contains("type") &&
      j.at("program").at("type").is_string())
    type = j.at("program").at("type").get<std::string>();
  else if (j.contains("program") && j.at("program") == "coning")
    type = "coning";
  if (type == "coning") {
    std::vector<std::string> out;
    for (const char* a : {"theta1", "theta2"})
      for (const char* p : {"rate", "amplitude", "frequency"}) out.push_back(std::string(a) + "." + p);
    return out;
  }
  if (type == "orbital") return {"eccentricity"};
  if (type == "euler_rotation") return {"final_attitude.angle_deg", "T"};
  return {};
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "none" : out;
}

class ProgramParameters final : public Dispersion {
 public:
  int column_rank() const override { return 70; }  // after the gyro bias's, the last before "refusal"
  int apply_rank() const override { return 2; }    // on the drawn body, before the start taken on it

  void parse(const FileError& err, const json& p, const json& file, Dispersions& out) const override {
    namespace e = envelope;
    if (!p.is_object()) err.bad_value("dispersions.program", p, "an object {parameter: [lo, hi], ...}");
    const std::vector<std::string> known = program_parameters(file);
    for (const auto& [name, range] : p.items()) {
      const std::string key = "dispersions.program." + name;
      bool ok = false;
      for (const auto& k : known) ok = ok || k == name;
      if (!ok) err.fail("unknown key \"" + terminal_text(key) + "\" (this program's parameters: " + joined(known) + ")");
      double lo = -e::max_rate, hi = e::max_rate;
      const char* unit = "rad/s";
      if (name == "eccentricity") lo = 0, hi = 0.99, unit = "";
      if (name == "final_attitude.angle_deg") lo = -360, hi = 360, unit = "deg";
      if (name == "T") lo = e::min_program_time_s, hi = e::max_duration_s, unit = "s";
      if (name.find("amplitude") != std::string::npos) lo = -e::max_coning_amplitude, hi = e::max_coning_amplitude, unit = "rad";
      out.program.push_back({name, read_interval(err, key, range, lo, hi, unit)});
    }
  }
  bool configured(const Dispersions& d) const override { return !d.program.empty(); }
  std::vector<std::string> streams(const Dispersions& d) const override {
    std::vector<std::string> out;
    for (const ProgramDispersion& p : d.program) out.push_back("program." + p.name);
    return out;
  }
  void require_valid(const Campaign& c) const override {
    if (!c.environment && !c.dispersions.program.empty())
      throw std::invalid_argument("program dispersions need an environment model (the program built from the drawn parameters), got none");
    for (const ProgramDispersion& p : c.dispersions.program) require_interval(p.range, "program " + p.name);
  }
  void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun&, RunDraw& out) const override {
    for (const ProgramDispersion& p : d.program)
      out.program.emplace_back(p.name, RandomStream(seed, "program." + p.name, run).uniform(p.range.lo, p.range.hi));
  }
  // The environment (program and torque) from the drawn parameters and body; without a model,
  // each law's own program and torque.
  void apply(const Campaign& c, std::size_t, const RunDraw& draw, RunSpec& run) const override {
    if (!c.environment) return;
    Environment env = c.environment(draw.program, InertiaTensor(draw.inertia));
    run.program = std::move(env.program);
    run.torque = std::move(env.torque);
  }
  std::string describe(const Dispersions& d) const override {
    std::string out;
    for (const auto& p : d.program) out += (out.empty() ? "" : ", ") + std::string("program.") + p.name;
    return out;
  }
  std::vector<std::string> columns(const Dispersions& d) const override {
    std::vector<std::string> out;
    for (const auto& p : d.program) out.push_back("program." + p.name);
    return out;
  }
  void cells(const Dispersions& d, const RunDraw& draw, const RunSpec*, std::vector<std::string>& row) const override {
    for (std::size_t i = 0; i < d.program.size(); ++i)
      row.push_back(csv_number(i < draw.program.size() ? draw.program[i].second : NAN));
  }
  // What the program model built from the draws, read back.
  void check_reached(const Campaign& c, std::size_t, const RunDraw& x, const RunSpec&,
                     const ReachedCheck& check) const override {
    if (x.program.empty()) return;
    const Environment env = c.environment(x.program, InertiaTensor(x.inertia));
    for (std::size_t i = 0; i < x.program.size(); ++i)
      check("program." + x.program[i].first, x.program[i].second, env.parameters.at(i).second);
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_DISPERSION(etalon::ProgramParameters, program, 50)
