#include "app/verbs/design_command.hpp"

#include "app/verbs/design_report.hpp"
#include "app/verbs/quaternion_design.hpp"
#include "app/verbs/roots_command.hpp"

#include "etalon/runtime/scenario/case_scenario.hpp"
#include "etalon/runtime/scenario/design_scenario.hpp"
#include "etalon/runtime/campaign/controller_rate.hpp"
#include "etalon/runtime/design/modal_design.hpp"
#include "etalon/runtime/design/torque_bounded_gains.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/design/limit_design.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/flight/tracking_program.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace etalon::app {

namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct DesignOptions {
  double zeta = 1, wn = 0, settling = 0, band_percent = 2, overshoot_percent = 0;
  std::vector<double> zeta_range, wn_range;
  int zeta_points = 9;
  double max_rate = kInf, max_accel = kInf, max_torque = kInf;
  std::string scenario_file, law, program, json_path;
  double angle_deg = 0;
  std::vector<double> axis, rate_error, coning, inertia, disturbance;
  std::string z1, z2;   // quaternion roots (quaternion_design.hpp)
  double rate_for = 0;  // --controller-for-mu-error: the controller rate for this deviation
  std::vector<double> rate_range{1, 1e4};
  CLI::Option *o_rate_for = nullptr, *o_rate_range = nullptr;
  CLI::Option *o_z1 = nullptr, *o_z2 = nullptr, *o_json = nullptr;

  CLI::Option *o_zeta, *o_wn, *o_settling, *o_overshoot, *o_band, *o_zeta_range, *o_zeta_points,
      *o_max_rate, *o_max_accel, *o_max_torque, *o_law, *o_angle, *o_axis, *o_rate_error,
      *o_program, *o_coning, *o_inertia, *o_disturbance, *o_wn_range;

  bool has(const CLI::Option* o) const { return o->count() > 0; }
  bool has_limits() const { return has(o_max_rate) || has(o_max_accel) || has(o_max_torque); }
};

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

// No rate within --rate-range meets the tolerance (exit 4, as an unattainable specification).
struct UnattainableRate : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Eigen::Vector3d vector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

template <std::size_t N>
std::array<double, N> array_of(const std::vector<double>& v) {
  std::array<double, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = v[i];
  return a;
}

// The envelope (scenario_envelope.hpp) on a value given as an option.
void require_option_magnitude(const CLI::Option* opt, const std::vector<double>& v, double max, const char* unit) {
  double sq = 0;
  for (double x : v) sq += std::abs(x) <= max ? x * x : INFINITY;
  if (!(std::sqrt(sq) <= max))
    bad(opt->get_name() + " must have magnitude at most " + format_number(max) + " " + unit + ", got " +
        format_vector(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()))));
}

