#include "app/verbs/design_report.hpp"

#include "etalon/runtime/scenario/echoed_text.hpp"

#include <cmath>
#include <cstdio>

namespace etalon::app {

using nlohmann::json;

std::string design_figure(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

json figures_json(const GainDesign& d) {
  const PredictedFigures& f = d.predicted;
  return {{"p", {d.gains.p0(), 0.0, 0.0, 0.0}},
          {"q", {d.gains.q0(), 0.0, 0.0, 0.0}},
          {"predicted",
           {{"settling_s", f.settling_s},
            {"overshoot", f.overshoot},
            {"peak_rate", f.peak_rate},
            {"peak_accel", f.peak_accel},
            {"peak_torque", f.peak_torque}}},
          {"zeta", d.damping.zeta},
          {"omega_n", d.damping.omega_n},
          {"regime", to_string(d.gains.regime())},
          {"band", d.band},
          {"peak_times_s",
           {{"rate", d.peaks.rate.t}, {"accel", d.peaks.accel.t}, {"torque", d.peaks.torque.t}}},
          {"horizon_s", d.peaks.horizon}};
}

json limits_json(const Limits& l) {
  json j = json::object();
  if (std::isfinite(l.max_rate)) j["max_rate"] = l.max_rate;
  if (std::isfinite(l.max_accel)) j["max_accel"] = l.max_accel;
  if (std::isfinite(l.max_torque)) j["max_torque"] = l.max_torque;
  return j;
}

json scenario_json(const ScenarioSpec& s) {
  const Eigen::Quaterniond& q = s.program_attitude;
  return {{"law", s.law.id()},
          {"equations", s.law.equations()},
          {"angle_deg", s.angle_deg},
          {"axis", {s.axis[0], s.axis[1], s.axis[2]}},
          {"rate_error", {s.rate_error[0], s.rate_error[1], s.rate_error[2]}},
          {"inertia", s.inertia},
          {"disturbance", {s.disturbance[0], s.disturbance[1], s.disturbance[2]}},
          {"program", !s.program_description.empty() ? s.program_description : s.coning ? "coning" : "rest"},
          {"coning", s.coning_parameters},
          {"program_attitude", {q.w(), q.x(), q.y(), q.z()}}};
}

void print_design(const std::string& mode, const ScenarioSpec& spec, const GainDesign& d,
                  const Limits& limits) {
  const PredictedFigures& f = d.predicted;
  std::printf("design:    %s\n", mode.c_str());
  std::printf("scenario:  %s\n", describe(spec).c_str());
  std::printf("gains:     p0 = %.10g, q0 = %.10g  (p = [p0, 0, 0, 0], q = [q0, 0, 0, 0])\n",
              d.gains.p0(), d.gains.q0());
  std::printf("           zeta %s, omega_n %s rad/s, %s\n", design_figure(d.damping.zeta).c_str(),
              design_figure(d.damping.omega_n).c_str(), to_string(d.gains.regime()));
  std::printf("predicted: settling (%s %% band) %s s, overshoot %s %%\n",
              design_figure(100 * d.band).c_str(), design_figure(f.settling_s).c_str(),
              design_figure(100 * f.overshoot).c_str());
  auto peak = [&](const char* name, const Peak& p, const char* unit, double bound) {
    std::printf("           peak %-12s %-12s %-8s at t = %s s%s\n", name, design_figure(p.value).c_str(), unit,
                design_figure(p.t).c_str(),
                std::isfinite(bound) ? ("   (limit " + design_figure(bound) + ")").c_str() : "");
  };
  peak("rate error", d.peaks.rate, "rad/s", limits.max_rate);
  peak("|eps_X|", d.peaks.accel, "rad/s^2", limits.max_accel);
  peak("|U_X|", d.peaks.torque, "N m", limits.max_torque);
  std::printf("           (exact transient over [0, %s] s, %zu samples + Brent refinement)\n",
              design_figure(d.peaks.horizon).c_str(), d.peaks.samples);
  if (!limits_json(limits).empty())
    std::printf("limits:    met; binding %s (peak/limit %s)\n", binding_limit(f, limits),
                design_figure(limit_ratio(f, limits)).c_str());
}

void print_torque_bounded_design(const ScaledQuaternionGains& g, double max_torque, const std::string& scenario_file,
                                 const char* law) {
  std::printf("design:    quaternion gains of the roots --z1, --z2 within |U_X| <= %s N m on %s (%s)\n", design_figure(max_torque).c_str(),
              terminal_text(scenario_file, kEchoPathChars).c_str(), law);
  std::printf("scale:     c = %.10g (roots x c: p -> c p, q -> c^2 q; %d transients searched)\n", g.scale, g.evaluations);
  std::printf("gains:     p = [%.10g, %.10g, %.10g, %.10g], q = [%.10g, %.10g, %.10g, %.10g]\n", g.p[0], g.p[1], g.p[2], g.p[3],
              g.q[0], g.q[1], g.q[2], g.q[3]);
  std::printf("predicted: peak |U_X| %.6g N m at t = %.6g s, peak rate error %.6g rad/s (exact transient over [0, %.6g] s)\n",
              g.peaks.torque.value, g.peaks.torque.t, g.peaks.rate.value, g.peaks.horizon);
}

json torque_bounded_json(const ScaledQuaternionGains& g, double max_torque) {
  return {{"mode", "quaternion roots within a torque limit"}, {"scale", g.scale},
          {"p", {g.p[0], g.p[1], g.p[2], g.p[3]}}, {"q", {g.q[0], g.q[1], g.q[2], g.q[3]}},
          {"max_torque", max_torque}, {"peak_torque", g.peaks.torque.value},
          {"peak_torque_time", g.peaks.torque.t}, {"peak_rate", g.peaks.rate.value}};
}

}  // namespace etalon::app
