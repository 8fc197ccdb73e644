# The fuzz test (run_fuzz.sh): mutated scenario files through simulate, crosscheck and design.
add_executable(etalon_scenario_mutator scenario_mutator.cpp)
target_link_libraries(etalon_scenario_mutator PRIVATE nlohmann_json::nlohmann_json)
add_executable(etalon_fuzz_output_check output_check.cpp)
target_link_libraries(etalon_fuzz_output_check PRIVATE nlohmann_json::nlohmann_json)
# Files per CI run (a prefix of the corpus); ETALON_FUZZ_COUNT or ETALON_FUZZ_FULL=1 at test time
# runs more (run_fuzz.sh).
set(ETALON_FUZZ_COUNT 300 CACHE STRING "fuzz corpus files per CTest run")
file(GLOB fuzz_examples ${PROJECT_SOURCE_DIR}/examples/*.json)
file(GLOB fuzz_scenarios ${PROJECT_SOURCE_DIR}/tests/scenarios/*.json)
set(fuzz_sources --primary ${fuzz_examples} --secondary ${fuzz_scenarios})
add_test(NAME scenario_fuzz
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:etalon>
                 $<TARGET_FILE:etalon_scenario_mutator> $<TARGET_FILE:etalon_fuzz_output_check>
                 ${CMAKE_CURRENT_BINARY_DIR}/scenario_fuzz ${ETALON_FUZZ_COUNT} ${fuzz_sources})
set_tests_properties(scenario_fuzz PROPERTIES TIMEOUT 3600 RUN_SERIAL TRUE)
# ... and it can fail: a stand-in etalon breaking each clause of the contract is caught, clause by
# clause, and one refusing every file properly passes.
add_test(NAME scenario_fuzz_detects
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_harness_check.sh $<TARGET_FILE:etalon_scenario_mutator>
                 $<TARGET_FILE:etalon_fuzz_output_check> ${CMAKE_CURRENT_BINARY_DIR}/scenario_fuzz_detects ${fuzz_sources})
