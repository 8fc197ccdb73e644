#include "etalon/runtime/scenario/design_scenario.hpp"

#include "etalon/runtime/scenario/case_scenario.hpp"
#include "etalon/runtime/scenario/input_files.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"
#include "etalon/runtime/scenario/scenario_fields.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"

#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/gravity_gradient.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace etalon {

namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double x) { return format_number(x); }

}  // namespace

bool parse_program(const std::string& name) {
  if (name == "rest") return false;
  if (name == "coning") return true;
  throw std::invalid_argument("program must be \"rest\" or \"coning\", got \"" + name + "\"");
}

namespace {

std::array<double, 6> read_coning(const FileError& err, const std::string& key, const json& value) {
  const auto c = err.numbers<6>(key, value);
  for (int k = 0; k < 2; ++k) check_coning_angle(err, key, value, c[3 * k], c[3 * k + 1], c[3 * k + 2]);
  return c;
}

}  // namespace

void check_coning_angle(const FileError& err, const std::string& key, const json& value, double a, double b,
                        double w) {
  namespace e = envelope;
  if (!(std::abs(a) <= e::max_rate && std::abs(w) <= e::max_rate && std::abs(b) <= e::max_coning_amplitude &&
        std::abs(a) + std::abs(b * w) <= e::max_rate))
    err.bad_value(key, value,
                  "coning angles theta = a t + b sin(w t) with |a|, |w| and the peak rate |a| + |b w| at most " +
                      fmt(e::max_rate) + " rad/s and |b| at most " + fmt(e::max_coning_amplitude) + " rad");
}

void read_scenario_file(const std::string& path, ScenarioSpec& spec) {
  const json j = read_json_file("scenario file", path);
  read_scenario_json(path, j, spec);
  // What simulate and crosscheck refuse, design refuses too: a whole case is built as they build
  // it (every refusal of load_case), a file of design keys only meets the same value checks.
  bool whole_case = spec.keys.count("initial") || (spec.keys.count("angle_deg") && spec.keys.count("axis"));
  for (const char* k : {"law", "gains", "inertia", "program", "duration"}) whole_case = whole_case && spec.keys.count(k);
  if (whole_case) load_case_json(path, j);
  else require_consistent_scenario(FileError(path), spec);
}

void read_scenario_json(const std::string& path, const json& j, ScenarioSpec& spec) {
  namespace e = envelope;
  const FileError err(path);
  if (!j.is_object()) err.fail("must hold a JSON object, got " + echo_json(j));
  for (const auto& [key, value] : j.items()) {
    spec.keys.insert(key);
    // The keys of a whole case, and the object forms of "program" and "disturbance".
    if (read_case_key(err, key, value, spec)) continue;
    if (key == "law") {
      const std::string name = err.text(key, value);
      if (name.rfind("baseline:", 0) == 0) {
        if (!find_baseline(name.substr(9)))
          err.bad_value(key, value, "a baseline of " + baseline_names() + " after \"baseline:\"");
        spec.baseline = BaselineSpec{name.substr(9)};
        continue;
      }
      try {
        spec.law = Law::find(name);
      } catch (const std::invalid_argument&) {
        err.bad_value(key, value, "a law of the catalogue, by id or equation numbers");
      }
    } else if (key == "angle_deg") {
      spec.angle_deg = err.magnitude(key, value, e::max_angle_deg, "deg");
    } else if (key == "axis") {
      spec.axis = err.vector(key, value);
    } else if (key == "rate_error") {
      spec.rate_error = err.bounded_vector(key, value, e::max_rate, "rad/s");
    } else if (key == "inertia") {
      spec.inertia = err.bounded<6>(key, value, e::max_moment, "an array [J11, J22, J33, J12, J13, J23]", "kg m^2");
    } else if (key == "disturbance") {
      spec.disturbance = err.bounded_vector(key, value, e::max_torque, "N m");
    } else if (key == "program") {
      const std::string name = err.text(key, value);
      if (name != "rest" && name != "coning") err.bad_value(key, value, "\"rest\" or \"coning\"");
      spec.coning = name == "coning";
    } else if (key == "coning") {
      spec.coning_parameters = read_coning(err, key, value);
    } else if (key == "program_attitude") {
      const auto q = err.numbers<4>(key, value);
      spec.program_attitude = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      if (std::abs(spec.program_attitude.norm() - 1) > unit_quaternion_tolerance)
        err.bad_value(key, value, "a unit quaternion (scalar first)");
    } else {
      err.fail("unknown key \"" + terminal_text(key) + "\" (known: " + std::string(case_keys_known) +
               ", law, angle_deg, axis, rate_error, inertia, disturbance, program, coning, "
               "program_attitude)");
    }
  }
}

Eigen::Vector3d unit_axis(const Eigen::Vector3d& axis) {
  const double scale = axis.cwiseAbs().maxCoeff();   // first, so |axis|² cannot overflow
  if (!(scale > 0)) return Eigen::Vector3d::UnitX();
  return (axis / scale).normalized();
}