ScenarioSpec scenario_from(const DesignOptions& o) {
  namespace e = envelope;
  ScenarioSpec spec;
  if (!o.scenario_file.empty()) read_scenario_file(o.scenario_file, spec);
  const FileError err(o.scenario_file);
  // Where a value came from, for its refusal: the option, else the file's key.
  const auto source = [&](const CLI::Option* opt, const char* key) -> std::function<void(const std::string&)> {
    if (o.has(opt) || o.scenario_file.empty() || !spec.keys.count(key))
      return [name = o.has(opt) ? opt->get_name() : std::string(key)](const std::string& what) { bad(name + " " + what); };
    return [&err, k = std::string(key)](const std::string& what) { err.bad_key(k, what); };
  };
  if (o.has(o.o_law)) spec.law = Law::find(o.law), spec.baseline.reset();
  if (spec.baseline)  // its gains are its ζ, ω_n: nothing to design from the paper's transients
    err.bad_key("law", "is " + spec.law_name() + ", a classical baseline: design gives the paper's laws' gains");
  if (spec.law.gain_structure() != GainStructure::scalar)
    source(o.o_law, "law")(std::string("is ") + spec.law.id() + " " + spec.law.equations() + ", which takes " +
                           to_string(spec.law.gain_structure()) +
                           " gains: design gives scalar gains p0, q0 (quaternion gains: --z1, --z2)");
  if (o.has(o.o_angle)) {
    if (!(std::abs(o.angle_deg) <= e::max_angle_deg))
      bad("--angle must be in [-" + format_number(e::max_angle_deg) + ", " + format_number(e::max_angle_deg) +
          "] deg, got " + format_number(o.angle_deg));
    spec.angle_deg = o.angle_deg;
  }
  if (o.has(o.o_axis)) spec.axis = vector3(o.axis);
  if (spec.angle_deg != 0 && spec.axis.isZero(0))
    source(o.o_axis, "axis")("must be non-zero for the error angle " + format_number(spec.angle_deg) + " deg, got [0, 0, 0]");
  if (o.has(o.o_rate_error)) {
    require_option_magnitude(o.o_rate_error, o.rate_error, e::max_rate, "rad/s");
    spec.rate_error = vector3(o.rate_error);
  }
  if (o.has(o.o_coning)) {
    spec.coning_parameters = array_of<6>(o.coning);
    spec.coning = true;
    const nlohmann::json value = o.coning;
    const FileError option_err("--coning");
    try {
      for (int k = 0; k < 2; ++k)
        check_coning_angle(option_err, "--coning", value, o.coning[3 * k], o.coning[3 * k + 1], o.coning[3 * k + 2]);
    } catch (const std::invalid_argument& x) {
      const std::string what = x.what(), key = "key \"--coning\" ";
      bad("--coning " + what.substr(what.find(key) + key.size()));
    }
  }
  if (o.has(o.o_program)) {
    spec.coning = parse_program(o.program);
    if (!spec.coning && o.has(o.o_coning))
      bad("--coning sets a coning program's parameters, but --program is \"rest\"");
  }
  if (o.has(o.o_inertia)) {
    require_option_magnitude(o.o_inertia, o.inertia, e::max_moment, "kg m^2");
    spec.inertia = array_of<6>(o.inertia);
  }
  if (o.has(o.o_disturbance)) {
    require_option_magnitude(o.o_disturbance, o.disturbance, e::max_torque, "N m");
    spec.disturbance = vector3(o.disturbance);
  }
  {  // the inertia tensor alone, so that its refusal names its source
    const auto& J = spec.inertia;
    Eigen::Matrix3d m;
    m << J[0], J[3], J[4], J[3], J[1], J[5], J[4], J[5], J[2];
    std::string problem;
    try {
      problem = inertia_problem(InertiaTensor(m));
    } catch (const std::invalid_argument& x) {
      problem = std::string(": ") + x.what();
    }
    if (!problem.empty()) source(o.o_inertia, "inertia")(problem);
  }
  return spec;
}

// Options that make no sense together are named rather than silently ignored.
void reject(const DesignOptions& o, std::initializer_list<const CLI::Option*> options,
            const std::string& because) {
  for (const CLI::Option* opt : options)
    if (o.has(opt)) bad(opt->get_name() + " cannot be combined with " + because);
}

// Every number given on the command line must be finite (the message names the option).
void require_finite_options(const DesignOptions& o) {
  const std::pair<const CLI::Option*, const double*> scalars[] = {
      {o.o_zeta, &o.zeta},           {o.o_wn, &o.wn},
      {o.o_settling, &o.settling},   {o.o_overshoot, &o.overshoot_percent},
      {o.o_band, &o.band_percent},   {o.o_max_rate, &o.max_rate},
      {o.o_max_accel, &o.max_accel}, {o.o_max_torque, &o.max_torque},
      {o.o_angle, &o.angle_deg}};
  for (const auto& [opt, value] : scalars)
    if (o.has(opt)) require_finite(*value, opt->get_name().c_str());
  const std::pair<const CLI::Option*, const std::vector<double>*> vectors[] = {
      {o.o_zeta_range, &o.zeta_range}, {o.o_wn_range, &o.wn_range},
      {o.o_axis, &o.axis},             {o.o_rate_error, &o.rate_error},
      {o.o_coning, &o.coning},         {o.o_inertia, &o.inertia},
      {o.o_disturbance, &o.disturbance}};
  for (const auto& [opt, values] : vectors)
    for (double x : *values)
      if (!std::isfinite(x))
        bad(opt->get_name() + " must be finite, got " + format_number(x));
}

