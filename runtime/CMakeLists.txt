# Flight library: Eigen only, law math from generated/. No GiNaC, no simulator.
add_library(etalon_runtime
  # sources are listed here, one concept per file
)
target_include_directories(etalon_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(etalon_runtime PUBLIC etalon_generated Eigen3::Eigen)
