# Cross-check on Simbody: generated law closing the loop on Simbody's rigid-body dynamics.
add_library(etalon_verify
  disturbance.cpp
  simbody_closed_loop.cpp
  crosscheck.cpp
  scenario_crosscheck.cpp   # a scenario's run closed on Simbody
)
etalon_stage_include_root(etalon_verify verify)
# The law and the exact transient it is checked against; not runtime/simulation (Simbody is the plant).
target_link_libraries(etalon_verify PUBLIC etalon_flight etalon_design ${Simbody_LIBRARIES})
# A scenario's run (its RunSpec) closed on Simbody; the runtime loop it is set beside.
target_link_libraries(etalon_verify PUBLIC etalon_scenario)
target_include_directories(etalon_verify SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
