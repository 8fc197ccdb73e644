# Cross-checks on two rigid-body engines: the generated law closing the loop on Simbody's and on
# MuJoCo's rigid-body dynamics, against the exact transients and each other.
add_library(etalon_verify
  closed_loop.cpp           # what an engine flies and reports (both engines)
  engine.cpp                # the engines by name
  disturbance.cpp
  simbody_closed_loop.cpp
  mujoco_closed_loop.cpp
  mujoco_model.cpp          # the MJCF of the body, compiled by MuJoCo
  crosscheck.cpp
  engine_agreement.cpp      # two engines' trajectories set side by side
  scenario_crosscheck.cpp   # a scenario's run closed on an engine
  every_engine.cpp          # one case on the runtime loop and every engine
)
etalon_stage_include_root(etalon_verify verify)
# The law and the exact transient it is checked against; not runtime/simulation (the engines are the plant).
target_link_libraries(etalon_verify PUBLIC etalon_flight etalon_design ${Simbody_LIBRARIES})
target_link_libraries(etalon_verify PRIVATE ${MUJOCO_LIBRARY})
# A scenario's run (its RunSpec) closed on an engine; the runtime loop it is set beside.
target_link_libraries(etalon_verify PUBLIC etalon_scenario)
target_include_directories(etalon_verify SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_include_directories(etalon_verify SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
