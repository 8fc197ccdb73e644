#include "etalon/runtime/scenario/case_scenario.hpp"

#include "etalon/runtime/scenario/input_files.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/euler_rotation_program.hpp"
#include "etalon/runtime/flight/kepler_orbit.hpp"
#include "etalon/runtime/flight/orbital_frame_program.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/reference_program.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/flight/tracking_program.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <filesystem>
#include <functional>

namespace etalon {

namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;
constexpr double kMuEarth = 3.986004418e14;  // m³/s², the default "mu" of an orbit

template <class F>
auto checked(const FileError& err, const std::string& key, F&& build) -> decltype(build()) {
  return err.checked(key, std::forward<F>(build));
}

const json& at(const json& obj, const char* name) { return obj.at(name); }

ProgramState program_state(const FileError& err, const std::string& key, const json& v) {
  err.object(key, v, {"attitude", "rate"}, {"attitude", "rate"});
  return {err.attitude(key + ".attitude", at(v, "attitude")),
          err.bounded_vector(key + ".rate", at(v, "rate"), envelope::max_rate, "rad/s")};
}

std::string fmt(double x) { return format_number(x); }

double program_time(const FileError& err, const std::string& key, const json& v) {
  return err.number_in(key, v, envelope::min_program_time_s, envelope::max_duration_s, "s");
}

double gain(const FileError& err, const std::string& key, const json& v) {
  return err.number_in(key, v, 0, envelope::max_gain, "", true);
}

Eigen::Vector3d gain3(const FileError& err, const std::string& key, const json& v) {
  return err.bounded_vector(key, v, envelope::max_gain, "");
}

Eigen::Vector4d gain4(const FileError& err, const std::string& key, const json& v) {
  const auto a = err.bounded<4>(key, v, envelope::max_gain, "a quaternion [x0, x1, x2, x3]", "");
  return {a[0], a[1], a[2], a[3]};
}

void read_program(const FileError& err, const json& v, ScenarioSpec& spec) {
  const std::string k = "program";
  if (!v.is_object()) err.bad_value(k, v, "\"rest\", \"coning\" or an object with a \"type\"");
  if (!v.contains("type")) err.fail("key \"program.type\" is missing (rest, coning, tracking, orbital, euler_rotation, reference_gibbs, reference_quaternion)");
  const std::string type = err.text(k + ".type", at(v, "type"));
  auto key = [&](const char* name) { return k + "." + name; };
  if (type == "rest") {
    err.object(k, v, {"type", "attitude"}, {"attitude"});
    const Eigen::Quaterniond l = err.attitude(key("attitude"), at(v, "attitude"));
    spec.program_motion = std::make_shared<RestProgram>(l);
    spec.program_description = "rest";
  } else if (type == "coning") {
    err.object(k, v, {"type", "attitude", "theta1", "theta2"}, {"attitude", "theta1", "theta2"});
    const Eigen::Quaterniond l = err.attitude(key("attitude"), at(v, "attitude"));
    const auto a = err.numbers<3>(key("theta1"), at(v, "theta1"));
    const auto b = err.numbers<3>(key("theta2"), at(v, "theta2"));
    check_coning_angle(err, key("theta1"), at(v, "theta1"), a[0], a[1], a[2]);
    check_coning_angle(err, key("theta2"), at(v, "theta2"), b[0], b[1], b[2]);
    spec.program_frequency = std::max(std::abs(a[2]), std::abs(b[2]));
    spec.program_motion = std::make_shared<ConingProgram>(l, ConingAngle{a[0], a[1], a[2]}, ConingAngle{b[0], b[1], b[2]});
    spec.program_description = "coning";
  } else if (type == "tracking") {
    err.object(k, v, {"type", "csv", "tolerance_rad"}, {"csv"});
    std::filesystem::path csv = err.text(key("csv"), at(v, "csv"));
    if (csv.is_relative()) csv = std::filesystem::path(err.path()).parent_path() / csv;
    if (const std::string problem = input_file_problem(csv.string(), kMaxStreamBytes); !problem.empty())
      err.bad_key(key("csv"), "'" + terminal_text(csv.string(), kEchoPathChars) + "' " + problem);
    spec.stream_csv = csv.string();
    const double tol = v.contains("tolerance_rad")
                           ? err.number_in(key("tolerance_rad"), at(v, "tolerance_rad"), 0, 1, "rad", true)
                           : TrackingProgram::default_tolerance;
    const auto stream = checked(err, key("csv"), [&] {
      return std::make_shared<TrackingProgram>(read_stream_csv(csv.string()), tol);
    });
    spec.program_motion = stream;
    spec.program_description = "tracking stream " + terminal_text(csv.filename().string()) + " [" + fmt(stream->start_time()) +
                               ", " + fmt(stream->end_time()) + "] s (worst sample gap " + fmt(stream->worst_gap()) + " rad)";
  } else if (type == "orbital") {
    err.object(k, v, {"type", "parameter_m", "eccentricity", "mu", "true_anomaly0_deg", "attitude0"},
               {"parameter_m", "eccentricity", "attitude0"});
    namespace env = envelope;
    const double p = err.number_in(key("parameter_m"), at(v, "parameter_m"), env::min_orbit_parameter_m,
                                   env::max_orbit_parameter_m, "m");
    const double e = err.number(key("eccentricity"), at(v, "eccentricity"));
    if (!(e >= 0 && e < 1)) err.bad_value(key("eccentricity"), at(v, "eccentricity"), "in [0, 1) (an ellipse)");
    const double mu = v.contains("mu") ? err.number_in(key("mu"), at(v, "mu"), 0, env::max_mu, "m^3/s^2", true) : kMuEarth;
    const double th0 = v.contains("true_anomaly0_deg")
                           ? err.magnitude(key("true_anomaly0_deg"), at(v, "true_anomaly0_deg"), env::max_angle_deg, "deg")
                           : 0.0;
    const Eigen::Quaterniond l = err.attitude(key("attitude0"), at(v, "attitude0"));
    spec.orbit = std::make_shared<OrbitalFrameProgram>(KeplerOrbit(p, e, mu, th0 * kPi / 180), l);
    spec.program_motion = spec.orbit;
    spec.program_description = "orbital frame, p = " + fmt(p) + " m, e = " + fmt(e);
  } else if (type == "euler_rotation") {
    err.object(k, v, {"type", "final_attitude", "final_rate", "rate_axes", "T"},
               {"final_attitude", "final_rate", "rate_axes", "T"});
    const std::string axes = err.text(key("rate_axes"), at(v, "rate_axes"));
    if (axes != "Z" && axes != "xi") err.bad_value(key("rate_axes"), at(v, "rate_axes"), "\"Z\" or \"xi\"");
    const Eigen::Quaterniond l = err.attitude(key("final_attitude"), at(v, "final_attitude"));
    const Eigen::Vector3d w = err.bounded_vector(key("final_rate"), at(v, "final_rate"), envelope::max_rate, "rad/s");
    const double T = program_time(err, key("T"), at(v, "T"));
    spec.program_motion = std::make_shared<EulerRotationProgram>(
        l, w, axes == "Z" ? RateAxes::program_z : RateAxes::inertial_xi, T);
    spec.program_description = "plane Euler rotation (4.2)-(4.3), rate in " + axes + ", T = " + fmt(T) + " s";
  } else if (type == "reference_gibbs" || type == "reference_quaternion") {
    err.object(k, v, {"type", "from", "to", "T", "p", "q"}, {"from", "to", "T", "p", "q"});
    const ProgramState from = program_state(err, key("from"), at(v, "from"));
    const ProgramState to = program_state(err, key("to"), at(v, "to"));
    const double T = program_time(err, key("T"), at(v, "T"));
    if (type == "reference_gibbs") {
      const double p = err.magnitude(key("p"), at(v, "p"), envelope::max_gain, ""),
                   q = err.magnitude(key("q"), at(v, "q"), envelope::max_gain, "");
      spec.program_motion = checked(err, k, [&] { return std::make_shared<GibbsReferenceProgram>(from, to, T, p, q); });
      spec.program_description = "reference program (4.4), T = " + fmt(T) + " s";
    } else {
      const Eigen::Vector4d p = gain4(err, key("p"), at(v, "p")), q = gain4(err, key("q"), at(v, "q"));
      spec.program_motion = checked(err, k, [&] { return std::make_shared<QuaternionReferenceProgram>(from, to, T, p, q); });
      spec.program_description = "reference program (4.5), T = " + fmt(T) + " s";
    }
  } else {
    err.bad_value(key("type"), at(v, "type"),
                  "one of \"rest\", \"coning\", \"tracking\", \"orbital\", \"euler_rotation\", "
                  "\"reference_gibbs\", \"reference_quaternion\"");
  }
}

LawGains read_gains(const FileError& err, const json& v) {
  const std::string k = "gains";
  if (!v.is_object()) err.bad_value(k, v, "an object: {p0, q0}, {P0, p_v, Q0, q_v} or {p, q}");
  if (v.contains("p0")) {
    err.object(k, v, {"p0", "q0"}, {"p0", "q0"});
    const double p0 = gain(err, "gains.p0", at(v, "p0")), q0 = gain(err, "gains.q0", at(v, "q0"));
    return checked(err, k, [&] { return LawGains(ScalarGains(p0, q0)); });
  }
  if (v.contains("P0")) {
    err.object(k, v, {"P0", "p_v", "Q0", "q_v"}, {"P0", "p_v", "Q0", "q_v"});
    const Eigen::Vector3d P0 = gain3(err, "gains.P0", at(v, "P0")), pv = gain3(err, "gains.p_v", at(v, "p_v")),
                          Q0 = gain3(err, "gains.Q0", at(v, "Q0")), qv = gain3(err, "gains.q_v", at(v, "q_v"));
    return checked(err, k, [&] { return LawGains::matrix(P0, pv, Q0, qv); });
  }
  err.object(k, v, {"p", "q"}, {"p", "q"});
  const Eigen::Vector4d p = gain4(err, "gains.p", at(v, "p")), q = gain4(err, "gains.q", at(v, "q"));
  return checked(err, k, [&] { return LawGains::quaternion(p, q); });
}

}  // namespace

