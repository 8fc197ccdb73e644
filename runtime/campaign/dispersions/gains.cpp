// "gains": a scalar-gain law's p0, q0 uniform in their intervals (streams "gains.p0", "gains.q0");
// every packed gain component of any structure times (1 + U(−relative, relative)) (stream
// "gains.relative", one factor per component) (GainDispersion, dispersions.hpp). The run's law is
// given run_gains (campaign.hpp): drawn gains that leave its reference form unstable refuse the run.
// Not for a classical baseline (specified by ζ, ω_n).
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace etalon {
namespace {

class LawGainDispersion final : public Dispersion {
 public:
  int apply_rank() const override { return 4; }

  void parse(const FileError& err, const nlohmann::json& g, const nlohmann::json&, Dispersions& out) const override {
    namespace e = envelope;
    namespace ce = campaign_envelope;
    err.object("dispersions.gains", g, {"p0", "q0", "relative"}, {});
    GainDispersion gd;
    if (g.contains("p0")) gd.p0 = read_interval(err, "dispersions.gains.p0", g.at("p0"), 0, e::max_gain, "1/s");
    if (g.contains("q0")) gd.q0 = read_interval(err, "dispersions.gains.q0", g.at("q0"), 0, e::max_gain, "1/s^2");
    if (gd.p0 && !(gd.p0->lo > 0)) err.bad_value("dispersions.gains.p0", g.at("p0"), "an interval of positive gains");
    if (gd.q0 && !(gd.q0->lo > 0)) err.bad_value("dispersions.gains.q0", g.at("q0"), "an interval of positive gains");
    if (g.contains("relative")) gd.relative = err.number_in("dispersions.gains.relative", g.at("relative"), 0, ce::max_relative, "");
    out.gains = gd;
  }
  bool configured(const Dispersions& d) const override { return d.gains.has_value(); }
  std::vector<std::string> streams(const Dispersions& d) const override {
    std::vector<std::string> out;
    if (!d.gains) return out;
    if (d.gains->p0) out.push_back("gains.p0");
    if (d.gains->q0) out.push_back("gains.q0");
    if (d.gains->relative > 0) out.push_back("gains.relative");
    return out;
  }
  void require_valid(const Campaign& c) const override {
    const auto& g = c.dispersions.gains;
    if (!g) return;
    for (const RunSpec& l : c.laws)
      if (l.baseline)
        throw std::invalid_argument("gain dispersions apply to the paper's laws; " + l.law_name() +
                                    " is specified by zeta, omega_n, not dispersed");
    if (g->p0) require_interval(*g->p0, "gains p0", 0);
    if (g->q0) require_interval(*g->q0, "gains q0", 0);
    if (!(std::isfinite(g->relative) && g->relative >= 0 && g->relative < 1))
      throw std::invalid_argument("gains relative must be in [0, 1), got " + format_number(g->relative));
  }
  void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun&, RunDraw& out) const override {
    const auto& g = d.gains;
    if (!g) return;
    if (g->p0) out.p0 = RandomStream(seed, "gains.p0", run).uniform(g->p0->lo, g->p0->hi);
    if (g->q0) out.q0 = RandomStream(seed, "gains.q0", run).uniform(g->q0->lo, g->q0->hi);
    if (g->relative > 0) {
      RandomStream s(seed, "gains.relative", run);
      for (double& f : out.gain_factors) f = 1 + s.uniform(-g->relative, g->relative);
    }
  }
  void apply(const Campaign&, std::size_t, const RunDraw& draw, RunSpec& run) const override {
    run.setup.gains = run_gains(run, draw);
  }
  std::string describe(const Dispersions& d) const override { return d.gains ? "gains" : ""; }
  std::vector<std::string> columns(const Dispersions&) const override { return {"gains"}; }
  // The gains the built run's law flies, packed (empty: refused).
  void cells(const Dispersions&, const RunDraw&, const RunSpec* built, std::vector<std::string>& row) const override {
    std::string gains;
    if (built)
      for (int i = 0; i < built->setup.gains.size(); ++i) gains += (i ? " " : "") + format_number(built->setup.gains.packed()[i]);
    row.push_back(csv_quoted(gains));
  }
  // Each packed component of the nominal gains (p0, q0 replaced by their draws) times its factor,
  // against what the law was given.
  void check_reached(const Campaign& c, std::size_t law, const RunDraw& x, const RunSpec& built,
                     const ReachedCheck& check) const override {
    if (!c.dispersions.gains) return;
    const LawGains& nominal = c.laws[law].setup.gains;
    const bool scalar = nominal.structure() == GainStructure::scalar;
    double diff = 0;
    for (int i = 0; i < nominal.size(); ++i) {
      double base = nominal.packed()[i];
      if (scalar && i == 0 && x.p0) base = *x.p0;
      if (scalar && i == 1 && x.q0) base = *x.q0;
      const double expected = base * x.gain_factors[static_cast<std::size_t>(i)];
      diff = std::max(diff, std::abs(expected - built.setup.gains.packed()[i]) / std::max(1.0, std::abs(expected)));
    }
    check("gains", 0, diff);
    if (scalar) {
      if (x.p0) check("gains.p0", *x.p0 * x.gain_factors[0], built.setup.gains.scalar().p0());
      if (x.q0) check("gains.q0", *x.q0 * x.gain_factors[1], built.setup.gains.scalar().q0());
    }
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_DISPERSION(etalon::LawGainDispersion, gains, 40)