int run_design(const DesignOptions& o, const std::string& json_file) {
  require_finite_options(o);
  const ScenarioSpec spec = scenario_from(o);
  const DesignScenario scenario = o.scenario_file.empty()
                                      ? build_scenario(spec)
                                      : FileError(o.scenario_file).checked("program", [&] { return build_scenario(spec); });
  const PeakOptions peaks = peak_options(spec);

  if (!(o.band_percent > 0 && o.band_percent < 100))
    bad("--band must be a percentage in (0, 100) (2 or 5 are the usual criteria), got " +
        format_number(o.band_percent));
  const double band = o.band_percent / 100;
  const Limits limits{o.max_rate, o.max_accel, o.max_torque};
  require_limits(limits, false);

  LimitSearch search;
  search.peaks = peaks;
  if (o.has(o.o_wn_range)) {
    search.omega_min = o.wn_range[0];
    search.omega_max = o.wn_range[1];
  }
  if (o.has(o.o_overshoot)) {
    if (o.overshoot_percent < 0)
      bad("--overshoot must be >= 0 %, got " + format_number(o.overshoot_percent));
    if (o.overshoot_percent >= 100)
      throw UnstableRequest("--overshoot " + format_number(o.overshoot_percent) +
                            " % (>= 100 %) is only reached by a marginal (zeta = 0) or unstable "
                            "(zeta < 0) loop");
  }

  std::string mode;
  // The specification options given, for a refusal of the runtime that names only its quantity.
  std::string given;
  for (const CLI::Option* opt : {o.o_zeta, o.o_wn, o.o_settling, o.o_overshoot, o.o_max_rate, o.o_max_accel,
                                 o.o_max_torque, o.o_zeta_range, o.o_wn_range})
    if (o.has(opt)) given += (given.empty() ? "" : ", ") + opt->get_name() + " " + opt->as<std::string>();
  const auto design_of = [&](auto&& build) -> GainDesign {
    try {
      return build();
    } catch (const UnattainableSpecification&) {
      throw;
    } catch (const UnstableRequest&) {
      throw;
    } catch (const OutsideStreamSpan& e) {
      // A tracking stream read past its end: the transient's sampling horizon (the slowest decay
      // the specification allows) reaches beyond what the file's stream covers.
      if (o.scenario_file.empty()) bad("the specification " + given + ": " + e.what());
      FileError(o.scenario_file)
          .fail("key \"program.csv\": the stream does not cover the exact transient's sampling horizon "
                "for the specification " + given + ": " + e.what());
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      if (what.rfind("--", 0) == 0) throw;   // names its option already
      bad("the specification " + given +
          (o.scenario_file.empty() ? std::string() : " with scenario file '" + terminal_text(o.scenario_file, 240) + "'") +
          ": " + what);
    } catch (const std::runtime_error& e) {
      // The work budget of the peak sampling (PeakOptions::max_samples): the caller's mix of a
      // slow specification and a fast scenario, refused naming what was asked.
      bad("the specification " + given + " with " +
          (o.scenario_file.empty() ? std::string("this scenario")
                                   : "scenario file '" + terminal_text(o.scenario_file, 240) + "'") +
          " is beyond the work budget: " + e.what());
    }
  };
  GainDesign design = design_of([&]() -> GainDesign {
    if (o.has(o.o_wn)) {
      if (!o.has(o.o_zeta)) bad("--wn needs --zeta (the damping ratio)");
      reject(o, {o.o_settling, o.o_overshoot, o.o_zeta_range, o.o_zeta_points}, "--zeta/--wn");
      mode = "from damping ratio and natural frequency";
      return predict(gains_from_damping(o.zeta, o.wn), scenario, band, peaks);
    }
    if (o.has(o.o_settling)) {
      reject(o, {o.o_zeta_range, o.o_zeta_points}, "--settling");
      if (o.has(o.o_zeta) == o.has(o.o_overshoot))
        bad("--settling needs exactly one of --overshoot PCT or --zeta Z");
      if (o.has(o.o_zeta)) {
        mode = "from settling time and damping ratio";
        return predict(gains_for_settling(o.settling, band, o.zeta), scenario, band, peaks);
      }
      mode = "from settling time and overshoot";
      return predict(gains_for_settling_and_overshoot(o.settling, band, o.overshoot_percent / 100),
                     scenario, band, peaks);
    }
    if (o.has_limits()) {
      if (o.has(o.o_zeta) + o.has(o.o_overshoot) + o.has(o.o_zeta_range) > 1)
        bad("with limits, give at most one of --zeta, --overshoot, --zeta-range");
      if (o.has(o.o_zeta_points) && !o.has(o.o_zeta_range))
        bad("--zeta-points needs --zeta-range");
      double lo = 1, hi = 1;
      if (o.has(o.o_zeta)) lo = hi = o.zeta;
      if (o.has(o.o_overshoot)) lo = hi = damping_for_overshoot(o.overshoot_percent / 100);
      if (o.has(o.o_zeta_range)) lo = o.zeta_range[0], hi = o.zeta_range[1];
      search.zeta_min = lo;
      search.zeta_max = hi;
      search.zeta_points = o.zeta_points;
      mode = lo == hi ? "fastest settling within the limits, zeta fixed at " + design_figure(lo)
                      : "fastest settling within the limits, zeta in [" + design_figure(lo) + ", " +
                            design_figure(hi) + "] (" + std::to_string(o.zeta_points) + " points + Brent)";
      return fastest_within_limits(scenario, limits, band, search);
    }
    bad("nothing to design from: give --zeta Z --wn W, or --settling T with --overshoot PCT or "
        "--zeta Z, or limits (--max-rate, --max-accel, --max-torque)");
  });
  if (o.has_limits() && (o.has(o.o_wn) || o.has(o.o_settling))) {
    design_of([&] { require_within_limits(design, scenario, limits, search); return design; });
    mode += ", checked against the limits";
  }

  print_design(mode, spec, design, limits);
  if (!json_file.empty()) {
    json j = figures_json(design);
    j["mode"] = mode;
    j["scenario"] = scenario_json(spec);
    j["limits"] = limits_json(limits);
    if (!limits_json(limits).empty()) j["binding"] = binding_limit(design.predicted, limits);
    write_json_file(json_file, j);
  }
  return 0;
}