Eigen::Quaterniond FileError::attitude(const std::string& key, const json& value) const {
  const auto q = numbers<4>(key, value);
  const Eigen::Quaterniond l(q[0], q[1], q[2], q[3]);
  if (!(std::abs(l.norm() - 1) <= unit_quaternion_tolerance))
    bad_value(key, value, "a unit quaternion (scalar first, |q| within 1e-9 of 1)");
  return l.normalized();
}

void FileError::object(const std::string& key, const json& value,
                       std::initializer_list<const char*> allowed,
                       std::initializer_list<const char*> required) const {
  if (!value.is_object()) bad_value(key, value, "an object");
  for (const auto& item : value.items()) {
    bool known = false;
    std::string list;
    for (const char* a : allowed) known = known || item.key() == a, list += (list.empty() ? "" : ", ") + std::string(a);
    if (!known) fail("unknown key \"" + terminal_text(key + "." + item.key()) + "\" (known: " + list + ")");
  }
  for (const char* r : required)
    if (!value.contains(r)) fail("key \"" + key + "." + r + "\" is missing");
}

bool read_case_key(const FileError& err, const std::string& key, const json& value, ScenarioSpec& spec) {
  if (key == "program" && !value.is_string()) {
    read_program(err, value, spec);
  } else if (key == "disturbance" && !value.is_array()) {
    if (value == "none") {
      spec.disturbance.setZero();
    } else if (value == "gravity_gradient") {
      spec.gravity_gradient = true;
    } else if (value.is_object()) {
      err.object(key, value, {"constant"}, {"constant"});
      spec.disturbance = err.bounded_vector("disturbance.constant", value.at("constant"), envelope::max_torque, "N m");
    } else {
      err.bad_value(key, value, "\"none\", \"gravity_gradient\", {\"constant\": [M1, M2, M3]} or [M1, M2, M3]");
    }
  } else if (key == "gains") {
    if (value.is_object() && (value.contains("zeta") || value.contains("omega_n"))) {
      err.object(key, value, {"zeta", "omega_n", "hysteresis"}, {"zeta", "omega_n"});
      ScenarioSpec::Damping d;
      d.zeta = err.number_in("gains.zeta", value.at("zeta"), 0, envelope::max_damping_ratio, "", true);
      d.omega_n = err.number_in("gains.omega_n", value.at("omega_n"), 0, envelope::max_natural_frequency, "rad/s", true);
      if (value.contains("hysteresis")) d.hysteresis = err.number_in("gains.hysteresis", value.at("hysteresis"), 0, 0.99, "");
      spec.damping = d;
    } else {
      spec.gains = read_gains(err, value);
    }
  } else if (key == "initial") {
    err.object(key, value, {"attitude", "rate"}, {"attitude", "rate"});
    spec.initial = BodyState{err.attitude("initial.attitude", value.at("attitude")),
                             err.bounded_vector("initial.rate", value.at("rate"), envelope::max_rate, "rad/s")};
  } else if (key == "controller") {
    if (value == "continuous") {
      spec.rate_hz = 0;
    } else if (value.is_object()) {
      err.object(key, value, {"rate_hz", "torque"}, {"rate_hz"});
      spec.rate_hz = err.number_in("controller.rate_hz", value.at("rate_hz"), 0, envelope::max_rate_hz, "Hz", true);
      if (value.contains("torque")) {
        const json& form = value.at("torque");
        if (!(form.is_string() && (form == "sample" || form == "mid_interval")))
          err.bad_value("controller.torque", form,
                        "\"sample\" (the torque formed at each sample) or \"mid_interval\" (formed at the predicted middle of the held interval)");
        spec.torque_form = form == "mid_interval" ? SampledTorque::mid_interval : SampledTorque::at_sample;
      }
    } else {
      err.bad_value(key, value, "\"continuous\" or {\"rate_hz\": N, \"torque\": \"sample\" | \"mid_interval\"}");
    }
  } else if (key == "duration") {
    spec.duration = err.number_in(key, value, 0, envelope::max_duration_s, "s", true);
  } else if (key == "output_interval") {
    spec.output_interval =
        err.number_in(key, value, envelope::min_output_interval_s, envelope::max_duration_s, "s");
  } else if (key == "mu_tolerance") {
    spec.mu_tolerance = err.number_in(key, value, 0, envelope::max_mu_tolerance, "", true);
  } else if (key == "actuator") {
    err.object(key, value, {"limit", "max_torque", "max_rate"}, {"limit", "max_torque"});
    const std::string limit = err.text("actuator.limit", value.at("limit"));
    if (limit != "box" && limit != "norm") err.bad_value("actuator.limit", value.at("limit"), "\"box\" (each axis) or \"norm\" (|U_X|)");
    spec.actuator.kind = limit == "box" ? ActuatorLimits::Kind::box : ActuatorLimits::Kind::norm;
    spec.actuator.max_torque = err.number_in("actuator.max_torque", value.at("max_torque"), 0, envelope::max_torque, "N m", true);
    if (value.contains("max_rate"))
      spec.actuator.max_rate = err.number_in("actuator.max_rate", value.at("max_rate"), 0, envelope::max_torque_rate, "N m/s", true);
  } else if (key == "gyro") {
    err.object(key, value, {"noise_rad_s", "bias_rad_s", "bias_walk_rad_s_per_sqrt_s", "scale_factor", "seed"}, {});
    GyroErrors& g = spec.gyro;
    if (value.contains("noise_rad_s")) g.noise_rad_s = err.number_in("gyro.noise_rad_s", value.at("noise_rad_s"), 0, envelope::max_gyro_error, "rad/s");
    if (value.contains("bias_rad_s")) g.bias = err.bounded_vector("gyro.bias_rad_s", value.at("bias_rad_s"), envelope::max_gyro_error, "rad/s");
    if (value.contains("bias_walk_rad_s_per_sqrt_s"))
      g.bias_walk = err.number_in("gyro.bias_walk_rad_s_per_sqrt_s", value.at("bias_walk_rad_s_per_sqrt_s"), 0, envelope::max_gyro_error, "rad/s/sqrt(s)");
    if (value.contains("scale_factor")) {
      g.scale_factor = err.bounded_vector("gyro.scale_factor", value.at("scale_factor"), envelope::max_scale_factor_error, "");
    }
    if (value.contains("seed")) {
      const double seed = err.number_in("gyro.seed", value.at("seed"), 0, 9007199254740992.0, "");
      if (seed != std::floor(seed)) err.bad_value("gyro.seed", value.at("seed"), "a whole number");
      spec.gyro_seed = static_cast<std::uint64_t>(seed);
    }
  } else if (key == "attitude_sensor") {
    err.object(key, value, {"rate_hz", "noise_rad", "fix_gain", "bias_gain", "seed"}, {"rate_hz"});
    spec.fix_rate_hz = err.number_in("attitude_sensor.rate_hz", value.at("rate_hz"), 0, envelope::max_rate_hz, "Hz", true);
    if (value.contains("noise_rad")) spec.fix_noise_rad = err.number_in("attitude_sensor.noise_rad", value.at("noise_rad"), 0, 0.1, "rad");
    if (value.contains("fix_gain")) spec.fix_gain = err.number_in("attitude_sensor.fix_gain", value.at("fix_gain"), 0, 1, "", true);
    if (value.contains("bias_gain")) spec.fix_bias_gain = err.number_in("attitude_sensor.bias_gain", value.at("bias_gain"), 0, 1, "");
    if (value.contains("seed")) {
      const double seed = err.number_in("attitude_sensor.seed", value.at("seed"), 0, 9007199254740992.0, "");
      if (seed != std::floor(seed)) err.bad_value("attitude_sensor.seed", value.at("seed"), "a whole number");
      spec.fix_seed = static_cast<std::uint64_t>(seed);
    }
  } else if (key == "model") {
    err.object(key, value, {"inertia", "unmodelled_disturbance"}, {});
    if (value.contains("inertia"))
      spec.model_inertia = err.bounded<6>("model.inertia", value.at("inertia"), envelope::max_moment,
                                          "an array [J11, J22, J33, J12, J13, J23]", "kg m^2");
    if (value.contains("unmodelled_disturbance")) {
      const json& u = value.at("unmodelled_disturbance");
      err.object("model.unmodelled_disturbance", u, {"constant"}, {"constant"});
      spec.unmodelled = err.bounded_vector("model.unmodelled_disturbance.constant", u.at("constant"), envelope::max_torque, "N m");
    }
  } else if (key == "description") {
    spec.description = err.text(key, value);
  } else {
    return false;
  }
  return true;
}

