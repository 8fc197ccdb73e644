// Evaluation time of the generated law kernels, with their operation counts as counters.
// Issue 2's target for (5.7)-(5.12): at most 220 operations (a careful hand-written kernel ~200).
//   build/bench/bench_kernels   (each kernel of generated/catalogue.hpp, called through its pointer)
#include "generated/catalogue.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

void run(benchmark::State& state, const etalon::generated::LawEntry& law) {
  const double a = std::sqrt(0.5);
  double lambda[4] = {a, a, 0, 0}, lambda_p[4] = {0.5, 0.5, 0.5, 0.5};
  double omega[3] = {0.1, -0.2, 0.05}, omega_z[3] = {0.01, 0.02, -0.03}, eps_z[3] = {1e-3, 0, -2e-3};
  const double J[6] = {12, 9, 7, -1.5, 0.8, -0.6}, M[3] = {0.01, -0.02, 0.005};
  double eps[3], torque[3], aux[2];
  double s = 1.0, omega0 = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lambda);
    law.kernel(lambda, omega, lambda_p, omega_z, eps_z, s, omega0, 1.0, 0.25, J, M, eps, torque, aux);
    benchmark::DoNotOptimize(torque);
    benchmark::DoNotOptimize(aux);
    benchmark::ClobberMemory();
  }
  state.counters["operations"] = law.operations;
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& law : etalon::generated::catalogue)
    benchmark::RegisterBenchmark(law.id, run, law);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
