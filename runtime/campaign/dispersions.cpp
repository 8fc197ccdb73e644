#include "etalon/runtime/campaign/dispersions.hpp"

#include "etalon/runtime/campaign/dispersion.hpp"

namespace etalon {

// Each dispersion draws from its own streams (runtime/campaign/dispersions/<key>.cpp), so the order
// of the registry changes no value.
RunDraw draw_run(std::uint64_t seed, std::uint64_t run, const Dispersions& dispersions,
                 const NominalRun& nominal) {
  RunDraw d;
  d.run = run;
  d.attitude_error = nominal.attitude_error;
  d.rate_error = nominal.rate_error;
  d.inertia = nominal.inertia.matrix();
  d.gain_factors.fill(1.0);
  for (const Dispersion* x : registered_dispersions()) x->draw(seed, run, dispersions, nominal, d);
  return d;
}

}  // namespace etalon