// --controller-for-mu-error TOL --scenario FILE: the lowest whole controller rate at which the
// case's OnboardController loop (its gyro and plant) keeps max |mu - mu_exact| <= TOL, measured by
// simulation (runtime/campaign/controller_rate.hpp).
int run_rate_design(const DesignOptions& o, const std::string& json_file) {
  if (o.scenario_file.empty()) bad("--controller-for-mu-error needs --scenario FILE (a whole case: its law, gains, body, program, start, duration)");
  reject(o, {o.o_zeta, o.o_wn, o.o_settling, o.o_overshoot, o.o_band, o.o_max_rate, o.o_max_accel, o.o_max_torque,
             o.o_law, o.o_angle, o.o_axis, o.o_rate_error, o.o_program, o.o_z1, o.o_z2},
         "--controller-for-mu-error");
  if (!(o.rate_for > 0 && o.rate_for <= envelope::max_mu_tolerance))
    bad("--controller-for-mu-error must be in (0, " + design_figure(envelope::max_mu_tolerance) + "], got " + design_figure(o.rate_for));
  if (o.rate_range.size() != 2 || !(o.rate_range[0] >= 1 && o.rate_range[0] <= o.rate_range[1] && o.rate_range[1] <= envelope::max_rate_hz))
    bad("--rate-range LO,HI must satisfy 1 <= LO <= HI <= " + design_figure(envelope::max_rate_hz) + " Hz");
  const ScenarioCase c = load_case(o.scenario_file);
  if (c.baseline)
    FileError(o.scenario_file).bad_key("law", "is " + c.law_name() + ", a classical baseline: --controller-for-mu-error measures the OnboardController");
  if (c.fix_every > 0) bad("--controller-for-mu-error measures the gyro-propagated controller: the scenario's \"attitude_sensor\" is not used by it; remove it");
  RateFound r;
  try {  // the file's run at each rate tried, flown as simulate flies it (its gyro from the file's seed)
    r = required_controller_rate(c, RateSearch{o.rate_for, o.rate_range[0], o.rate_range[1]});
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind("no controller rate", 0) == 0) throw UnattainableRate(what);
    throw;
  }
  std::printf("design:    controller rate for max |mu - mu_exact| <= %s over %s s (%s), by simulation\n",
              design_figure(o.rate_for).c_str(), design_figure(c.duration).c_str(), c.setup.law.id());
  std::printf("rate:      %s Hz: max |mu - mu_exact| %.3e; at %s Hz %.3e (%d simulations)\n", design_figure(r.rate_hz).c_str(), r.deviation,
              design_figure(r.rate_hz - 1).c_str(), r.deviation_below, r.runs);
  if (!json_file.empty())
    write_json_file(json_file, {{"mode", "controller rate"}, {"scenario", o.scenario_file}, {"law", c.setup.law.id()},
                                {"tolerance", o.rate_for}, {"rate_hz", r.rate_hz}, {"max_mu_error", r.deviation},
                                {"max_mu_error_below", std::isfinite(r.deviation_below) ? nlohmann::json(r.deviation_below) : nlohmann::json(nullptr)},
                                {"simulations", r.runs}});
  return 0;
}

