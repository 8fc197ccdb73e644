// Writes the probe law's generated kernel and a catalogue of it, `generated/probe_catalogue.hpp`,
// under the directory given — the same generator `etalon generate` runs, on a law that lives in
// tests/ and so never reaches the committed generated/.
#include "symbolic/codegen.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: probe_generate OUTPUT_ROOT\n");
    return 2;
  }
  try {
    std::filesystem::create_directories(std::filesystem::path(argv[1]) / "generated");
    const auto files = etalon::symbolic::generate_files({&etalon::symbolic::find_law("law_99_1")},
                                                        "probe_catalogue");
    for (const auto& f : etalon::symbolic::write_files(argv[1], files)) std::printf("wrote %s\n", f.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "probe_generate: %s\n", e.what());
    return 1;
  }
  return 0;
}
