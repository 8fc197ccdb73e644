# runtime/ is five libraries, by what a user links: flight; simulation and design, both on flight only;
# scenario on those two; campaign (and its MPI front end) on scenario. Each sees generated/ and the
# runtime dirs it is built on, never a sibling (cmake/etalon_stage.cmake).

# A classical baseline is one file in flight/baselines/, a campaign's dispersion one file in
# campaign/dispersions/, each found here without an edit (CONFIGURE_DEPENDS re-globs when a file is
# added). Its ETALON_REGISTER_BASELINE (ETALON_REGISTER_DISPERSION) defines the anchor
# etalon::<kind>_anchor::<file stem>; etalon_registry_anchors writes, at configure time, a source
# whose etalon::link_registered_<kind>s() references every anchor, called from the registry
# (baseline.cpp, dispersion.cpp), so a static library links every registration. It sets
# <kind>_files (the registered files) and <kind>_anchors (the written source).
function(etalon_registry_anchors dir kind)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  set(declarations "")
  set(calls "")
  foreach(file IN LISTS files)
    get_filename_component(id ${file} NAME_WE)
    string(APPEND declarations "void ${id}();\n")
    string(APPEND calls "  ${kind}_anchor::${id}();\n")
  endforeach()
  set(anchors ${CMAKE_CURRENT_BINARY_DIR}/${kind}_anchors.cpp)
  file(CONFIGURE OUTPUT ${anchors} CONTENT "// Written by runtime/CMakeLists.txt: every file of runtime/${dir}/.
namespace etalon::${kind}_anchor {
${declarations}}
namespace etalon {
void link_registered_${kind}s();
void link_registered_${kind}s() {
${calls}}
}  // namespace etalon
")
  set(${kind}_files ${files} PARENT_SCOPE)
  set(${kind}_anchors ${anchors} PARENT_SCOPE)
endfunction()
etalon_registry_anchors(flight/baselines baseline)
etalon_registry_anchors(campaign/dispersions dispersion)

# Flight library: Eigen only, law math from generated/. No GiNaC, no simulator, no Boost.
add_library(etalon_flight
  # sources are listed here, one concept per file
  flight/require.cpp             # input checks with messages naming the bad value
  flight/quaternion.cpp          # Eigen <-> scalar-first arrays, unit check, exact exponential
  flight/scalar_gains.cpp        # p0, q0 and the regime (3.1)/(3.3)/(3.5)
  flight/inertia_tensor.cpp      # validated symmetric positive-definite J
  flight/program_motion.cpp      # program sample, interface, rest program
  flight/coning_program.cpp      # closed-form time-varying program satisfying (4.1)
  flight/tracking_program.cpp    # sec. 4: a streamed moving object, consistent interpolation
  flight/kepler_orbit.cpp        # elliptic orbit, true anomaly through Kepler's equation
  flight/orbital_frame_program.cpp  # sec. 4: the orbital frame on an elliptic orbit
  flight/gravity_gradient.cpp    # gravity-gradient torque M_X on that orbit
  flight/euler_rotation_program.cpp  # (4.2)-(4.3): plane Euler rotation to a final state
  flight/reference_program.cpp   # (4.4), (4.5): reference program motions, two-point problem
  flight/law_gains.cpp           # gains of any structure, packed for the generated kernels
  flight/law.cpp                 # a law of the generated catalogue: lookup, checked evaluation, error variable
  flight/kernel_lanes.cpp        # the generated kernels over lanes of instants, dispatched to the widest SIMD set
  flight/reference_form.cpp      # the law's reference form as x' = A x, its stability (matrix, quaternion gains)
  flight/onboard_controller.cpp  # sec. 5 algorithm at a finite rate
  flight/baseline.cpp            # the classical baselines' interface and registry
  flight/baseline_law.cpp        # a registered baseline with its state (hysteretic sign)
  ${baseline_files} ${baseline_anchors}
  # header only: body_state.hpp (λ, ω_X), external_torque.hpp (model of M_X the law compensates),
  # hermite_interpolation.hpp (the stream's and the two-point problems' interpolants)
)
etalon_stage_include_root(etalon_flight runtime/flight)
target_link_libraries(etalon_flight PUBLIC etalon_generated Eigen3::Eigen)
# xsimd's headers only (its target also names xtl, which the lanes do not use).
target_include_directories(etalon_flight SYSTEM PRIVATE $<BUILD_INTERFACE:$<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>>)
# One translation unit per x86 instruction set, <stem>_<set>.cpp of `target`, compiled for that set
# only and without fused multiply–adds: a lane rounds as the scalar code does.
function(etalon_lane_units target stem)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    foreach(set_flags "sse2;-msse2" "avx2;-mavx2" "avx512f;-mavx512f")
      list(GET set_flags 0 set)
      list(GET set_flags 1 flag)
      target_sources(${target} PRIVATE ${stem}_${set}.cpp)
      set_source_files_properties(${stem}_${set}.cpp PROPERTIES COMPILE_OPTIONS "${flag};-ffp-contract=off")
    endforeach()
    target_compile_definitions(${target} PRIVATE ETALON_X86_LANES=1)
  endif()
endfunction()
# The batch kernels per set (kernel_lanes_batch.hpp).
etalon_lane_units(etalon_flight flight/kernel_lanes)

# Simulation: the plant and the closed loops around it (Boost.Odeint). Built on flight only.
add_library(etalon_simulation
  simulation/rigid_body.cpp      # kinematics (5.1) and Euler's equations of the plant
  simulation/actuator.cpp        # torque limits (box, norm) and rate limits of the actuators
  simulation/gyro_sensor.cpp     # gyro errors: noise, bias, bias random walk, scale factor
  simulation/attitude_sensor.cpp # attitude measurements with noise, the controller's fixes
  simulation/closed_loop.cpp     # continuous closed-loop simulation (Odeint), limits' switches as events
  simulation/dense_figure.cpp    # a run's extrema and crossings on the loops' continuous extension
  simulation/plant_step.cpp      # the sampled loop's plant over one held-torque interval
  simulation/onboard_loop.cpp    # sampled closed-loop simulation of the controller
  simulation/baseline_loop.cpp   # the classical baselines flown on the same plant
  simulation/loop_lanes.cpp      # the loops' rates and stage sums over lockstep lanes
  simulation/lockstep.cpp        # a lockstep group's steps, each kind to its loop
  # header only: simulation.hpp (what both loops share), loop_divergence.hpp (a run that left the
  # finite numbers), odeint.hpp (Boost.Odeint, warnings off)
)
etalon_stage_include_root(etalon_simulation runtime/simulation)
target_link_libraries(etalon_simulation PUBLIC etalon_flight PRIVATE Boost::headers)
target_include_directories(etalon_simulation SYSTEM PRIVATE $<BUILD_INTERFACE:$<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>>)
# The continuous loop's lanes per set (loop_lanes_batch.hpp), and their scalar fallback likewise
# without contraction.
etalon_lane_units(etalon_simulation simulation/loop_lanes)
set_source_files_properties(simulation/loop_lanes.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# Design (sec. 3): exact transients, quaternion gains, gain design from specifications. Built on
# flight only, never on the simulators (Boost.Math for roots and minima, Boost.Odeint for the
# first-order deviation's forced reference form).
add_library(etalon_design
  design/exact_transient.cpp       # (3.1)-(3.7): scalar transient and its start constants
  design/quaternion_roots.cpp      # roots of (3.9) by (3.10)-(3.13) in the canonical axes
  design/quaternion_transient.cpp  # (3.8) and the repeated-root form, quaternion gains
  design/stability.cpp             # the three stability tests of sec. 3.2, the 8x8 form of (1.11)
  design/modal_design.cpp          # gains from chosen quaternion roots / matrix-form eigenvalues
  design/gain_design.cpp           # p0, q0 from zeta/omega_n, settling time and overshoot (exact transient)
  design/transient_peaks.cpp       # peak rate error, |eps_X|, |U_X| along the exact transient
  design/limit_design.cpp          # fastest settling within peak limits
  design/torque_bounded_gains.cpp  # quaternion gains of chosen roots, slowed to a torque limit
  design/small_angle_prediction.cpp  # a classical baseline's linearized transient
  design/settling_time.cpp         # settling time of a predicted error angle, phi of a reference-form variable
  design/first_order_deviation.cpp # an imperfect loop's first-order deviation from its reference form (Odeint)
)
etalon_stage_include_root(etalon_design runtime/design)
target_link_libraries(etalon_design PUBLIC etalon_flight PRIVATE Boost::headers)

# Scenarios (docs/scenario.md): one run as a value (the law or baseline, gains, body, start, program,
# controller, plant imperfections, duration, outputs), read from a scenario file within one envelope
# and flown by the simulation loops against the law's exact transient. Built on simulation and
# design; JSON by nlohmann-json.
add_library(etalon_scenario
  scenario/echoed_text.cpp        # user strings in messages: escaped, shortened
  scenario/input_files.cpp        # input files checked before they are read, bounded JSON
  scenario/json_document.cpp      # JSON documents by SAX: duplicate keys refused with their places
  scenario/scenario_envelope.cpp  # the envelope of a scenario's values, a run's work budget
  scenario/design_scenario.cpp    # the design keys of a scenario file
  scenario/case_scenario.cpp      # a whole run from a scenario file
  scenario/run_figures.cpp        # a run's figures from its continuous solution
  scenario/fly.cpp                # one run flown, its samples and figures
  scenario/flight_record.cpp      # a flown run as its outputs give it: sample columns, the JSON record
  scenario/scenario.cpp           # load_scenario: a scenario file as its RunSpec
)
etalon_stage_include_root(etalon_scenario runtime/scenario)
target_link_libraries(etalon_scenario PUBLIC etalon_simulation etalon_design nlohmann_json::nlohmann_json)

# Monte Carlo campaigns: dispersed runs of the simulation loops, reduced to per-run figures and a
# summary with its confidence statement; the runs spread over threads with oneTBB. Built on flight,
# simulation and design (the exact transient each run is measured against).
add_library(etalon_campaign
  campaign/random_stream.cpp      # per-parameter streams keyed by (seed, name, run)
  campaign/dispersion.cpp         # a dispersion's interface and registry, the dry run's columns
  campaign/dispersions.cpp        # what a campaign disperses, one run's draws
  ${dispersion_files} ${dispersion_anchors}
  campaign/campaign.cpp           # the campaign, a run built from its draws
  campaign/run_outcome.cpp        # one run flown and reduced to its figures
  campaign/campaign_file.cpp      # a campaign file: a scenario file plus laws, dispersions, criteria
  campaign/campaign_runner.cpp    # the runs over threads (oneTBB)
  campaign/lockstep_group.cpp     # runs in lockstep (Boost.Context fibers): the continuous loop's lanes
  campaign/campaign_summary.cpp   # percentiles, worst runs, phi0 bins, the confidence statement
  campaign/law_tally.cpp          # the mergeable part of a law's summary: counts, bins, worst runs
  campaign/exact_percentiles.cpp  # exact percentiles of values read again (radix selection)
  campaign/controller_rate.cpp    # the controller rate a case needs for a deviation tolerance
)
etalon_stage_include_root(etalon_campaign runtime/campaign)
target_link_libraries(etalon_campaign PUBLIC etalon_scenario TBB::tbb PRIVATE Boost::headers Boost::context)

# A campaign on disk: per-run tables in HDF5 (libhdf5), shards whole or absent, their exact merge,
# the campaign's identity (SHA-256, OpenSSL's libcrypto) and the summary's JSON.
add_library(etalon_campaign_store
  campaign/run_table.cpp          # the per-run table of each law, an HDF5 file
  campaign/campaign_record.cpp    # the campaign's header, identity and summary JSON
  campaign/campaign_shard.cpp     # a shard: runs first ... first + count - 1 flown and kept
  campaign/campaign_merge.cpp     # shards merged into the one-process summary
  campaign/scratch_directory.cpp  # a private directory for one process's shard, removed after
)
etalon_stage_include_root(etalon_campaign_store runtime/campaign)
target_link_libraries(etalon_campaign_store PUBLIC etalon_campaign PRIVATE PkgConfig::HDF5 OpenSSL::Crypto TBB::tbb)
# The version a shard records: the project's and the source revision, read once at configure time.
execute_process(COMMAND git describe --always --dirty --abbrev=12 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE etalon_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_status)
if(NOT git_status EQUAL 0 OR etalon_revision STREQUAL "")
  set(etalon_revision unknown)
endif()
set_source_files_properties(campaign/campaign_record.cpp PROPERTIES
  COMPILE_DEFINITIONS "ETALON_VERSION=\"${PROJECT_VERSION}+${etalon_revision}\"")

# The same campaign over MPI ranks (Open MPI's C API): rank 0 receives the runs block by block.
add_library(etalon_campaign_mpi campaign/distributed_campaign.cpp)
etalon_stage_include_root(etalon_campaign_mpi runtime/campaign)
target_link_libraries(etalon_campaign_mpi PUBLIC etalon_campaign_store PRIVATE MPI::MPI_CXX)
