# Committed output of `etalon generate`; never edit by hand.
add_library(etalon_generated INTERFACE)
target_include_directories(etalon_generated INTERFACE ${PROJECT_SOURCE_DIR})
