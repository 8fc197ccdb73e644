# The etalon command: sits on top of every stage; argument parsing and printing only. app/ by
# concern: verbs/ (one file per verb, <verb>_command.cpp), cli/ (what every verb shares: exit
# statuses, outputs as a set, progress).
add_executable(etalon etalon.cpp)
target_link_libraries(etalon PRIVATE etalon_symbolic etalon_verify CLI11::CLI11 nlohmann_json::nlohmann_json)
# Default root for `etalon generate`: this source tree (override with --root).
# On etalon.cpp alone: the other sources compile alike in every build tree (ccache shares them).
set_property(SOURCE etalon.cpp APPEND PROPERTY COMPILE_DEFINITIONS ETALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The top of the pipeline sees every stage: app/ here, the others through what it links.
etalon_stage_include_root(etalon app)
target_link_libraries(etalon PRIVATE etalon_simulation)
# etalon verify, program-equations, generate: the proofs, sec. 4 against (4.1), generated/.
target_sources(etalon PRIVATE verbs/verify_command.cpp verbs/program_equations_command.cpp verbs/generate_command.cpp)
# etalon crosscheck: the built-in cases on Simbody, MuJoCo or both (a scenario file's case:
# verbs/case_commands.cpp), their table and JSON.
target_sources(etalon PRIVATE verbs/crosscheck_command.cpp verbs/crosscheck_output.cpp)
# etalon design: scalar gains from specifications (sec. 3).
target_sources(etalon PRIVATE verbs/design_command.cpp verbs/design_report.cpp verbs/quaternion_design.cpp)
target_link_libraries(etalon PRIVATE etalon_design)
# etalon errata: the printed formulas against the derivation; --latex/--markdown: as documents
# (symbolic/errata_document.hpp).
target_sources(etalon PRIVATE verbs/errata_command.cpp)
# etalon trace: each numbered equation to its code, check, kernel, runtime entry and tests.
target_sources(etalon PRIVATE verbs/trace_command.cpp)
target_link_libraries(etalon PRIVATE etalon_traceability)
# etalon roots: quaternion gains — roots of (3.9), stability tests, eigenvalues.
target_sources(etalon PRIVATE verbs/roots_command.cpp)
# etalon baselines: the classical baselines of the registry (runtime/flight/baselines/).
target_sources(etalon PRIVATE verbs/baselines_command.cpp)
# Scenario files: a whole case (docs/scenario.md); etalon simulate and etalon crosscheck SCENARIO.
target_sources(etalon PRIVATE verbs/case_commands.cpp)
# What every verb shares: values echoed on the terminal, output files written as a set.
target_sources(etalon PRIVATE cli/output_files.cpp)
# Progress and logs of long runs on stderr (a terminal only, --quiet, --verbose).
find_package(Threads REQUIRED)
target_sources(etalon PRIVATE cli/progress.cpp)
target_link_libraries(etalon PRIVATE Threads::Threads)
# etalon bench: the figures of bench/ (Google Benchmark), when it is installed.
if(benchmark_FOUND)
  target_sources(etalon PRIVATE verbs/bench_command.cpp)
  target_link_libraries(etalon PRIVATE etalon_benchmarks)
  set_property(SOURCE etalon.cpp APPEND PROPERTY COMPILE_DEFINITIONS ETALON_HAVE_BENCH=1)
endif()
# etalon report DIR: the report's page (report/, etalon_report), its directory published whole.
target_sources(etalon PRIVATE verbs/report_command.cpp verbs/report_publish.cpp)
target_link_libraries(etalon PRIVATE etalon_report)
# etalon montecarlo CAMPAIGN: dispersed runs over threads and MPI ranks (runtime/campaign/).
target_sources(etalon PRIVATE verbs/montecarlo_command.cpp)
target_link_libraries(etalon PRIVATE etalon_campaign_mpi)
