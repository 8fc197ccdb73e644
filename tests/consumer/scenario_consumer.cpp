// A scenario file flown from outside etalon, on the installed etalon::scenario: the run `etalon
// simulate FILE` flies, its figures printed for consumer_check.cmake to set beside the command's JSON.
#include <etalon/runtime/scenario/scenario.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: scenario_consumer SCENARIO\n");
    return 2;
  }
  try {
    const etalon::RunSpec spec = etalon::load_scenario(argv[1]);
    const etalon::FlownRun run = etalon::fly(spec);
    if (run.diverged) {
      std::printf("scenario: %s diverged: %s\n", spec.law_name().c_str(), run.diverged->message.c_str());
      return 1;
    }
    // nlohmann's shortest round-trip form, as `etalon simulate --json` writes the same doubles.
    const nlohmann::json figures = {{"law", spec.law_name()},
                                    {"samples", run.run_samples},
                                    {"final_error_deg", run.final_error_deg},
                                    {"max_torque", run.max_torque},
                                    {"max_mu_error", run.max_mu_error},
                                    {"max_mu_error_time", run.max_mu_error_time}};
    std::printf("scenario: %s\n", figures.dump().c_str());
    return run.passed(spec.mu_tolerance) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario_consumer: %s\n", e.what());
    return 2;
  }
}
