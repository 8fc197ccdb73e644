# Google Benchmark figures: speed targets are reported here, never asserted in tests.
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE etalon_generated benchmark::benchmark)
etalon_stage_include_root(bench_kernels bench)

# GiNaC's unsimplified C output of every law (naive_generate.cpp), written at build time, one
# translation unit per law (the laws of generated/, so a new law gets its file without an edit here).
add_executable(naive_generate naive_generate.cpp)
target_link_libraries(naive_generate PRIVATE etalon_symbolic)
set(naive_dir ${CMAKE_CURRENT_BINARY_DIR}/naive_root/bench_naive)
file(GLOB law_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/law_*.hpp)
list(FILTER law_headers EXCLUDE REGEX "/law_interface\\.hpp$")
set(naive_sources "")
set(naive_ids "")
foreach(h IN LISTS law_headers)
  get_filename_component(id ${h} NAME_WE)
  list(APPEND naive_ids ${id})
  list(APPEND naive_sources ${naive_dir}/naive_${id}.cpp)
endforeach()
add_custom_command(OUTPUT ${naive_dir}/naive_kernels.hpp ${naive_sources}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${naive_dir}
                   COMMAND naive_generate ${naive_dir} ${naive_ids}
                   DEPENDS naive_generate ${law_headers}
                   COMMENT "Writing GiNaC's unsimplified C output of every law (bench)")

# Hand-written Eigen twins of the printed laws (no Google Benchmark: the test links them too).
add_library(etalon_bench_twins STATIC handwritten_laws.cpp)
target_link_libraries(etalon_bench_twins PUBLIC etalon_generated Eigen3::Eigen)
etalon_stage_include_root(etalon_bench_twins bench)
# ... and they agree with the generated kernels (a second implementation of each law).
etalon_test(test_bench_twins SOURCES ${PROJECT_SOURCE_DIR}/tests/test_bench_twins.cpp LIBS etalon_bench_twins)

# The figures of `etalon bench`: kernels (Google Benchmark), front end, simulators.
add_library(etalon_benchmarks STATIC benchmarks.cpp ${naive_dir}/naive_kernels.hpp ${naive_sources})
target_link_libraries(etalon_benchmarks PUBLIC etalon_bench_twins etalon_simulation etalon_campaign etalon_verify
                                       PRIVATE benchmark::benchmark)
etalon_stage_include_root(etalon_benchmarks bench)
target_include_directories(etalon_benchmarks PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/naive_root)
