// "rate": the initial rate error Δω_X(0) = ω_X(0) − ν̄*∘ω_Z°(0)∘ν* in body axes (RateDispersion,
// dispersions.hpp), {"magnitude": [a, b]} rad/s, direction uniform. Stream "rate". The attitude
// dispersion's apply puts it into the start (it is taken in the frame of ν*(0)).
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"

namespace etalon {
namespace {

class RateErrorDispersion final : public Dispersion {
 public:
  void parse(const FileError& err, const nlohmann::json& v, const nlohmann::json&, Dispersions& out) const override {
    out.rate = RateDispersion{read_magnitude(err, "dispersions.rate", v, envelope::max_rate, "rad/s")};
  }
  bool configured(const Dispersions& d) const override { return d.rate.has_value(); }
  std::vector<std::string> streams(const Dispersions& d) const override {
    return configured(d) ? std::vector<std::string>{"rate"} : std::vector<std::string>{};
  }
  void require_valid(const Campaign& c) const override {
    if (c.dispersions.rate) require_interval(c.dispersions.rate->magnitude, "rate magnitude", 0);
  }
  void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun&, RunDraw& out) const override {
    const auto& r = d.rate;
    if (!r) return;
    RandomStream s(seed, "rate", run);
    const double m = s.uniform(r->magnitude.lo, r->magnitude.hi);
    out.rate_error = m * s.unit_vector();
  }
  std::string describe(const Dispersions& d) const override {
    const auto& r = d.rate;
    if (!r) return {};
    return "rate " + format_number(r->magnitude.lo) + "-" + format_number(r->magnitude.hi) + " rad/s";
  }
  std::vector<std::string> columns(const Dispersions&) const override { return {"rate_error1", "rate_error2", "rate_error3"}; }
  void cells(const Dispersions&, const RunDraw& draw, const RunSpec*, std::vector<std::string>& row) const override {
    for (int i = 0; i < 3; ++i) row.push_back(csv_number(draw.rate_error[i]));
  }
  void check_reached(const Campaign& c, std::size_t, const RunDraw& draw, const RunSpec& built,
                     const ReachedCheck& check) const override {
    if (!c.dispersions.rate) return;
    const ProgramSample p0 = built.program->at(0.0);
    const Eigen::Quaterniond nu = p0.lambda.conjugate() * built.initial.lambda;
    check("rate", 0, (built.initial.omega_x - rotate_by_conjugate(nu, p0.omega_z) - draw.rate_error).norm());
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_DISPERSION(etalon::RateErrorDispersion, rate, 20)