// --z1 --z2 --max-torque U --scenario FILE: the roots' quaternion gains slowed in time until the
// exact transient's peak |U_X| on the scenario is within U (runtime/design/torque_bounded_gains.hpp).
int run_quaternion_torque_design(const DesignOptions& o, const std::string& json_file) {
  if (o.scenario_file.empty())
    bad("--z1/--z2 with --max-torque need --scenario FILE whose law takes quaternion gains ((2.17), (2.22)+(2.23))");
  reject(o, {o.o_zeta, o.o_wn, o.o_settling, o.o_overshoot, o.o_band, o.o_max_rate, o.o_max_accel, o.o_law, o.o_angle,
             o.o_axis, o.o_rate_error, o.o_program},
         "--z1/--z2 with --max-torque");
  if (!(o.max_torque > 0 && o.max_torque <= envelope::max_torque))
    bad("--max-torque must be in (0, " + design_figure(envelope::max_torque) + "] N m, got " + design_figure(o.max_torque));
  ScenarioSpec spec;
  read_scenario_file(o.scenario_file, spec);
  const FileError err(o.scenario_file);
  if (spec.baseline)
    err.bad_key("law", "is " + spec.law_name() + ", a classical baseline: --z1/--z2 give the paper's quaternion gains");
  if (spec.law.gain_structure() != GainStructure::quaternion)
    err.bad_key("law", std::string("is ") + spec.law.id() + " " + spec.law.equations() + ", which takes " +
                           to_string(spec.law.gain_structure()) + " gains: --z1/--z2 give quaternion gains ((2.17), (2.22)+(2.23))");
  const DesignScenario scenario = err.checked("program", [&] { return build_scenario(spec); });
  const QuaternionGainPair roots = gains_from_roots(parse_quaternion(o.z1, "--z1"), parse_quaternion(o.z2, "--z2"));
  const ScaledQuaternionGains g = torque_bounded_quaternion_gains(roots.p, roots.q, scenario, o.max_torque);
  print_torque_bounded_design(g, o.max_torque, o.scenario_file, spec.law.id());
  if (!json_file.empty()) write_json_file(json_file, torque_bounded_json(g, o.max_torque));
  return 0;
}

