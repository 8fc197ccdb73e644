// "attitude": the initial attitude error ν*(0) = λ̄°(0)∘λ(0) (AttitudeDispersion, dispersions.hpp):
// "so3" uniform on SO(3), or {"angle_deg": [a, b]}, φ uniform in [a, b] about a uniform axis.
// Stream "attitude". It gives the run its start, λ(0) = λ°(0)∘ν*(0) and, in that frame,
// ω_X(0) = ν̄*∘ω_Z°(0)∘ν* + Δω_X(0) (the rate dispersion's draw), on the program the run flies.
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>

namespace etalon {
namespace {

constexpr double kPi = 3.14159265358979323846;

class AttitudeErrorDispersion final : public Dispersion {
 public:
  int apply_rank() const override { return 3; }  // on the program the run flies

  void parse(const FileError& err, const nlohmann::json& a, const nlohmann::json&, Dispersions& out) const override {
    if (a == "so3") {
      out.attitude = AttitudeDispersion{AttitudeDispersion::Kind::so3, {}};
    } else if (a.is_object()) {
      err.object("dispersions.attitude", a, {"angle_deg"}, {"angle_deg"});
      out.attitude = AttitudeDispersion{AttitudeDispersion::Kind::angle,
                                        read_interval(err, "dispersions.attitude.angle_deg", a.at("angle_deg"), 0, 180, "deg")};
    } else {
      err.bad_value("dispersions.attitude", a, "\"so3\" or {\"angle_deg\": [lo, hi]}");
    }
  }
  bool configured(const Dispersions& d) const override { return d.attitude.has_value(); }
  std::vector<std::string> streams(const Dispersions& d) const override {
    return configured(d) ? std::vector<std::string>{"attitude"} : std::vector<std::string>{};
  }
  void require_valid(const Campaign& c) const override {
    const auto& a = c.dispersions.attitude;
    if (a && a->kind == AttitudeDispersion::Kind::angle) require_interval(a->angle_deg, "attitude angle_deg", 0);
  }
  void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun&, RunDraw& out) const override {
    const auto& a = d.attitude;
    if (!a) return;
    RandomStream s(seed, "attitude", run);
    if (a->kind == AttitudeDispersion::Kind::so3) {
      out.attitude_error = s.rotation();
    } else {
      const double phi = s.uniform(a->angle_deg.lo, a->angle_deg.hi) * kPi / 180;
      const Eigen::Vector3d e = s.unit_vector();
      out.attitude_error = make_quaternion(std::cos(phi / 2), std::sin(phi / 2) * e);
    }
  }
  void apply(const Campaign&, std::size_t, const RunDraw& draw, RunSpec& run) const override {
    const ProgramSample p0 = run.program->at(0.0);
    const Eigen::Quaterniond nu = draw.attitude_error.normalized();
    run.initial = BodyState{(p0.lambda * nu).normalized(), rotate_by_conjugate(nu, p0.omega_z) + draw.rate_error};
  }
  std::string describe(const Dispersions& d) const override {
    const auto& a = d.attitude;
    if (!a) return {};
    return a->kind == AttitudeDispersion::Kind::so3
               ? "attitude SO(3)-uniform"
               : "attitude " + format_number(a->angle_deg.lo) + "-" + format_number(a->angle_deg.hi) + " deg";
  }
  std::vector<std::string> columns(const Dispersions&) const override { return {"phi0_deg", "nu0", "nu1", "nu2", "nu3"}; }
  void cells(const Dispersions&, const RunDraw& draw, const RunSpec*, std::vector<std::string>& row) const override {
    const Eigen::Quaterniond& nu = draw.attitude_error;
    row.push_back(csv_number(error_angle(nu, Eigen::Quaterniond::Identity()) * 180 / 3.14159265358979323846));
    for (double x : {nu.w(), nu.x(), nu.y(), nu.z()}) row.push_back(csv_number(x));
  }
  void check_reached(const Campaign& c, std::size_t, const RunDraw& draw, const RunSpec& built,
                     const ReachedCheck& check) const override {
    if (!c.dispersions.attitude) return;
    const Eigen::Quaterniond nu = built.program->at(0.0).lambda.conjugate() * built.initial.lambda;
    check("attitude", error_angle(draw.attitude_error, Eigen::Quaterniond::Identity()),
          error_angle(nu, Eigen::Quaterniond::Identity()));
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_DISPERSION(etalon::AttitudeErrorDispersion, attitude, 10)
