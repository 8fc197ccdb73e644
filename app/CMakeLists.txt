# The etalon command: sits on top of every stage.
add_executable(etalon etalon.cpp)
target_link_libraries(etalon PRIVATE etalon_symbolic etalon_verify CLI11::CLI11 nlohmann_json::nlohmann_json)
# Default root for `etalon generate`: this source tree (override with --root).
target_compile_definitions(etalon PRIVATE ETALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The top of the pipeline sees every stage: app/ here, the others through what it links.
etalon_stage_include_root(etalon app)
target_link_libraries(etalon PRIVATE etalon_simulation)
# etalon design: scalar gains from specifications (sec. 3).
target_sources(etalon PRIVATE design_command.cpp design_scenario.cpp quaternion_design.cpp)
target_link_libraries(etalon PRIVATE etalon_design)
# etalon roots: quaternion gains — roots of (3.9), stability tests, eigenvalues.
target_sources(etalon PRIVATE roots_command.cpp)
# Scenario files: a whole case (docs/scenario.md); etalon simulate and etalon crosscheck SCENARIO.
target_sources(etalon PRIVATE case_scenario.cpp case_run.cpp case_commands.cpp scenario_envelope.cpp input_files.cpp)
# What every verb shares: values echoed on the terminal, output files written as a set.
target_sources(etalon PRIVATE terminal_text.cpp output_files.cpp)
# Progress and logs of long runs on stderr (a terminal only, --quiet, --verbose).
find_package(Threads REQUIRED)
target_sources(etalon PRIVATE progress.cpp)
target_link_libraries(etalon PRIVATE Threads::Threads)
# etalon bench: the figures of bench/ (Google Benchmark), when it is installed.
if(benchmark_FOUND)
  target_sources(etalon PRIVATE bench_command.cpp)
  target_link_libraries(etalon PRIVATE etalon_benchmarks)
  target_compile_definitions(etalon PRIVATE ETALON_HAVE_BENCH=1)
endif()
# etalon report DIR: one HTML page, its plots drawn by gnuplot (found on PATH at run time).
target_sources(etalon PRIVATE report_command.cpp report_directory.cpp gnuplot.cpp)
