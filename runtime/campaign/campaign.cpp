#include "etalon/runtime/campaign/campaign.hpp"

#include "etalon/generated/law_interface.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/fly.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

void require_interval(const Interval& i, const std::string& name, double lo_bound = -INFINITY) {
  if (!(std::isfinite(i.lo) && std::isfinite(i.hi) && i.lo <= i.hi && i.lo >= lo_bound))
    throw std::invalid_argument(name + " must be a finite interval [lo, hi] with lo <= hi" +
                                (std::isfinite(lo_bound) ? " and lo >= " + format_number(lo_bound) : std::string()) +
                                ", got [" + format_number(i.lo) + ", " + format_number(i.hi) + "]");
}

}  // namespace

LawGains run_gains(const RunSpec& law, const RunDraw& draw) {
  const LawGains& g = law.setup.gains;
  if (law.baseline) return g;  // not dispersed (require_valid_campaign)
  const auto& f = draw.gain_factors;
  LawGains out = g;
  switch (g.structure()) {
    case GainStructure::scalar: {
      const ScalarGains s = g.scalar();
      out = LawGains(ScalarGains(draw.p0.value_or(s.p0()) * f[0], draw.q0.value_or(s.q0()) * f[1]));
      break;
    }
    case GainStructure::matrix: {
      const auto m = generated::MatrixGainInputs::from(g.packed());
      Eigen::Vector3d p0, pv, q0, qv;
      for (int i = 0; i < 3; ++i)
        p0[i] = m.p0[i] * f[i], pv[i] = m.p_v[i] * f[3 + i], q0[i] = m.q0[i] * f[6 + i], qv[i] = m.q_v[i] * f[9 + i];
      out = LawGains::matrix(p0, pv, q0, qv);
      break;
    }
    case GainStructure::quaternion: {
      const auto q = generated::QuaternionGainInputs::from(g.packed());
      Eigen::Vector4d p, qq;
      for (int i = 0; i < 4; ++i) p[i] = q.p[i] * f[i], qq[i] = q.q[i] * f[4 + i];
      out = LawGains::quaternion(p, qq);
      break;
    }
  }
  require_stable_gains(law.setup.law, out);
  return out;
}

NominalRun nominal_run(const RunSpec& spec) {
  if (!spec.program) throw std::invalid_argument("a campaign's run needs a program motion, got none");
  const ProgramSample p0 = spec.program->at(0.0);
  const Eigen::Quaterniond nu = p0.lambda.conjugate() * spec.initial.lambda;
  return NominalRun{nu, spec.initial.omega_x - rotate_by_conjugate(nu, p0.omega_z), spec.setup.plant_inertia()};
}

RunSpec build_run(const Campaign& campaign, std::size_t law, const RunDraw& draw) {
  RunSpec run = campaign.laws.at(law);
  const InertiaTensor inertia(draw.inertia);
  if (campaign.environment) {
    Environment env = campaign.environment(draw.program, inertia);
    run.program = std::move(env.program);
    run.torque = std::move(env.torque);
  }
  const ProgramSample p0 = run.program->at(0.0);
  const Eigen::Quaterniond nu = draw.attitude_error.normalized();
  run.initial = BodyState{(p0.lambda * nu).normalized(), rotate_by_conjugate(nu, p0.omega_z) + draw.rate_error};
  run.setup.gains = run_gains(run, draw);
  if (run.setup.plant.inertia) run.setup.plant.inertia = inertia;  // the law keeps its own model of J
  else run.setup.inertia = inertia;
  run.settle_deg = campaign.criteria.settle_deg;
  return run;
}

void require_valid_campaign(const Campaign& c) {
  if (c.laws.empty()) throw std::invalid_argument("a campaign needs at least one law, got none");
  const RunSpec& first = c.laws.front();
  for (const RunSpec& l : c.laws) {
    require_flyable(l);
    if (l.duration != first.duration || l.rate_hz != first.rate_hz)
      throw std::invalid_argument("the laws of a campaign fly one controller for one duration: " + l.law_name() + " has " +
                                  format_number(l.rate_hz) + " Hz, " + format_number(l.duration) + " s, " +
                                  first.law_name() + " " + format_number(first.rate_hz) + " Hz, " +
                                  format_number(first.duration) + " s");
    if (l.baseline) {
      if (c.dispersions.gains)
        throw std::invalid_argument("gain dispersions apply to the paper's laws; " + l.law_name() +
                                    " is specified by zeta, omega_n, not dispersed");
      if (l.setup.torque_form == SampledTorque::mid_interval)
        throw std::invalid_argument("the mid-interval torque is the OnboardController's; " + l.law_name() +
                                    " holds the torque formed at each sample");
      if (l.fix_every > 1)
        throw std::invalid_argument(l.law_name() + " reads its attitude at every control step: attitude fixes every " +
                                    std::to_string(l.fix_every) + " steps are the OnboardController's");
      continue;
    }
    if (l.setup.gains.structure() != l.setup.law.gain_structure())
      throw std::invalid_argument(std::string("law ") + l.setup.law.id() + " takes " + to_string(l.setup.law.gain_structure()) +
                                  " gains, got " + l.setup.gains.describe());
  }
  if (!c.environment && !c.dispersions.program.empty())
    throw std::invalid_argument("program dispersions need an environment model (the program built from the drawn parameters), got none");
  require_positive(c.criteria.final_error_deg, "criteria final_error_deg");
  require_positive(c.criteria.final_rate_error, "criteria final_rate_error");
  require_positive(c.criteria.settle_deg, "criteria settle_deg");
  if (first.rate_hz == 0 && c.dispersions.gyro_bias)
    throw std::invalid_argument("a gyro model needs the sampled controller (rate_hz > 0); the continuous law measures the exact rate");
  const Dispersions& d = c.dispersions;
  if (d.attitude && d.attitude->kind == AttitudeDispersion::Kind::angle)
    require_interval(d.attitude->angle_deg, "attitude angle_deg", 0);
  if (d.rate) require_interval(d.rate->magnitude, "rate magnitude", 0);
  if (d.inertia) {
    if (d.inertia->distribution == InertiaDispersion::Distribution::uniform)
      require_interval(d.inertia->relative, "inertia relative", -1);
    else if (!(std::isfinite(d.inertia->sigma) && d.inertia->sigma >= 0))
      throw std::invalid_argument("inertia sigma must be finite and >= 0, got " + format_number(d.inertia->sigma));
  }
  if (d.gains) {
    if (d.gains->p0) require_interval(*d.gains->p0, "gains p0", 0);
    if (d.gains->q0) require_interval(*d.gains->q0, "gains q0", 0);
    if (!(std::isfinite(d.gains->relative) && d.gains->relative >= 0 && d.gains->relative < 1))
      throw std::invalid_argument("gains relative must be in [0, 1), got " + format_number(d.gains->relative));
  }
  for (const ProgramDispersion& p : d.program) require_interval(p.range, "program " + p.name);
  if (d.gyro_bias) require_interval(d.gyro_bias->magnitude, "gyro_bias magnitude", 0);
}

}  // namespace etalon
