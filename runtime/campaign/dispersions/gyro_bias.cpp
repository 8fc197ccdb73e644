// "gyro_bias": the gyro's constant bias per run (GyroBiasDispersion, dispersions.hpp),
// {"magnitude": [lo, hi]} rad/s, direction uniform, added to the scenario's "gyro" bias when the run
// is flown (campaign_gyro, run_outcome.hpp). Stream "gyro.bias". The sampled controller only: the
// continuous law measures the exact rate.
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"

#include <stdexcept>

namespace etalon {
namespace {

class GyroBias final : public Dispersion {
 public:
  void parse(const FileError& err, const nlohmann::json& v, const nlohmann::json&, Dispersions& out) const override {
    out.gyro_bias = GyroBiasDispersion{read_magnitude(err, "dispersions.gyro_bias", v, envelope::max_gyro_error, "rad/s")};
  }
  bool configured(const Dispersions& d) const override { return d.gyro_bias.has_value(); }
  std::vector<std::string> streams(const Dispersions& d) const override {
    return configured(d) ? std::vector<std::string>{"gyro.bias"} : std::vector<std::string>{};
  }
  void require_valid(const Campaign& c) const override {
    if (!c.dispersions.gyro_bias) return;
    if (c.laws.front().rate_hz == 0)
      throw std::invalid_argument("a gyro model needs the sampled controller (rate_hz > 0); the continuous law measures the exact rate");
    require_interval(c.dispersions.gyro_bias->magnitude, "gyro_bias magnitude", 0);
  }
  void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun&, RunDraw& out) const override {
    const auto& g = d.gyro_bias;
    if (!g) return;
    RandomStream s(seed, "gyro.bias", run);
    const double m = s.uniform(g->magnitude.lo, g->magnitude.hi);
    out.gyro_bias = m * s.unit_vector();
  }
  // Nothing of the RunSpec: the run's gyro is made from the draw when it is flown (campaign_gyro).
  std::string describe(const Dispersions& d) const override { return d.gyro_bias ? "gyro bias" : ""; }
  std::vector<std::string> columns(const Dispersions&) const override { return {"gyro_bias1", "gyro_bias2", "gyro_bias3"}; }
  void cells(const Dispersions&, const RunDraw& draw, const RunSpec*, std::vector<std::string>& row) const override {
    for (int i = 0; i < 3; ++i) row.push_back(csv_number(draw.gyro_bias[i]));
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_DISPERSION(etalon::GyroBias, gyro_bias, 60)
