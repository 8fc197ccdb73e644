// Evaluation time of the generated law kernels, with their operation counts as counters.
// Target for (5.7)-(5.12): at most 220 operations (a careful hand-written kernel ~200).
//   build/bench/bench_kernels   (each kernel of generated/catalogue.hpp, called through its pointer)
#include "etalon/generated/catalogue.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

void run(benchmark::State& state, const etalon::generated::LawEntry& law) {
  const double a = std::sqrt(0.5);
  etalon::generated::LawInputs in{{a, a, 0, 0}, {0.1, -0.2, 0.05}, {0.5, 0.5, 0.5, 0.5},
                                  {0.01, 0.02, -0.03}, {1e-3, 0, -2e-3},
                                  {12, 9, 7, -1.5, 0.8, -0.6}, {0.01, -0.02, 0.005}};
  // Gains 1, 0.25 and their like for every structure; s = 1, ω0 = 0.
  double gains[etalon::generated::max_gains];
  for (int i = 0; i < law.gain_count; ++i) gains[i] = i % 2 ? 0.25 : 1.0;
  const double states[etalon::generated::max_states] = {1.0, 0.0};
  etalon::generated::LawOutputs out{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    law.kernel(in, gains, states, &out);
    benchmark::DoNotOptimize(out);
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