int run_and_report(const DesignOptions& o) {
  OutputFiles out;   // --json: checked before any work, written after it
  std::string json_file;
  try {
    if (o.has(o.o_json)) json_file = out.add("--json", o.json_path);
    if (!o.scenario_file.empty()) out.input("scenario file (--scenario)", o.scenario_file);
    int status = 0;
    if (o.has(o.o_rate_for)) {   // the controller rate a scenario's sampled law needs
      status = run_rate_design(o, json_file);
    } else if ((o.has(o.o_z1) || o.has(o.o_z2)) && o.has(o.o_max_torque)) {   // roots slowed to a torque limit
      if (!o.has(o.o_z1) || !o.has(o.o_z2)) bad("--z1 and --z2 go together");
      status = run_quaternion_torque_design(o, json_file);
    } else if (o.has(o.o_z1) || o.has(o.o_z2)) {   // quaternion gains from two roots
      if (!o.has(o.o_z1) || !o.has(o.o_z2)) bad("--z1 and --z2 go together");
      reject(o, {o.o_zeta, o.o_wn, o.o_settling, o.o_overshoot, o.o_band, o.o_max_rate, o.o_max_accel,
                 o.o_max_torque, o.o_law, o.o_angle, o.o_axis, o.o_rate_error, o.o_program},
             "--z1/--z2");
      status = run_quaternion_design(parse_quaternion(o.z1, "--z1"), parse_quaternion(o.z2, "--z2"), json_file);
    } else {
      status = run_design(o, json_file);
    }
    out.commit();
    return status;
  } catch (const UnattainableSpecification& e) {
    std::fprintf(stderr, "etalon design: unattainable specification: %s\n", e.what());
    const GainDesign& c = e.closest();
    std::fprintf(stderr,
                 "etalon design: closest attainable: p0 = %.10g, q0 = %.10g; %s\n",
                 c.gains.p0(), c.gains.q0(), describe(c).c_str());
    if (!json_file.empty()) {
      try {
        write_json_file(json_file, {{"error", std::string("unattainable specification: ") + e.what()},
                                    {"closest", figures_json(c)}});
        out.commit();
      } catch (const std::exception& w) {
        std::fprintf(stderr, "etalon design: %s\n", w.what());
      }
    }
    return kDesignUnattainable;
  } catch (const UnattainableRate& e) {
    std::fprintf(stderr, "etalon design: unattainable: %s\n", e.what());
    return kDesignUnattainable;
  } catch (const UnstableRequest& e) {
    std::fprintf(stderr, "etalon design: %s\n", e.what());
    return kDesignUnstable;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "etalon design: %s\n", e.what());
    return kDesignBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "etalon design: internal error: %s\n", terminal_text(e.what(), 400).c_str());
    return kInternalError;
  }
}

}  // namespace

