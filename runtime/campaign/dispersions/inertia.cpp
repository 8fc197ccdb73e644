// "inertia": the body (InertiaDispersion, dispersions.hpp): principal moments I_i (1 + δ_i), δ_i
// uniform in "relative" or normal with "sigma", whole triples redrawn until the moments are a
// physical body; principal axes kept or uniform on SO(3) ("axes"). Stream "inertia". Applied first:
// the program's torque (gravity gradient) is built on the drawn body. The plant flies the drawn
// tensor; the law too, unless the scenario gives it its own model of J ("model": an inertia-model
// error campaign).
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace etalon {
namespace {

bool physical(const Eigen::Vector3d& I) {
  return I.minCoeff() > 0 && I[0] <= I[1] + I[2] && I[1] <= I[0] + I[2] && I[2] <= I[0] + I[1];
}

Eigen::Matrix3d dispersed_inertia(RandomStream& stream, const InertiaDispersion& d, const InertiaTensor& nominal,
                                  std::uint64_t run) {
  const Eigen::Vector3d I0 = nominal.principal_moments();
  // The nominal principal axes, the eigenvectors in the order of principal_moments() (ascending).
  const Eigen::Matrix3d nominal_axes =
      d.rotate_axes ? Eigen::Matrix3d::Identity()
                    : Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(nominal.matrix()).eigenvectors();
  for (int attempt = 0; attempt < InertiaDispersion::max_draws; ++attempt) {
    Eigen::Vector3d I;
    for (int i = 0; i < 3; ++i)
      I[i] = I0[i] * (1 + (d.distribution == InertiaDispersion::Distribution::uniform
                               ? stream.uniform(d.relative.lo, d.relative.hi)
                               : d.sigma * stream.normal()));
    if (!physical(I)) continue;
    const Eigen::Matrix3d axes = d.rotate_axes ? stream.rotation().toRotationMatrix() : nominal_axes;
    const Eigen::Matrix3d J = axes * I.asDiagonal() * axes.transpose();
    return 0.5 * (J + J.transpose());  // symmetric to the last bit
  }
  throw std::invalid_argument("run " + std::to_string(run) + ": the inertia dispersion drew no physical body (positive moments within the triangle inequalities) in " +
                              std::to_string(InertiaDispersion::max_draws) + " attempts");
}

class BodyInertiaDispersion final : public Dispersion {
 public:
  int apply_rank() const override { return 1; }  // before the program and its torque, built on the body

  void parse(const FileError& err, const nlohmann::json& i, const nlohmann::json&, Dispersions& out) const override {
    namespace ce = campaign_envelope;
    err.object("dispersions.inertia", i, {"distribution", "relative", "sigma", "axes"}, {"distribution"});
    InertiaDispersion id;
    const std::string dist = err.text("dispersions.inertia.distribution", i.at("distribution"));
    if (dist == "uniform") {
      if (!i.contains("relative")) err.fail("key \"dispersions.inertia.relative\" is missing (the uniform distribution's [lo, hi])");
      if (i.contains("sigma")) err.fail("key \"dispersions.inertia.sigma\" belongs to the normal distribution");
      id.distribution = InertiaDispersion::Distribution::uniform;
      id.relative = read_interval(err, "dispersions.inertia.relative", i.at("relative"), -ce::max_relative, ce::max_relative, "");
    } else if (dist == "normal") {
      if (!i.contains("sigma")) err.fail("key \"dispersions.inertia.sigma\" is missing (the normal distribution's relative sigma)");
      if (i.contains("relative")) err.fail("key \"dispersions.inertia.relative\" belongs to the uniform distribution");
      id.distribution = InertiaDispersion::Distribution::normal;
      id.sigma = err.number_in("dispersions.inertia.sigma", i.at("sigma"), 0, 0.5, "");
    } else {
      err.bad_value("dispersions.inertia.distribution", i.at("distribution"), "\"uniform\" or \"normal\"");
    }
    if (i.contains("axes")) {
      const nlohmann::json& a = i.at("axes");
      if (a != "nominal" && a != "so3") err.bad_value("dispersions.inertia.axes", a, "\"nominal\" or \"so3\"");
      id.rotate_axes = a == "so3";
    }
    out.inertia = id;
  }
  bool configured(const Dispersions& d) const override { return d.inertia.has_value(); }
  std::vector<std::string> streams(const Dispersions& d) const override {
    return configured(d) ? std::vector<std::string>{"inertia"} : std::vector<std::string>{};
  }
  void require_valid(const Campaign& c) const override {
    const auto& i = c.dispersions.inertia;
    if (!i) return;
    if (i->distribution == InertiaDispersion::Distribution::uniform)
      require_interval(i->relative, "inertia relative", -1);
    else if (!(std::isfinite(i->sigma) && i->sigma >= 0))
      throw std::invalid_argument("inertia sigma must be finite and >= 0, got " + format_number(i->sigma));
  }
  void draw(std::uint64_t seed, std::uint64_t run, const Dispersions& d, const NominalRun& nominal,
            RunDraw& out) const override {
    if (!d.inertia) return;
    RandomStream s(seed, "inertia", run);
    out.inertia = dispersed_inertia(s, *d.inertia, nominal.inertia, run);
  }
  void apply(const Campaign&, std::size_t, const RunDraw& draw, RunSpec& run) const override {
    const InertiaTensor inertia(draw.inertia);
    if (run.setup.plant.inertia) run.setup.plant.inertia = inertia;  // the law keeps its own model of J
    else run.setup.inertia = inertia;
  }
  std::string describe(const Dispersions& d) const override {
    if (!d.inertia) return {};
    return std::string("inertia") + (d.inertia->rotate_axes ? " (axes SO(3))" : "");
  }
  std::vector<std::string> columns(const Dispersions&) const override {
    return {"J11", "J22", "J33", "J12", "J13", "J23"};
  }
  void cells(const Dispersions&, const RunDraw& draw, const RunSpec*, std::vector<std::string>& row) const override {
    const Eigen::Matrix3d& J = draw.inertia;
    for (double x : {J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)}) row.push_back(csv_number(x));
  }
  // The drawn body is the plant's; a campaign with "model" gives the law its own tensor, kept.
  void check_reached(const Campaign& c, std::size_t law, const RunDraw& draw, const RunSpec& built,
                     const ReachedCheck& check) const override {
    if (c.dispersions.inertia)
      check("inertia", 0, (built.setup.plant_inertia().matrix() - draw.inertia).norm() / draw.inertia.norm());
    if (const RunSpec& nominal = c.laws[law]; nominal.setup.plant.inertia)
      check("model.inertia", 0,
            (built.setup.inertia.matrix() - nominal.setup.inertia.matrix()).norm() / nominal.setup.inertia.matrix().norm());
  }
};

}  // namespace
}  // namespace etalon

ETALON_REGISTER_DISPERSION(etalon::BodyInertiaDispersion, inertia, 30)