namespace {

// "baseline:hysteretic_quaternion_pd's switch": the switches a "hysteresis" width belongs to.
std::string hysteresis_owners() {
  std::string names;
  for (const Baseline* b : baselines())
    if (b->has_hysteresis()) names += (names.empty() ? "baseline:" : " or baseline:") + b->id() + "'s";
  return names + " switch";
}

// "gains" as ζ, ω_n (ScenarioSpec::Damping): a baseline's own specification, or a paper law's gains of
// its structure with the same linear specification. A baseline takes no other form of gains.
void resolve_gains(const FileError& err, ScenarioSpec& s) {
  if (s.damping) {  // each within its envelope, their products need not be: 2ζω_n and ω_n² as gains
    const double p0 = 2 * s.damping->zeta * s.damping->omega_n, q0 = s.damping->omega_n * s.damping->omega_n;
    if (!(p0 >= std::numeric_limits<double>::min() && q0 >= std::numeric_limits<double>::min()))
      err.bad_key("gains", "zeta = " + fmt(s.damping->zeta) + " with omega_n = " + fmt(s.damping->omega_n) +
                               " rad/s gives 2 zeta omega_n = " + fmt(p0) + ", omega_n^2 = " + fmt(q0) +
                               ": below the smallest normal double, no usable gain (raise gains.zeta or gains.omega_n)");
  }
  if (s.baseline) {
    if (!s.damping)
      err.bad_key("gains", "of " + s.law_name() + " must be {\"zeta\", \"omega_n\"[, \"hysteresis\"]}: a baseline is specified by the "
                           "damping ratio and natural frequency of its small-angle linearization");
    s.baseline->zeta = s.damping->zeta;
    s.baseline->omega_n = s.damping->omega_n;
    if (s.damping->hysteresis) {
      if (!s.baseline->baseline().has_hysteresis())
        err.bad_key("gains.hysteresis", "is the width of " + hysteresis_owners() + "; " + s.law_name() + " has none");
      s.baseline->hysteresis = *s.damping->hysteresis;
    }
    s.gains = checked(err, "gains", [&] {
      return LawGains(ScalarGains(2 * s.damping->zeta * s.damping->omega_n, s.damping->omega_n * s.damping->omega_n));
    });
    return;
  }
  if (!s.damping) return;
  if (s.damping->hysteresis)
    err.bad_key("gains.hysteresis", "is the width of " + hysteresis_owners() + "; law " + std::string(s.law.id()) + " has none");
  const double p0 = 2 * s.damping->zeta * s.damping->omega_n, q0 = s.damping->omega_n * s.damping->omega_n;
  if (!(p0 <= envelope::max_gain))
    err.bad_key("gains", "2 zeta omega_n = " + fmt(p0) + " exceeds the gain envelope " + fmt(envelope::max_gain));
  s.gains = checked(err, "gains", [&] {
    switch (s.law.gain_structure()) {
      case GainStructure::scalar: return LawGains(ScalarGains(p0, q0));
      case GainStructure::matrix:
        return LawGains::matrix(Eigen::Vector3d::Constant(p0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(q0),
                                Eigen::Vector3d::Zero());
      case GainStructure::quaternion: break;
    }
    return LawGains::quaternion(Eigen::Vector4d(p0, 0, 0, 0), Eigen::Vector4d(q0, 0, 0, 0));
  });
}

// The 3x3 tensor of a scenario's [J11, J22, J33, J12, J13, J23].
Eigen::Matrix3d packed_matrix(const std::array<double, 6>& J) {
  Eigen::Matrix3d m;
  m << J[0], J[3], J[4], J[3], J[1], J[5], J[4], J[5], J[2];
  return m;
}

}  // namespace

void require_consistent_scenario(const FileError& err, const ScenarioSpec& s) {
  const bool error_start = s.keys.count("angle_deg") > 0;
  if (s.initial && (error_start || s.keys.count("axis") || s.keys.count("rate_error")))
    err.fail("key \"initial\" and the error start (angle_deg, axis, rate_error) exclude each other");
  if (s.keys.count("coning") && s.program_motion)
    err.fail("key \"coning\" belongs to \"program\": \"coning\"; with a program object give \"theta1\", \"theta2\" in it");
  if (s.gravity_gradient && !s.orbit)
    err.fail("key \"disturbance\": \"gravity_gradient\" needs the orbital program (\"program\": {\"type\": \"orbital\", ...}), which gives the orbit");
  if (!s.initial && s.angle_deg != 0 && s.axis.isZero(0))
    err.bad_key("axis", "must be non-zero for the error angle " + fmt(s.angle_deg) + " deg, got [0, 0, 0]");
  // Each inertia tensor alone, so that its refusal names its key.
  const InertiaTensor inertia = checked(err, "inertia", [&] { return InertiaTensor(packed_matrix(s.inertia)); });
  if (const std::string problem = inertia_problem(inertia); !problem.empty()) err.bad_key("inertia", problem);
  if (s.model_inertia) {
    const InertiaTensor model = checked(err, "model.inertia", [&] { return InertiaTensor(packed_matrix(*s.model_inertia)); });
    if (const std::string problem = inertia_problem(model); !problem.empty()) err.bad_key("model.inertia", problem);
  }
  const std::string law_name = s.law_name();
  if (s.baseline && s.torque_form == SampledTorque::mid_interval)
    err.bad_key("controller.torque", "\"mid_interval\" is the OnboardController's predicted torque; " + law_name +
                                         " holds the torque formed at each sample");
  if (s.rate_hz == 0 && s.keys.count("gyro"))
    err.fail("key \"gyro\" is for the sampled controller (\"controller\": {\"rate_hz\": N}); the continuous law measures the exact rate");
  if (s.keys.count("attitude_sensor")) {
    if (s.rate_hz == 0)
      err.fail("key \"attitude_sensor\" feeds the sampled controller's fixes (\"controller\": {\"rate_hz\": N})");
    const double steps = s.rate_hz / s.fix_rate_hz, k = std::round(steps);
    if (!(k >= 1 && std::abs(steps - k) <= 1e-9 * k))
      err.bad_key("attitude_sensor.rate_hz", "(" + fmt(s.fix_rate_hz) + " Hz) must divide the controller's rate " + fmt(s.rate_hz) +
                                                 " Hz: a fix every whole number of control steps, got " + fmt(steps));
    if (s.fix_bias_gain >= s.fix_gain)
      err.bad_key("attitude_sensor.bias_gain", "(" + fmt(s.fix_bias_gain) + ") must be below the fix gain " + fmt(s.fix_gain) +
                                                   " (0 < bias_gain < fix_gain <= 1 keeps the fix-to-fix error stable)");
    if (s.baseline && k != 1)
      err.bad_key("attitude_sensor.rate_hz", "(" + fmt(s.fix_rate_hz) + " Hz) must be the controller's rate " + fmt(s.rate_hz) +
                                                 " Hz for " + law_name + ", which reads its attitude at every control step");
    if (s.baseline && (s.fix_bias_gain > 0 || s.fix_gain != 1))
      err.bad_key("attitude_sensor", "fix_gain and bias_gain are the OnboardController's; " + law_name +
                                         " takes the measured attitude as it is");
  }
  if (s.rate_hz == 0 && s.actuator.limits_rate())
    err.fail("key \"actuator.max_rate\" acts between control steps: it needs the sampled controller (\"controller\": {\"rate_hz\": N})");
}

ScenarioCase load_case(const std::string& path, double duration_override) {
  return load_case_json(path, read_json_file("scenario file", path), duration_override);
}

ScenarioCase load_case_json(const std::string& path, const nlohmann::json& j, double duration_override) {
  namespace e = envelope;
  ScenarioSpec s;
  read_scenario_json(path, j, s);
  const FileError err(path);
  for (const char* k : {"law", "gains", "inertia", "program", "duration"})
    if (!s.keys.count(k)) err.fail(std::string("key \"") + k + "\" is missing (a case needs law, gains, inertia, program, duration and a start)");
  const bool error_start = s.keys.count("angle_deg") > 0;
  if (!s.initial && !(error_start && s.keys.count("axis")))
    err.fail("the start is missing: key \"initial\" ({attitude, rate}) or keys \"angle_deg\" and \"axis\"");
  require_consistent_scenario(err, s);
  if (!s.program_motion && s.coning)
    s.program_frequency = std::max(std::abs(s.coning_parameters[2]), std::abs(s.coning_parameters[5]));
  resolve_gains(err, s);
  const DesignScenario d = checked(err, "program", [&] { return build_scenario(s); });
  const LawGains gains = *s.gains;
  if (gains.structure() != s.law.gain_structure())
    err.fail(std::string("key \"gains\": law ") + s.law.id() + " " + s.law.equations() + " takes " +
             to_string(s.law.gain_structure()) + " gains, got " + gains.describe());
  checked(err, "gains", [&] { require_stable_gains(s.law, gains); return 0; });
  ScenarioCase c{RunSpec(LoopSetup{s.law, gains, d.inertia}), s};
  c.path = path;
  c.program = d.program;
  c.torque = d.disturbance;
  c.initial = d.initial;
  c.gyro = s.gyro;
  c.gyro_seed = s.gyro_seed;
  c.baseline = s.baseline;
  if (c.baseline) {
    checked(err, "gains", [&] { return BaselineLaw(*c.baseline, d.inertia).position_gain(); });
  }
  if (s.model_inertia) {  // the law's model; the file's "inertia" stays the plant's
    c.setup.plant.inertia = d.inertia;
    c.setup.inertia = InertiaTensor(packed_matrix(*s.model_inertia));  // checked by require_consistent_scenario
  }
  if (!s.unmodelled.isZero(0))
    c.setup.plant.unmodelled = [M = s.unmodelled](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return M; };
  c.setup.plant.actuator = s.actuator;
  c.setup.torque_form = s.torque_form;
  if (!c.torque)  // "none": the loops and Simbody take a model that gives 0
    c.torque = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
  c.duration = duration_override > 0 ? duration_override : s.duration;
  const std::string duration_key = duration_override > 0 ? "--duration" : "duration";
  c.output_interval = s.output_interval;
  if (c.output_interval > c.duration)
    err.fail("key \"output_interval\" must be at most the duration " + fmt(c.duration) + " s, got " + fmt(c.output_interval));
  c.rate_hz = s.rate_hz;
  c.mu_tolerance = s.mu_tolerance;
  if (c.rate_hz > 0) {  // the rows are every k-th control step
    const double steps = c.output_interval * c.rate_hz, k = std::round(steps);
    if (!(k >= 1 && std::abs(steps - k) <= 1e-9 * k))
      err.fail("key \"output_interval\" (" + fmt(c.output_interval) + " s) must be a whole number of control steps dt = 1 / \"controller.rate_hz\" = " +
               fmt(1 / c.rate_hz) + " s, got " + fmt(steps) + " steps");
  }
  if (s.keys.count("attitude_sensor")) {
    const double k = std::round(c.rate_hz / s.fix_rate_hz);
    c.fix_every = static_cast<std::size_t>(k);
    c.fix_noise_rad = s.fix_noise_rad, c.fix_gain = s.fix_gain, c.fix_bias_gain = s.fix_bias_gain, c.fix_seed = s.fix_seed;
  }
  // The sampled controller also reads the program one step past the end (simulate_onboard).
  const double needed = c.rate_hz > 0 ? c.duration + 1 / c.rate_hz : c.duration;
  if (const auto* stream = dynamic_cast<const TrackingProgram*>(c.program.get()))
    if (stream->start_time() > 0 || stream->end_time() < needed)
      err.fail("key \"program.csv\": the stream covers [" + fmt(stream->start_time()) + ", " + fmt(stream->end_time()) +
               "] s, not the run's [0, " + fmt(needed) + "] s" +
               (c.rate_hz > 0 ? " (duration plus one control step)" : ""));
  c.regime = c.baseline ? "baseline"
             : gains.structure() == GainStructure::scalar ? to_string(gains.scalar().regime())
                                                          : to_string(gains.structure());
  // The law must accept the start (a singular law refuses one within its margin of 180 deg).
  const std::string start_key = s.initial ? "initial" : "angle_deg";
  checked(err, start_key, [&] {
    return s.law.error(c.initial.lambda, c.initial.omega_x, c.program->at(0), s.law.initial_states(), gains);
  });
  // The program's rates over the run, and the work of the run, before it starts.
  const double program_rate = checked(err, "program", [&] { return program_peak_rate(*c.program, needed); });
  if (!(program_rate <= e::max_rate))
    err.bad_key("program", "turns at up to " + fmt(program_rate) + " rad/s over the run, beyond the envelope's " +
                               fmt(e::max_rate) + " rad/s");
  const double fastest = reference_rate(s.law, gains) + c.initial.omega_x.norm() + program_rate + s.program_frequency;
  c.work = estimate_work(c.duration, c.output_interval, c.rate_hz, fastest);
  require_within_budget(c.work, c.duration, fastest,
                        duration_key, "output_interval", "controller.rate_hz",
                        [&](const std::string& key, const std::string& what) {
                          if (key.rfind("--", 0) == 0) err.fail("option " + key + " " + what);
                          err.bad_key(key, what);
                        });
  if (c.rate_hz > 0) {  // the onboard step bound at the start (onboard_controller.hpp)
    const OnboardController controller = checked(err, "controller", [&] {
      return OnboardController(s.law, gains, d.inertia, c.initial.lambda);
    });
    const double bound = controller.dt_bound(c.initial.omega_x, c.program->at(0).omega_z);
    if (!(1 / c.rate_hz <= bound))
      err.bad_key("controller.rate_hz",
                  "(" + fmt(c.rate_hz) + " Hz, dt = " + fmt(1 / c.rate_hz) + " s) exceeds the onboard step bound " +
                      fmt(OnboardController::max_step_phase) + " / (rho + |omega_X(0)| + |omega_Z(0)|) = " + fmt(bound) +
                      " s at the start: the controller needs at least " + fmt(std::ceil(1 / bound)) + " Hz");
  }
  return c;
}

std::string describe(const ScenarioCase& c) {
  const std::string gains =
      c.baseline ? "zeta " + fmt(c.baseline->zeta) + ", omega_n " + fmt(c.baseline->omega_n) + " rad/s" +
                       (c.baseline->baseline().has_hysteresis() ? ", hysteresis " + fmt(c.baseline->hysteresis) : "")
                 : c.setup.gains.describe();
  std::string out = describe(c.spec) + ", " + gains + ", " +
                    (c.rate_hz > 0 ? "sampled control at " + fmt(c.rate_hz) + " Hz" +
                                         (c.setup.torque_form == SampledTorque::mid_interval ? " (mid-interval torque)" : "")
                                   : std::string("continuous control")) +
                    ", " + fmt(c.duration) + " s";
  if (!c.spec.description.empty()) out = terminal_text(c.spec.description, kDescriptionChars) + "\n          " + out;
  return out;
}

namespace {

// The key a refusal of the runtime during the run comes from.
std::string refusal_key(const ScenarioCase& c, const std::string& what) {
  if (c.rate_hz > 0 && what.rfind("dt = ", 0) == 0) return "controller.rate_hz";
  if (what.find("external torque") != std::string::npos) return "disturbance";
  if (what.find("program") != std::string::npos) return "program";
  return c.spec.initial ? "initial" : "angle_deg";
}

}  // namespace

void refused_during_run(const ScenarioCase& c, const std::string& what) {
  FileError(c.path).bad_key(refusal_key(c, what), "refused during the run: " + what);
}

FlownRun fly_case(const ScenarioCase& c, const FlyOptions& options) {
  try {
    return fly(c, options);
  } catch (const std::invalid_argument& e) {
    refused_during_run(c, e.what());
  }
}

}  // namespace etalon
