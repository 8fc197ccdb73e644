# Cross-check on Simbody: generated law closing the loop on Simbody's rigid-body dynamics.
add_library(etalon_verify
  disturbance.cpp
  simbody_closed_loop.cpp
  crosscheck.cpp
)
target_include_directories(etalon_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(etalon_verify PUBLIC etalon_runtime ${Simbody_LIBRARIES})
target_include_directories(etalon_verify SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
