#include "etalon/runtime/campaign/campaign.hpp"

#include "etalon/runtime/campaign/dispersion.hpp"

#include "etalon/generated/law_interface.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/fly.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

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
  // Every registered dispersion's draw into the run (dispersion.hpp), the body first, then the
  // program built on it, the start on that program, the gains.
  for (const Dispersion* d : dispersions_by_apply()) d->apply(campaign, law, draw, run);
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
  require_positive(c.criteria.final_error_deg, "criteria final_error_deg");
  require_positive(c.criteria.final_rate_error, "criteria final_rate_error");
  require_positive(c.criteria.settle_deg, "criteria settle_deg");
  for (const Dispersion* d : registered_dispersions()) d->require_valid(c);
}

}  // namespace etalon
