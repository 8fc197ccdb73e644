// "mu_tolerance": the run's exactness tolerance μ times a factor uniform in "scale" (stream
// "mu_tolerance.scale"). A dispersion of the tests only, in one file as a new one would be:
// test_runtime_dispersion_registry compiles it beside its checks, one_file_dispersion copies it
// alone into runtime/campaign/dispersions/ of a scratch tree.
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace etalon {
namespace {

struct MuToleranceScale {
  Interval scale;
};

class MuToleranceDispersion final : public Dispersion {
 public:
  void parse(const FileError& err, const nlohmann::json& v, const nlohmann::json&, Dispersions& out) const override {
    err.object("dispersions.mu_tolerance", v, {"scale"}, {"scale"});
    out.more[key()] = MuToleranceScale{read_interval(err, "dispersions.mu_tolerance.scale", v.at("scale"), 0.5, 4, "")};
  }
  std::vector<std::string> streams(const Dispersions& d) const override {
    return configured(d) ? std::vector<std::string>{"mu_tolerance.scale"} : std::vector<std::string>{};
  }
  void require_valid(const Campaign& c) const override {
    if (const auto* m = dispersion_config<MuToleranceScale>(c.dispersions, key())) require_interval(m->scale, "mu_tolerance scale", 0);
  }
  void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun&, RunDraw& out) const override {
    if (const auto* m = dispersion_config<MuToleranceScale>(d, key()))
      out.more[key()] = {RandomStream(seed, "mu_tolerance.scale", run).uniform(m->scale.lo, m->scale.hi)};
  }
  void apply(const Campaign&, std::size_t, const RunDraw& draw, RunSpec& run) const override {
    if (const auto& v = drawn_values(draw, key()); !v.empty()) run.mu_tolerance *= v[0];
  }
  std::string describe(const Dispersions& d) const override {
    const auto* m = dispersion_config<MuToleranceScale>(d, key());
    return m ? "mu_tolerance x" + format_number(m->scale.lo) + "-" + format_number(m->scale.hi) : "";
  }
  std::vector<std::string> columns(const Dispersions& d) const override {
    return configured(d) ? std::vector<std::string>{"mu_tolerance_scale"} : std::vector<std::string>{};
  }
  void cells(const Dispersions& d, const RunDraw& draw, const RunSpec*, std::vector<std::string>& row) const override {
    if (!configured(d)) return;
    const auto& v = drawn_values(draw, key());
    row.push_back(csv_number(v.empty() ? NAN : v[0]));
  }
  void check_reached(const Campaign& c, std::size_t law, const RunDraw& draw, const RunSpec& built,
                     const ReachedCheck& check) const override {
    if (const auto& v = drawn_values(draw, key()); !v.empty())
      check("mu_tolerance", c.laws[law].mu_tolerance * v[0], built.mu_tolerance);
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_DISPERSION(etalon::MuToleranceDispersion, mu_tolerance, 100)
