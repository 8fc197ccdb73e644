# Google Benchmark figures: speed targets are reported here, never asserted in tests.
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE etalon_generated benchmark::benchmark)
etalon_stage_include_root(bench_kernels bench)