CLI::App* add_design_command(CLI::App& app) {
  auto o = std::make_shared<DesignOptions>();
  CLI::App* d = app.add_subcommand(
      "design", "scalar gains p0, q0 from damping, settling/overshoot or peak limits");
  d->footer(
      "Settling time and overshoot are those of the canonical response (attitude error, no rate "
      "error):\nT_s = last time |mu(t)| = band*|mu(0)|, overshoot = max -<mu(t), mu(0)>/|mu(0)|^2, "
      "both exact.\nPeaks are along the exact transient of the scenario. Exit status: 0 designed, "
      "2 bad input,\n3 marginal/unstable request, 4 unattainable (closest figures printed).\n"
      "Negative vector values: --rate-error=-0.01,0.02,0");
  o->o_zeta = d->add_option("--zeta", o->zeta, "damping ratio (> 0)");
  o->o_wn = d->add_option("--wn", o->wn, "natural frequency omega_n, rad/s (> 0), with --zeta");
  o->o_settling = d->add_option("--settling", o->settling, "settling time T_s, s");
  o->o_band = d->add_option("--band", o->band_percent, "settling band, % of |mu(0)| (2 or 5; default 2)");
  o->o_overshoot = d->add_option("--overshoot", o->overshoot_percent, "maximum overshoot, % (< 100)");
  o->o_max_rate = d->add_option("--max-rate", o->max_rate, "bound on the peak |rate error|, rad/s");
  o->o_max_accel = d->add_option("--max-accel", o->max_accel, "bound on the peak |eps_X|, rad/s^2");
  o->o_max_torque = d->add_option("--max-torque", o->max_torque, "bound on the peak |U_X|, N m");
  o->o_rate_for = d->add_option("--controller-for-mu-error", o->rate_for,
                                "TOL: the lowest controller rate (Hz) whose sampled loop keeps max |mu - mu_exact| <= TOL "
                                "on --scenario's case, by simulation");
  o->o_rate_range = d->add_option("--rate-range", o->rate_range, "LO,HI: the rates searched, Hz (default 1,10000)")
                        ->delimiter(',')
                        ->expected(2);
  o->o_zeta_range = d->add_option("--zeta-range", o->zeta_range, "LO,HI: search zeta in [LO, HI]")
                        ->delimiter(',')
                        ->expected(2);
  o->o_zeta_points = d->add_option("--zeta-points", o->zeta_points, "zeta grid points (default 9)")
                         ->check(CLI::Range(2, 1000));
  o->o_wn_range = d->add_option("--wn-range", o->wn_range,
                                "MIN,MAX: omega_n search range, rad/s (default 0.001,1000)")
                      ->delimiter(',')
                      ->expected(2);
  d->add_option("--scenario", o->scenario_file, "JSON scenario file (app/scenario/design_scenario.hpp)");
  o->o_law = d->add_option("--law", o->law, "a regular scalar-gain law by id or equation numbers (default (5.7)-(5.12))");
  o->o_angle = d->add_option("--angle", o->angle_deg, "initial error angle, deg (default 120)");
  o->o_axis = d->add_option("--axis", o->axis, "X,Y,Z initial error axis (default 1,-2,0.5)")
                  ->delimiter(',')
                  ->expected(3);
  o->o_rate_error = d->add_option("--rate-error", o->rate_error,
                                  "X,Y,Z initial rate error, rad/s, body axes, the law's own (delta: "
                                  "omega_X - omega_Z; Delta: relative rate) (default 0.01,-0.02,0.015)")
                        ->delimiter(',')
                        ->expected(3);
  o->o_program = d->add_option("--program", o->program, "rest | coning (default rest)");
  o->o_coning = d->add_option("--coning", o->coning,
                              "A1,B1,W1,A2,B2,W2: theta_j = A t + B sin(W t) (default 0.3,0.2,1.3,0.05,0.4,0.9)")
                    ->delimiter(',')
                    ->expected(6);
  o->o_inertia = d->add_option("--inertia", o->inertia,
                               "J11,J22,J33,J12,J13,J23, kg m^2 (default 12,9,7,0.8,-0.5,0.3)")
                     ->delimiter(',')
                     ->expected(6);
  o->o_disturbance = d->add_option("--disturbance", o->disturbance,
                                   "M1,M2,M3 constant external torque, N m (compensated)")
                         ->delimiter(',')
                         ->expected(3);
  o->o_z1 = d->add_option("--z1", o->z1, "Z0,Z1,Z2,Z3: first root of (3.9) for quaternion gains p, q (with --z2)");
  o->o_z2 = d->add_option("--z2", o->z2, "Z0,Z1,Z2,Z3: second root of (3.9) (not similar to --z1)");
  o->o_json = d->add_option("--json", o->json_path, "write the design as JSON");
  d->callback([o] {
    if (const int status = run_and_report(*o)) throw CLI::RuntimeError(status);
  });
  return d;
}

}  // namespace etalon::app