DesignScenario build_scenario(const ScenarioSpec& spec) {
  require_finite(spec.angle_deg, "initial error angle");
  require_finite(spec.axis, "error axis");
  require_finite(spec.rate_error, "rate error");
  require_finite(spec.disturbance, "disturbance");
  if (spec.angle_deg != 0 && spec.axis.isZero(0))
    throw std::invalid_argument("error axis must be non-zero for an error angle of " +
                                fmt(spec.angle_deg) + " deg");
  require_unit(spec.program_attitude, "program attitude");
  const auto& J = spec.inertia;
  Eigen::Matrix3d m;
  m << J[0], J[3], J[4], J[3], J[1], J[5], J[4], J[5], J[2];
  const InertiaTensor inertia(m);

  std::shared_ptr<const ProgramMotion> program = spec.program_motion;  // a program object, if any
  if (!program && spec.coning) {
    const auto& c = spec.coning_parameters;
    program = std::make_shared<ConingProgram>(spec.program_attitude, ConingAngle{c[0], c[1], c[2]},
                                              ConingAngle{c[3], c[4], c[5]});
  } else if (!program) {
    program = std::make_shared<RestProgram>(spec.program_attitude);
  }
  const ProgramSample p0 = program->at(0);
  const Eigen::Vector3d axis = unit_axis(spec.axis);
  const Eigen::Quaterniond nu(Eigen::AngleAxisd(spec.angle_deg * kPi / 180, axis));
  const Eigen::Quaterniond lambda0 = (p0.lambda * nu).normalized();
  const Eigen::Vector3d program_rate =
      spec.law.inertial_error()
          ? p0.omega_z
          : rotate_by_conjugate(nu, p0.omega_z);
  ExternalTorque disturbance;
  if (spec.gravity_gradient) {
    if (!spec.orbit)
      throw std::invalid_argument("disturbance \"gravity_gradient\" needs the orbital program "
                                  "(program type \"orbital\"), which gives the orbit");
    disturbance = GravityGradientTorque(*spec.orbit, inertia);
  } else if (!spec.disturbance.isZero()) {
    disturbance = [M = spec.disturbance](double, const Eigen::Quaterniond&,
                                         const Eigen::Vector3d&) { return M; };
  }
  const BodyState start = spec.initial ? *spec.initial
                                       : BodyState{lambda0, program_rate + spec.rate_error};
  return {spec.law, inertia, program, start, disturbance};
}

PeakOptions peak_options(const ScenarioSpec& spec) {
  PeakOptions o;
  if (!spec.coning) return o;
  const auto& c = spec.coning_parameters;
  double fastest = 0;
  for (int k = 0; k < 2; ++k) {
    const double a = c[3 * k], b = c[3 * k + 1], w = c[3 * k + 2];
    fastest = std::max({fastest, std::abs(w), std::abs(a) + std::abs(b * w)});
  }
  if (fastest > 0) o.max_step = 1.0 / fastest;
  return o;
}

std::string describe(const ScenarioSpec& s) {
  const auto& J = s.inertia;
  const auto& c = s.coning_parameters;
  const std::string law = s.baseline ? s.law_name() + " (classical, not in the paper)"
                                     : std::string(s.law.id()) + " " + s.law.equations();
  std::string out = "law " + law + ", error " + fmt(s.angle_deg) + " deg about (" +
                    fmt(s.axis[0]) + ", " + fmt(s.axis[1]) + ", " + fmt(s.axis[2]) +
                    "), rate error (" + fmt(s.rate_error[0]) + ", " + fmt(s.rate_error[1]) + ", " +
                    fmt(s.rate_error[2]) + ") rad/s, program ";
  if (s.initial) {
    const Eigen::Quaterniond& l = s.initial->lambda;
    const Eigen::Vector3d& w = s.initial->omega_x;
    out = "law " + law + ", start lambda (" + fmt(l.w()) + ", " +
          fmt(l.x()) + ", " + fmt(l.y()) + ", " + fmt(l.z()) + "), omega_X (" + fmt(w[0]) + ", " + fmt(w[1]) +
          ", " + fmt(w[2]) + ") rad/s, program ";
  }
  out += !s.program_description.empty() ? s.program_description
        : s.coning ? "coning (" + fmt(c[0]) + ", " + fmt(c[1]) + ", " + fmt(c[2]) + "; " +
                        fmt(c[3]) + ", " + fmt(c[4]) + ", " + fmt(c[5]) + ")"
                  : std::string("rest");
  out += ", J (" + fmt(J[0]) + ", " + fmt(J[1]) + ", " + fmt(J[2]) + "; " + fmt(J[3]) + ", " +
         fmt(J[4]) + ", " + fmt(J[5]) + ") kg m^2";
  if (s.gravity_gradient) out += ", gravity-gradient torque";
  if (!s.disturbance.isZero())
    out += ", disturbance (" + fmt(s.disturbance[0]) + ", " + fmt(s.disturbance[1]) + ", " +
           fmt(s.disturbance[2]) + ") N m";
  return out;
}

}  // namespace etalon
