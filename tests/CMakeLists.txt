# Boost.Test suites; one executable per concern so a failure names its stage.
function(etalon_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  etalon_stage_include_root(${name} tests)  # tests/ and what it links
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# symbolic/ and generated/
etalon_test(test_symbolic_quaternion SOURCES test_symbolic_quaternion.cpp LIBS etalon_symbolic)
etalon_test(test_symbolic_prover SOURCES test_symbolic_prover.cpp LIBS etalon_symbolic)
etalon_test(test_symbolic_codegen SOURCES test_symbolic_codegen.cpp LIBS etalon_symbolic)
etalon_test(test_symbolic_catalogue SOURCES test_symbolic_catalogue.cpp LIBS etalon_symbolic)
etalon_test(test_symbolic_catalogue_rules SOURCES test_symbolic_catalogue_rules.cpp LIBS etalon_symbolic)
etalon_test(test_symbolic_vector_laws SOURCES test_symbolic_vector_laws.cpp LIBS etalon_symbolic)
# The errata's formulas as LaTeX with the paper's symbols.
etalon_test(test_symbolic_latex_form SOURCES test_symbolic_latex_form.cpp LIBS etalon_symbolic)
# The errata's printed, derived and corrected formulas against the paper's, written out by hand.
etalon_test(test_symbolic_errata_forms SOURCES test_symbolic_errata_forms.cpp LIBS etalon_symbolic)
etalon_test(test_generated_kernels SOURCES test_generated_kernels.cpp LIBS etalon_symbolic etalon_generated Eigen3::Eigen)
# The committed generated/ is what the generator produces now.
add_test(NAME generated_is_fresh COMMAND etalon generate --check --root ${PROJECT_SOURCE_DIR})
# The committed errata documents (docs/errata.tex, docs/errata.md) are what `etalon errata` writes
# now; the LaTeX one compiles with pdflatex (skipped, visibly, where texlive is absent).
add_test(NAME cli_errata_documents_fresh
         COMMAND etalon errata --check --latex ${PROJECT_SOURCE_DIR}/docs/errata.tex
                 --markdown ${PROJECT_SOURCE_DIR}/docs/errata.md)
add_test(NAME cli_errata_pdflatex COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/errata_pdflatex.sh $<TARGET_FILE:etalon>
                                          ${CMAKE_CURRENT_BINARY_DIR}/errata_pdflatex)
set_tests_properties(cli_errata_pdflatex PROPERTIES SKIP_RETURN_CODE 77)
# The traceability matrix: the committed docs/traceability.md is what `etalon trace` writes now.
add_test(NAME cli_traceability_fresh COMMAND etalon trace --check --markdown ${PROJECT_SOURCE_DIR}/docs/traceability.md)

# The etalon command end to end: exit status, output and JSON (etalon_cli_check.cmake).
function(etalon_cli name expect_rc)
  cmake_parse_arguments(C "STDERR_EMPTY" "OUTPUT;REJECT_OUTPUT;JSON_CHECKS;ABSENT" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${C_ARGS}")
  set(defs "-DETALON=$<TARGET_FILE:etalon>" "-DARGS=${args}" "-DEXPECT_RC=${expect_rc}")
  if(C_OUTPUT)
    list(APPEND defs "-DEXPECT_OUTPUT=${C_OUTPUT}")
  endif()
  if(C_REJECT_OUTPUT)
    list(APPEND defs "-DREJECT_OUTPUT=${C_REJECT_OUTPUT}")
  endif()
  if(C_ABSENT)
    list(APPEND defs "-DABSENT=${C_ABSENT}")
  endif()
  if(C_STDERR_EMPTY)
    list(APPEND defs "-DSTDERR_EMPTY=ON")
  endif()
  if(C_JSON_CHECKS)
    list(APPEND defs "-DJSON=${CMAKE_CURRENT_BINARY_DIR}/cli_${name}.json" "-DJSON_CHECKS=${C_JSON_CHECKS}")
  endif()
  add_test(NAME cli_${name}
           COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/etalon_cli_check.cmake)
endfunction()
etalon_cli(verify 0 ARGS verify --witness-points 4 OUTPUT "every law proved"
  JSON_CHECKS "laws/*/proved=ON|laws/*/euler_gives_eps=ON|laws/*/anchors_hold=ON|laws/*/coordinates_round_trip=ON|laws/*/witness_points=4|laws/*/witness_nonzero=0|laws/*/derivation_equals_printed=ON|laws/*/seconds=number|laws/*/lemmas/0/holds=ON|laws/*/lemmas/1/holds=ON|laws/?/id=law_5_1_5_6|laws/?/reference_form=(1.3)|laws/?/id=law_5_7_5_12|laws/?/reference_form=(1.4)")
etalon_cli(verify_by_equations 0 ARGS verify --law "(5.7)-(5.12)" --witness-points 2
  JSON_CHECKS "laws/0/id=law_5_7_5_12|laws/0/error_variable=N_star|laws/0/gain_structure=scalar|laws/0/states=s_omega0|laws/0/proved=ON")
etalon_cli(verify_unknown_law 2 ARGS verify --law "(9.9)" OUTPUT "unknown law '\\(9.9\\)' \\(the catalogue has law_")
etalon_cli(verify_bad_witness_points 2 ARGS verify --witness-points 0 OUTPUT "--witness-points: Value 0 not in range 1 to 100000")
# The errata table: the paper's findings by row (the operand order of (1.8), the missing -omega0 term
# of (2.15), (2.16), the last term of (2.13)), not-self-contained rows, and the lemmas.
etalon_cli(errata 0 ARGS errata OUTPUT "corrected: \\(2.15\\), with -omega0 delta omega_xi \\(agrees\\)"
  JSON_CHECKS "table/?/equation=(1.16)|table/?/equation=(2.28)|table/?/equation=(5.16)|table/?/status=not self-contained|table/?/corrected=(2.15), with -omega0 delta omega_xi|table/?/corrected=(2.16), with -omega0 Delta omega_X|table/?/corrected=mu*'' + mu*' o p* + mu* o q* = 0 (operand order of (1.4))")
# etalon trace: a row for each section's first and last equation, every row implemented somewhere,
# the kernels counted; it exits 1 itself when a law's equation has no test or a file is missing.
etalon_cli(trace 0 ARGS trace OUTPUT "trace: [0-9]+ equations, [0-9]+ with no test"
  JSON_CHECKS "rows/?/equation=(1.1)|rows/?/equation=(1.16)|rows/?/equation=(2.1)|rows/?/equation=(2.28)|rows/?/equation=(4.1)|rows/?/equation=(4.5)|rows/?/equation=(5.1)|rows/?/equation=(5.16)|rows/*/implemented/0/line=number|rows/?/kernels/0/operations=number|rows/?/status=differs|rows/?/runtime/0/entry=Law::find(\"law_5_7_5_12\")")
etalon_cli(errata_check_without_documents 2 ARGS errata --check OUTPUT "errata --check: name the documents to check")
etalon_cli(trace_bad_root 2 ARGS trace --root /nonexistent OUTPUT "--root '/nonexistent' has no symbolic/ and tests/")
etalon_cli(generate_bad_root 2 ARGS generate --check --root /nonexistent OUTPUT "--root '/nonexistent'")
# Every built-in case for 300 s on the runtime loop, Simbody and MuJoCo: each against the exact
# transient, Simbody against MuJoCo (about 80 s).
etalon_cli(crosscheck 0 ARGS crosscheck --engine all --csv ${CMAKE_CURRENT_BINARY_DIR}/crosscheck_csv
  OUTPUT "every case within tolerance on the runtime loop, Simbody and MuJoCo"
  JSON_CHECKS "engine=all|cases/*/status=ok|cases/*/runtime/status=ok|cases/*/runtime/max_mu_error=number|cases/*/simbody/engine=simbody|cases/*/simbody/status=ok|cases/*/simbody/steps=number|cases/*/mujoco/engine=mujoco|cases/*/mujoco/status=ok|cases/?/mujoco/integrator=RK4, h = 0.001 s|cases/*/mujoco/steps=number|cases/*/simbody_vs_mujoco/status=ok|cases/*/simbody_vs_mujoco/rows=301|cases/*/simbody_vs_mujoco/max_rate_difference=number|cases/*/duration_s=300.0|cases/*/tolerance=number|cases/?/law=law_5_1_5_6|cases/?/law=law_5_7_5_12|cases/?/equations=(5.7)-(5.12)|cases/?/regime=underdamped|cases/?/regime=critical|cases/?/regime=overdamped")
# One engine: Simbody by default (the JSON as before, with "engine"), MuJoCo on request.
etalon_cli(crosscheck_simbody_default 0 ARGS crosscheck --law "(5.1)-(5.6)" --duration 20
  OUTPUT "every case within tolerance on Simbody"
  JSON_CHECKS "engine=simbody|cases/*/engine=simbody|cases/*/integrator=RungeKuttaMerson|cases/*/max_mu_error=number|cases/*/steps=number|cases/*/wall_s=number")
etalon_cli(crosscheck_mujoco 0 ARGS crosscheck --engine mujoco --law "(5.7)-(5.12)" --law "(2.17)" --duration 30
  OUTPUT "every case within tolerance on MuJoCo"
  JSON_CHECKS "engine=mujoco|cases/*/engine=mujoco|cases/*/integrator=RK4, h = 0.001 s|cases/*/steps=30000|cases/*/status=ok|cases/?/regime=complex-roots")
etalon_cli(crosscheck_bad_engine 2 ARGS crosscheck --engine bullet OUTPUT "--engine: bullet not in \\{simbody,mujoco,all\\}")
etalon_cli(crosscheck_bad_duration 2 ARGS crosscheck --duration -5 OUTPUT "--duration: must be a finite number in \\(0, 1e\\+07. s, got '-5'")
etalon_test(test_verify_simbody SOURCES test_verify_simbody.cpp LIBS etalon_verify)
# MuJoCo beside Simbody: its conventions, its own error, every built-in case and the negative controls.
etalon_test(test_verify_mujoco SOURCES test_verify_mujoco.cpp LIBS etalon_verify ${MUJOCO_LIBRARY})
etalon_test(test_symbolic_quaternion_gain_laws SOURCES test_symbolic_quaternion_gain_laws.cpp LIBS etalon_symbolic)
etalon_test(test_runtime_gains_inertia SOURCES test_runtime_gains_inertia.cpp LIBS etalon_flight)
etalon_test(test_runtime_quaternion SOURCES test_runtime_quaternion.cpp LIBS etalon_flight)
etalon_test(test_runtime_program SOURCES test_runtime_program.cpp LIBS etalon_flight)
etalon_test(test_runtime_transient SOURCES test_runtime_transient.cpp LIBS etalon_design etalon_simulation)
etalon_test(test_runtime_law_kernel SOURCES test_runtime_law_kernel.cpp LIBS etalon_simulation)
etalon_test(test_runtime_closed_loop SOURCES test_runtime_closed_loop.cpp LIBS etalon_simulation etalon_design)
etalon_test(test_runtime_onboard SOURCES test_runtime_onboard.cpp LIBS etalon_simulation)
# Attitude fixes, the gyro-bias estimate and the external-estimate mode of the onboard controller.
etalon_test(test_runtime_onboard_fixes SOURCES test_runtime_onboard_fixes.cpp LIBS etalon_simulation)
etalon_test(test_runtime_campaign SOURCES test_runtime_campaign.cpp LIBS etalon_campaign_mpi)
etalon_test(test_runtime_lockstep SOURCES test_runtime_lockstep.cpp LIBS etalon_campaign)
# A campaign on disk: exact percentiles, mergeable tallies, run tables, shards merged against the
# campaign summarized in memory, the refusals of shards missing, doubled or of another campaign.
etalon_test(test_runtime_campaign_store SOURCES test_runtime_campaign_store.cpp LIBS etalon_campaign_store)
target_compile_definitions(test_runtime_campaign_store PRIVATE ETALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A dispersion is one descriptor: the registry's six, and one registered in the test's own file
# reaching the parse, the draw, the run and the dry run; docs/campaign.md's table names them all.
etalon_test(test_runtime_dispersion_registry SOURCES test_runtime_dispersion_registry.cpp LIBS etalon_campaign)
target_compile_definitions(test_runtime_dispersion_registry PRIVATE ETALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The confidence statements as printed: lower bounds rounded down, against the exact bounds.
etalon_test(test_runtime_confidence_text SOURCES test_runtime_confidence_text.cpp LIBS etalon_campaign)
etalon_test(test_runtime_plant_truth SOURCES test_runtime_plant_truth.cpp LIBS etalon_simulation)
# The realism layer against independent oracles: angular momentum, the clipped single-axis ODE with
# its switches located, the box and rate limits step by step, an inertia error to first order.
etalon_test(test_runtime_realism_oracles SOURCES test_runtime_realism_oracles.cpp LIBS etalon_simulation)
# A sensor is one class behind its interface, reaching a run flown by fly().
etalon_test(test_runtime_sensor_model SOURCES test_runtime_sensor_model.cpp LIBS etalon_scenario)
# The generated kernels over SIMD lanes (runtime/flight/kernel_lanes.hpp) equal the double kernels to
# the bit, for every law and instruction set that runs here.
etalon_test(test_runtime_kernel_lanes SOURCES test_runtime_kernel_lanes.cpp LIBS etalon_flight)
# The first-order deviation from the reference form (runtime/design/first_order_deviation.hpp): a
# hand-derived one-axis inertia error, and the loops at small inertia errors, rates and gyro biases.
etalon_test(test_runtime_first_order_deviation SOURCES test_runtime_first_order_deviation.cpp
            LIBS etalon_simulation etalon_design)
etalon_test(test_runtime_baseline_law SOURCES test_runtime_baseline_law.cpp LIBS etalon_simulation)
etalon_test(test_runtime_baseline_loop SOURCES test_runtime_baseline_loop.cpp LIBS etalon_simulation etalon_design)
# The plant step against a 1e-13 integration; fly_onboard: observer, gyro model.
etalon_test(test_runtime_onboard_plant SOURCES test_runtime_onboard_plant.cpp LIBS etalon_simulation)
etalon_test(test_runtime_onboard_flight SOURCES test_runtime_onboard_flight.cpp LIBS etalon_simulation)
etalon_test(test_runtime_onboard_mid SOURCES test_runtime_onboard_mid.cpp LIBS etalon_simulation)
etalon_test(test_runtime_onboard_fuzz SOURCES test_runtime_onboard_fuzz.cpp LIBS etalon_flight)
etalon_test(test_verify_simbody_hemisphere SOURCES test_verify_simbody_hemisphere.cpp LIBS etalon_verify etalon_simulation)
# Gains from specifications (sec. 3): damping/settling/overshoot, exact peaks, limit design.
etalon_test(test_runtime_gain_design SOURCES test_runtime_gain_design.cpp LIBS etalon_design etalon_simulation)
etalon_test(test_runtime_transient_peaks SOURCES test_runtime_transient_peaks.cpp LIBS etalon_design etalon_simulation)
etalon_test(test_runtime_gain_design_limits SOURCES test_runtime_gain_design_limits.cpp LIBS etalon_design etalon_simulation)
# `etalon design` end to end: exit status, report and JSON file.
function(etalon_design_cli name expect_rc)
  cmake_parse_arguments(D "" "OUTPUT;JSON_CHECKS" "ARGS" ${ARGN})
  etalon_cli(design_${name} ${expect_rc} ARGS design ${D_ARGS} OUTPUT "${D_OUTPUT}"
             JSON_CHECKS "${D_JSON_CHECKS}")
endfunction()
# Quaternion gains for (2.17), (2.22)+(2.23) from two roots of (3.9): the roots come back, the tests agree.
etalon_design_cli(quaternion_roots 0 ARGS --z1=-0.45,0.30,-0.20,0.10 --z2=-0.70,-0.15,0.25,0.35
  OUTPUT "stable quaternion gains"
  JSON_CHECKS "mode=quaternion_roots|p/0=number|q/3=number|stable=ON|tests/roots=ON|tests/routh_hurwitz=ON|max_real_eigenvalue=number|roots_residual=number")
etalon_design_cli(quaternion_similar_roots 2 ARGS --z1=-0.45,0.30,-0.20,0.10 --z2=-0.45,-0.30,0.20,-0.10 OUTPUT "are similar")
etalon_design_cli(quaternion_unstable_roots 3 ARGS --z1=0.1,0.30,-0.20,0.10 --z2=-0.70,-0.15,0.25,0.35 OUTPUT "UNSTABLE")
etalon_design_cli(quaternion_one_root 2 ARGS --z1=-0.45,0.30,-0.20,0.10 OUTPUT "--z1 and --z2 go together")
set(design_predicted "predicted/settling_s=number|predicted/overshoot=number|predicted/peak_rate=number|predicted/peak_accel=number|predicted/peak_torque=number")
etalon_design_cli(zeta_wn 0 ARGS --zeta 0.75 --wn 0.5 OUTPUT "p0 = 0.75, q0 = 0.25"
                  JSON_CHECKS "p/0=0.75|p/1=0.0|p/3=0.0|q/0=0.25|q/2=0.0|${design_predicted}")
etalon_design_cli(settling_overshoot 0 ARGS --settling 20 --band 5 --overshoot 5
                  OUTPUT "settling \\(5 % band\\) 20 s, overshoot 5 %" JSON_CHECKS "${design_predicted}")
etalon_design_cli(limits 0 ARGS --max-rate 0.3 --max-accel 0.05 --max-torque 0.5
                  OUTPUT "binding peak_accel" JSON_CHECKS "binding=peak_accel|${design_predicted}")
etalon_design_cli(limits_scenario_file 0
                  ARGS --scenario ${CMAKE_CURRENT_SOURCE_DIR}/test_runtime_gain_design_scenario.json
                       --max-rate 0.8 --max-accel 0.6 --max-torque 8 --zeta-range 0.7,1.2 --zeta-points 3
                  OUTPUT "program coning" JSON_CHECKS "scenario/law=law_5_1_5_6|${design_predicted}")
etalon_design_cli(marginal_zeta 3 ARGS --zeta 0 --wn 1 OUTPUT "marginal")
etalon_design_cli(unstable_overshoot 3 ARGS --settling 5 --overshoot 100 OUTPUT "marginal .* or unstable")
etalon_design_cli(settling_faster_than_limits 4 ARGS --settling 5 --overshoot 5 --max-torque 0.5
                  OUTPUT "unattainable.*closest attainable design at the same zeta settles in"
                  JSON_CHECKS "closest/p/0=number")
etalon_design_cli(limits_below_start 4 ARGS --max-rate 0.01 OUTPUT "unattainable.*closest attainable")
etalon_design_cli(non_finite 2 ARGS --zeta 0.7 --wn nan OUTPUT "--wn must be finite, got nan")
etalon_design_cli(non_finite_limit 2 ARGS --max-torque inf OUTPUT "--max-torque must be finite, got inf")
etalon_design_cli(nothing_to_design 2 OUTPUT "nothing to design from")
etalon_design_cli(bad_band 2 ARGS --settling 5 --overshoot 5 --band 100 OUTPUT "--band .* got 100")
etalon_design_cli(bad_limit 2 ARGS --max-torque -1 OUTPUT "max torque must be > 0")
etalon_design_cli(bad_scenario_value 2
                  ARGS --zeta 1 --wn 1 --scenario ${CMAKE_CURRENT_SOURCE_DIR}/test_runtime_gain_design_scenario_bad.json
                  OUTPUT "key \"angle_deg\" must be a number, got \"big\"")
etalon_design_cli(not_a_number 2 ARGS --zeta 0.7 --wn abc OUTPUT "Could not convert: --wn = abc")
# Quaternion gains (sec. 3.2): roots, exact transient, stability tests, modal design.
etalon_test(test_runtime_quaternion_gains_roots SOURCES test_runtime_quaternion_gains_roots.cpp LIBS etalon_design)
etalon_test(test_runtime_quaternion_gains_transient SOURCES test_runtime_quaternion_gains_transient.cpp LIBS etalon_design)
etalon_test(test_runtime_stability SOURCES test_runtime_stability.cpp LIBS etalon_design)
etalon_test(test_runtime_modal_design SOURCES test_runtime_modal_design.cpp LIBS etalon_design)
etalon_test(test_symbolic_characteristic_polynomial SOURCES test_symbolic_characteristic_polynomial.cpp LIBS etalon_symbolic)
# `etalon roots` end to end: a stable, an unstable and a repeated-root pair exit 0; malformed input exits 2.
etalon_cli(roots_stable 0 ARGS roots --p 2,0.5,-0.3,0.1 --q 1.5,0.2,0.4,-0.6 OUTPUT "verdict: stable"
  JSON_CHECKS "stable=ON|tests/roots=ON|tests/routh_hurwitz=ON|tests/sufficient_3_15=ON|roots/1/3=number|eigenvalues/7/0=number|eigenvalues/7/1=number")
etalon_cli(roots_unstable 0 ARGS roots --p -0.5,1,0,0 --q 1,0,0.3,0 OUTPUT "verdict: not stable"
  JSON_CHECKS "stable=OFF|tests/roots=OFF|tests/routh_hurwitz=OFF|tests/sufficient_3_15=OFF|roots/0/0=number")
etalon_cli(roots_repeated 0 ARGS roots --p 1,2,0,0 --q -0.5,1,1,0 OUTPUT "repeated"
  JSON_CHECKS "root_structure=repeated|roots/0/0=-0.5|roots/1/3=0.5|stable=ON")
etalon_cli(roots_malformed 2 ARGS roots --p 1,x,3,4 --q 1,0,0,0 OUTPUT "--p component 1 'x' is not a number")
etalon_cli(roots_not_finite 2 ARGS roots --p 1,0,0,0 --q 1,0,inf,0 OUTPUT "--q component 2 must be finite, got 'inf'")
etalon_cli(roots_three_numbers 2 ARGS roots --p 1,0,0 --q 1,0,0,0 OUTPUT "--p needs 4 comma-separated numbers")
etalon_cli(roots_missing_q 2 ARGS roots --p 1,0,0,0 OUTPUT "--q is required")
# Layering on the sources (the build's include roots cannot hide /usr/include or "../" includes):
# GiNaC/Simbody/symbolic/verify/app never in runtime/ or generated/, flight without simulation or
# design, design without simulation, generated/ standard headers only, no "..".
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.sh ${PROJECT_SOURCE_DIR}
                                    tests/layering_fixture)
# ... and it can fail: a fixture tree breaking each rule must be reported, line by line.
set(layering_fixture ${CMAKE_CURRENT_SOURCE_DIR}/layering_fixture)
add_test(NAME layering_detects_violation
         COMMAND ${CMAKE_COMMAND} -DSCANNER=${CMAKE_CURRENT_SOURCE_DIR}/layering_check.sh
                 -DROOT=${layering_fixture}
                 "-DEXPECT=runtime/flight/bad.hpp:3|runtime/flight/bad.hpp:4|runtime/flight/bad.hpp:5|runtime/flight/bad.hpp:6|runtime/flight/bad.hpp:7|runtime/flight/bad.hpp:8|runtime/design/bad.cpp:3|generated/bad.hpp:5|generated/bad.hpp:6|symbolic/bad.cpp:4"
                 "-DCLEAN=runtime/flight/good.hpp|runtime/design/bad.cpp:2|generated/bad.hpp:3|generated/bad.hpp:4|symbolic/bad.cpp:2|symbolic/bad.cpp:3"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_expect.cmake)
# "Adding a law is one new file in symbolic/laws/" (README), done on a scratch copy of the sources:
# law (7.1)-(7.6) as a copy of law_5_7_5_12.cpp is generated, proved, cross-checked and tested.
add_test(NAME one_file_law COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_file_law.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/one_file_law 2)
set_tests_properties(one_file_law PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE
                     ENVIRONMENT "CMAKE_GENERATOR=${CMAKE_GENERATOR};ETALON_WERROR=${ETALON_WERROR}")

# "A classical baseline is one new file in runtime/flight/baselines/", on a scratch copy of the sources:
# basilisk_mrp_pd.cpp copied under a new id is listed, simulated and flown in a campaign with the
# original's figures.
add_test(NAME one_file_baseline COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_file_baseline.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/one_file_baseline 2)
set_tests_properties(one_file_baseline PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE
                     ENVIRONMENT "CMAKE_GENERATOR=${CMAKE_GENERATOR};ETALON_WERROR=${ETALON_WERROR}")

# "A campaign's dispersion is one new file in runtime/campaign/dispersions/", on a scratch copy of
# the sources: mu_tolerance.cpp added alone is parsed, drawn, applied, described and given its
# dry-run column and check, every other column and run unchanged.
add_test(NAME one_file_dispersion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_file_dispersion.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/one_file_dispersion 2)
set_tests_properties(one_file_dispersion PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE
                     ENVIRONMENT "CMAKE_GENERATOR=${CMAKE_GENERATOR};ETALON_WERROR=${ETALON_WERROR}")

# A test-only law of a second shape (ν*_v, no controller states), probe_law/law_99_1.cpp: proved
# and derived by the same symbolic paths, generated at build time into its own catalogue, then
# evaluated and simulated by the same runtime and Simbody paths. It lives here, so nothing removes it.
etalon_test(test_probe_law_symbolic SOURCES test_probe_law_symbolic.cpp probe_law/law_99_1.cpp LIBS etalon_symbolic)
add_executable(probe_generate probe_law/generate_probe.cpp probe_law/law_99_1.cpp)
target_link_libraries(probe_generate PRIVATE etalon_symbolic)
set(probe_root ${CMAKE_CURRENT_BINARY_DIR}/probe_generated)
# Written under etalon/generated/, the spelling the kernels include each other by.
add_custom_command(OUTPUT ${probe_root}/etalon/generated/law_99_1.hpp ${probe_root}/etalon/generated/error_nu_star_v.hpp
                          ${probe_root}/etalon/generated/probe_catalogue.hpp
                   COMMAND probe_generate ${probe_root}/etalon DEPENDS probe_generate
                   COMMENT "Generating the probe law's kernel (law_99_1)")
etalon_test(test_probe_law_runtime
            SOURCES test_probe_law_runtime.cpp ${probe_root}/etalon/generated/probe_catalogue.hpp
            LIBS etalon_flight etalon_simulation etalon_design etalon_verify)
target_include_directories(test_probe_law_runtime PRIVATE ${probe_root})
# `etalon crosscheck --law`: one law's cases, by id or equations (repeatable), the initial error in
# every case's JSON; an unknown law exits 2 naming it.
etalon_cli(crosscheck_one_law 0 ARGS crosscheck --law "(5.7)-(5.12)" --duration 30
  OUTPUT "every case within tolerance"
  JSON_CHECKS "cases/*/law=law_5_7_5_12|cases/*/initial_error_deg=170.0|cases/*/duration_s=30.0|cases/*/max_mu_error=number|cases/2/regime=overdamped")
etalon_cli(crosscheck_two_laws 0 ARGS crosscheck --law law_5_1_5_6 --law "(5.7)-(5.12)" --duration 10
  JSON_CHECKS "cases/?/law=law_5_1_5_6|cases/?/law=law_5_7_5_12|cases/5/law=law_5_7_5_12|cases/*/initial_error_deg=number")
etalon_cli(crosscheck_unknown_law 2 ARGS crosscheck --law "(9.9)" --duration 10
  OUTPUT "unknown law '\\(9.9\\)' \\(the catalogue has law_")
# Program motions of sec. 4: (4.1) integrated independently, boundary conditions, closed forms.
etalon_test(test_runtime_program_motions SOURCES test_runtime_program_motions.cpp LIBS etalon_simulation etalon_design)
etalon_test(test_verify_program_motions SOURCES test_verify_program_motions.cpp LIBS etalon_verify)

# Scenario files (docs/scenario.md): every example through `simulate` (runtime loop) and
# `crosscheck SCENARIO` (Simbody) at its full duration (each runs in well under a second).
set(examples ${PROJECT_SOURCE_DIR}/examples)
set(case_json "status=ok|final_error_deg=number|max_torque=number|max_mu_error=number|controller=continuous")
foreach(example slew_170 docking_tumbling_target orbital_pointing_e01 bvp_spin_to_rest)
  etalon_cli(simulate_${example} 0 ARGS simulate ${examples}/${example}.json
             --csv ${CMAKE_CURRENT_BINARY_DIR}/simulate_${example}.csv
             OUTPUT "simulate: .*: ok" JSON_CHECKS "${case_json}")
  etalon_cli(crosscheck_${example} 0 ARGS crosscheck ${examples}/${example}.json
             --csv ${CMAKE_CURRENT_BINARY_DIR}/crosscheck_${example}
             OUTPUT "every case within tolerance" JSON_CHECKS "cases/0/status=ok|cases/0/max_mu_error=number|cases/0/tolerance=number")
endforeach()
# Every scenario example on the runtime loop, Simbody and MuJoCo (scripts/run-examples prints their
# table; here each file's JSON is checked), a baseline's against the runtime loop.
file(GLOB example_files ${examples}/*.json)
foreach(file ${example_files})
  get_filename_component(example ${file} NAME_WLE)
  file(READ ${file} text)
  if(text MATCHES "\"laws\":")   # a campaign file: etalon montecarlo's
    continue()
  endif()
  if(text MATCHES "\"law\": *\"baseline:")
    set(checks "engine=all|cases/0/status=ok|cases/0/simbody/status=ok|cases/0/mujoco/status=ok|cases/0/simbody_vs_mujoco/max_phi_difference_deg=number")
  else()
    set(checks "engine=all|cases/0/status=ok|cases/0/runtime/status=ok|cases/0/simbody/status=ok|cases/0/mujoco/status=ok|cases/0/simbody_vs_mujoco/status=ok")
  endif()
  etalon_cli(crosscheck_all_${example} 0 ARGS crosscheck ${file} --engine all
             --csv ${CMAKE_CURRENT_BINARY_DIR}/crosscheck_all_${example}
             OUTPUT "within tolerance" JSON_CHECKS "${checks}")
endforeach()
etalon_cli(simulate_sampled_controller 0 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/slew_sampled.json
           --csv ${CMAKE_CURRENT_BINARY_DIR}/simulate_sampled.csv --duration 20
           OUTPUT "sampled control at 100 Hz" JSON_CHECKS "controller/rate_hz=100.0|status=ok|duration_s=20.0|final_error_deg=number")
# The onboard controller's examples: 0.01 deg after 100 s at 100 Hz, second order (>= 3x at 50 Hz),
# the antipodal start at rest.
# The plant as flight has it (docs/scenario.md, "The plant"): the saturated slew converges and says
# for how long it saturated; the gains `etalon design --max-torque 0.999` gives for that limit never
# saturate and follow the exact transient within 1e-7; a 1e-3 rad/s gyro bias with 1 Hz attitude
# fixes and the bias estimate ends within 0.01 deg (17 deg without them).
# The clip's switches are located events: the saturated time (8.1278 s, the measure of the clipped
# set) and the solution's max |mu - mu_exact| (0.3459) are the same at output intervals 1 s and
# 0.01 s (the limit ignored gives 0 s; switches stepped over gave 7.5 s and 8.125 s).
etalon_cli(simulate_saturated_slew 0 ARGS simulate ${PROJECT_SOURCE_DIR}/examples/saturated-slew.json
           OUTPUT "max \\|mu - mu_exact\\| 3\\.459e-01 .*saturated 8\\.1278[0-9]* s: ok" JSON_CHECKS "status=ok|saturated_s=number")
etalon_cli(simulate_saturated_slew_rows 0 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/saturated-slew-rows-0.01.json
           OUTPUT "max \\|mu - mu_exact\\| 3\\.459e-01 .*saturated 8\\.1278[0-9]* s: ok" JSON_CHECKS "status=ok|saturated_s=number")
etalon_cli(simulate_saturated_slew_designed 0 ARGS simulate ${PROJECT_SOURCE_DIR}/examples/saturated-slew-designed.json
           OUTPUT "max \\|mu - mu_exact\\| [0-9.e-]+ \\(tolerance 1.0e-07\\), saturated 0 s: ok" JSON_CHECKS "status=ok|saturated_s=0.0")
etalon_cli(simulate_gyro_bias_with_fixes 0 ARGS simulate ${PROJECT_SOURCE_DIR}/examples/gyro-bias-with-fixes.json
           OUTPUT "final error [0-9.]+e-0[3-9] deg" JSON_CHECKS "status=ok|final_error_deg=number")
# `etalon design --controller-for-mu-error`: the rate it finds is the lowest at which `simulate`
# stays within the tolerance (tests/controller_rate_check.sh).
add_test(NAME cli_design_controller_rate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/controller_rate_check.sh
         $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR}/examples/tumble-179.99deg-100hz.json ${CMAKE_CURRENT_BINARY_DIR}/cli_design_controller_rate)
# `etalon design --z1 --z2 --max-torque`: the slowed quaternion gains peak at the limit in simulate.
add_test(NAME cli_design_quaternion_torque COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quaternion_torque_check.sh
         $<TARGET_FILE:etalon> ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/quaternion-slew-170.json ${CMAKE_CURRENT_BINARY_DIR}/cli_design_quaternion_torque)
# A campaign whose runs are all refused has no percentile: "-" in the table, null in the JSON, never 0;
# --replay and --seed are checked as the user typed them ("-1" is no run, not 2^64 - 1).
etalon_cli(montecarlo_all_refused 1 ARGS montecarlo ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/all_refused.json --threads 1
           OUTPUT "law_2_11 +\\(2.11\\) +0 +0 +0.000000 +20 +- +- +- +-"
           JSON_CHECKS "laws/0/refused=20|laws/0/settling_time_s/count=0|laws/0/settling_time_s/values/0=|laws/0/peak_torque_n_m/values/2=")
etalon_cli(montecarlo_replay_negative 2 ARGS montecarlo ${examples}/montecarlo-regular.json --replay -1
           OUTPUT "--replay: must be an unsigned 64-bit integer, got '-1'" REJECT_OUTPUT "18446744073709551615")
# The campaign's work budget (docs/campaign.md): runs x laws x work per run, before the first run.
etalon_cli(montecarlo_work_budget 2 ARGS montecarlo ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/bad_work_budget.json
           OUTPUT "key \"runs\" 1000 x 4 laws \\(\"laws\"\\) x 1990001 controller steps a run \\(\"controller.rate_hz\" 10000 Hz for \"duration\" 199 s\\) is an estimated 39800.* core-seconds, beyond the campaign budget of 3600")
etalon_cli(montecarlo_work_budget_runs 2 ARGS montecarlo ${examples}/montecarlo-sampled.json --runs 1000000
           OUTPUT "option --runs 1000000 x 4 laws .* beyond the campaign budget of 3600")
# `etalon montecarlo`: threads and MPI ranks give one summary, malformed campaigns exit 2 before
# any run, dry run, replay, plan, failures counted (tests/montecarlo_check.sh).
# Under the sanitizers the MPI part is left to the Release suite: LeakSanitizer reports Open MPI's
# own allocations (its plug-ins are unloaded before the report, so no suppression can name them).
if(ETALON_SANITIZE)
  set(montecarlo_mpi no-mpi)
else()
  set(montecarlo_mpi mpi)
endif()
add_test(NAME cli_montecarlo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_check.sh
         $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_montecarlo ${montecarlo_mpi})
# Shards: flown one by one and merged, killed with SIGKILL and resumed, shared by MPI ranks: the
# one-process summary and rows; the HDF5 tables read back with h5py equal the CSV
# (tests/shard_check.sh).
add_test(NAME cli_shards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_check.sh
         $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_shards ${montecarlo_mpi})
set_tests_properties(cli_shards PROPERTIES TIMEOUT 600)
# A one-node SLURM cluster on localhost (its own munged, slurmctld and slurmd, stopped by a trap)
# flies tests/campaigns/small.json through examples/slurm/ (job array + merge job, srun MPI job)
# and compares their summaries with one process's; skipped (77) where slurm-wlm/munge are absent.
# Left out of the sanitized build: LeakSanitizer reports Open MPI's own allocations.
if(NOT ETALON_SANITIZE)
  add_test(NAME slurm_one_node COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_one_node.sh
           $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_one_node)
  set_tests_properties(slurm_one_node PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240 RUN_SERIAL TRUE
                       LABELS "cluster;slurm")
endif()
# `etalon baselines` lists the registry, and the documents' lists of baselines name every one.
add_test(NAME cli_baselines_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/baselines_docs_check.sh
         $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_baselines_docs)
# The classical baselines through simulate, crosscheck and montecarlo: chattering, unwinding,
# Simbody against the runtime loop, every output marking them.
add_test(NAME cli_baselines COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/baselines_check.sh
         $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_baselines)
add_test(NAME onboard_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/onboard_examples_check.sh
         $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/onboard_examples)
# The held-interval torque on a coning program (examples/coning-sampled.json at 100 Hz, the same at
# 50 and 25 Hz): second order ("mid_interval"), where the torque formed at the sample is first order.
add_test(NAME coning_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coning_order_check.sh
         $<TARGET_FILE:etalon> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/coning_order)
# A sampled run whose controller diverges (ControllerDivergence) is an outcome, not an internal
# error: status "diverged" naming the state, exit 1, no CSV.
etalon_cli(simulate_diverging_controller 1 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/diverging_eigenaxis_tumble.json
           --csv ${CMAKE_CURRENT_BINARY_DIR}/diverging.csv OUTPUT "diverged \\(omega0 = "
           JSON_CHECKS "status=diverged|diverged_state=omega0|diverged_value=number"
           ABSENT "${CMAKE_CURRENT_BINARY_DIR}/diverging.csv")
# Malformed files: refused before anything runs, exit 2, the field named, no output file left.
function(etalon_bad_scenario name expect_output)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/bad_scenario_${name})
  etalon_cli(simulate_bad_${name} 2 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${name}.json
             --csv ${out}.csv --json ${out}.json OUTPUT "${expect_output}" ABSENT "${out}.csv|${out}.json")
  etalon_cli(crosscheck_bad_${name} 2 ARGS crosscheck ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${name}.json
             --csv ${out}_dir --json ${out}_cc.json OUTPUT "${expect_output}" ABSENT "${out}_dir|${out}_cc.json")
endfunction()
etalon_bad_scenario(bad_json "is not valid JSON: .*parse error at line 3, column 1")
etalon_bad_scenario(missing_gains "key \"gains\" is missing")
etalon_bad_scenario(unknown_key "unknown key \"gain\"")
etalon_bad_scenario(misspelt_orbit_key "unknown key \"program.eccentrcity\"")
etalon_bad_scenario(wrong_type "key \"duration\" must be a number, got \"long\"")
etalon_bad_scenario(bad_eccentricity "key \"program.eccentricity\" must be in .0, 1. .an ellipse., got 1.2")
etalon_bad_scenario(unknown_law "key \"law\" must be a law of the catalogue.*\\(9.9\\)")
etalon_bad_scenario(wrong_gain_structure "key \"gains\": law law_2_4_2_6 .* takes matrix gains")
etalon_bad_scenario(gravity_gradient_without_orbit "key \"disturbance\": \"gravity_gradient\" needs the orbital program")
etalon_bad_scenario(contradicting_stream "key \"program.csv\": sample 20 \\(t = 5\\).*above the tolerance 1e-09 rad")
etalon_cli(simulate_no_file 2 ARGS simulate /nonexistent.json --csv ${CMAKE_CURRENT_BINARY_DIR}/no_file.csv
           OUTPUT "scenario file '/nonexistent.json': cannot be read" ABSENT "${CMAKE_CURRENT_BINARY_DIR}/no_file.csv")
# --csv is optional: the summary alone.
etalon_cli(simulate_json_only 0 ARGS simulate ${examples}/slew_170.json OUTPUT "simulate: .*: ok"
           JSON_CHECKS "status=ok|duration_s=60.0|final_error_deg=number")
etalon_cli(crosscheck_scenario_with_law 2 ARGS crosscheck ${examples}/slew_170.json --law law_5_1_5_6
           OUTPUT "a scenario file names its own law")
# Sec. 4 formulas against (4.1), GiNaC; mutants rejected.
etalon_test(test_symbolic_program_equations SOURCES test_symbolic_program_equations.cpp LIBS etalon_symbolic)
etalon_cli(program_equations 0 ARGS program-equations OUTPUT "every printed formula agrees"
  JSON_CHECKS "program_equations/*/status=agrees|program_equations/*/difference=0|program_equations/?/equation=(4.4)|program_equations/?/equation=(4.5)|program_equations/?/equation=(4.3)")
# The README's main job on examples/: every scenario through simulate and crosscheck, one table.
add_test(NAME run_examples COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/run-examples ${CMAKE_BINARY_DIR})
# A sampled controller on a stream: it reads one step past the end, so the stream must cover it.
etalon_cli(simulate_sampled_stream 0 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/docking_sampled.json
           --csv ${CMAKE_CURRENT_BINARY_DIR}/simulate_docking_sampled.csv --duration 30
           JSON_CHECKS "controller/rate_hz=50.0|status=ok|duration_s=30.0")
etalon_cli(simulate_sampled_stream_too_short 2 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/docking_sampled.json
           --csv ${CMAKE_CURRENT_BINARY_DIR}/simulate_docking_short.csv
           OUTPUT "key \"program.csv\": the stream covers .0, 120. s, not the run's .0, 120.02. s"
           ABSENT "${CMAKE_CURRENT_BINARY_DIR}/simulate_docking_short.csv")
etalon_cli(simulate_csv_directory_missing 2 ARGS simulate ${PROJECT_SOURCE_DIR}/examples/slew_170.json
           --csv /nonexistent/dir/slew.csv OUTPUT "--csv '/nonexistent/dir/slew.csv': directory '/nonexistent/dir' does not exist")

# Hostile inputs (docs/scenario.md, "Envelope"): a value outside the envelope or a run beyond the
# work budget is refused before the run, exit 2, the file and the full key named, no output left;
# a valid extreme value gives a finite, correct result. Files in scenarios/hostile/; those not
# committed (nesting 100 000 deep, a 100 kB description, copies a test tries to overwrite) are
# made by hostile_inputs.sh, the fixture hostile_inputs.
set(hostile ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/hostile)
set(hostile_out ${CMAKE_CURRENT_BINARY_DIR}/hostile)
add_test(NAME cli_hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.sh ${hostile_out} ${examples})
set_tests_properties(cli_hostile_inputs PROPERTIES FIXTURES_SETUP hostile_inputs)
# A run that leaves its envelope after it started is the run's outcome (exit 1, "diverged"), named by
# the state, the time and the imperfection that drove it, never a refusal of a key the user did not
# change; a refusal before the run names the key whose values make it unflyable.
etalon_cli(diverged_by_gyro_noise 1 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/hostile/gyro_noise_1_diverges.json
           OUTPUT "diverged \\(nu0 at t = [0-9.]+ s\\); likely cause: gyro noise 1 rad/s per sample \\(gyro.noise_rad_s\\)"
           JSON_CHECKS "status=diverged|diverged_state=nu0|likely_cause=gyro noise 1 rad/s per sample (gyro.noise_rad_s)")
etalon_cli(diverged_by_unmodelled_torque 1 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/hostile/unmodelled_1e9_diverges.json
           OUTPUT "diverged \\(omega_x at t = [0-9.]+ s\\); likely cause: unmodelled torque 1e\\+09 N m \\(model.unmodelled_disturbance\\)")
etalon_cli(refused_zeta_omega_n_underflow 2 ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/hostile/zeta_omega_n_underflow.json
           OUTPUT "key \"gains\" zeta = 1e-300 with omega_n = 1e-10 rad/s gives 2 zeta omega_n = 2e-310")
function(etalon_hostile name file expect_output)
  set(out ${hostile_out}/out_${name})
  etalon_cli(hostile_simulate_${name} 2 ARGS simulate ${file} --csv ${out}.csv --json ${out}.json
             OUTPUT "${expect_output}" ABSENT "${out}.csv|${out}.json")
  etalon_cli(hostile_crosscheck_${name} 2 ARGS crosscheck ${file} --csv ${out}_dir --json ${out}_cc.json
             OUTPUT "${expect_output}" ABSENT "${out}_dir|${out}_cc.json")
  # design reads the same file through the same reader: it refuses exactly what simulate refuses.
  etalon_cli(hostile_design_as_simulate_${name} 2 ARGS design --scenario ${file} --json ${out}_design.json
             OUTPUT "${expect_output}" ABSENT "${out}_design.json")
  set_tests_properties(cli_hostile_simulate_${name} cli_hostile_crosscheck_${name} cli_hostile_design_as_simulate_${name}
                       PROPERTIES FIXTURES_REQUIRED hostile_inputs)
endfunction()
set(in_file "scenario file '[^']*")
etalon_hostile(duration_2e19 ${hostile}/duration_2e19.json "${in_file}duration_2e19.json': key \"duration\" must be in \\(0, 1e\\+07. s, got 2e\\+19")
etalon_hostile(duration_1e9 ${hostile}/duration_1e9.json "key \"duration\" must be in \\(0, 1e\\+07. s, got 1000000000")
etalon_hostile(rate_hz_1e308 ${hostile}/rate_hz_1e308.json "key \"controller.rate_hz\" must be in \\(0, 10000. Hz, got 1e\\+308")
etalon_hostile(rate_hz_1e9 ${hostile}/rate_hz_1e9.json "key \"controller.rate_hz\" must be in \\(0, 10000. Hz")
etalon_hostile(rate_hz_1e4_long ${hostile}/rate_hz_1e4_long.json "key \"controller.rate_hz\" gives 10000001 controller steps over 1000 s, beyond the work budget of 2e\\+06 steps")
etalon_hostile(output_interval_5e-324 ${hostile}/output_interval_5e-324.json "key \"output_interval\" must be in .1e-06, 1e\\+07. s, got 5e-324")
etalon_hostile(output_interval_1e-9 ${hostile}/output_interval_1e-9.json "key \"output_interval\" must be in .1e-06, 1e\\+07. s, got 1e-09")
etalon_hostile(output_interval_not_multiple ${hostile}/output_interval_not_multiple.json "key \"output_interval\" \\(0.015 s\\) must be a whole number of control steps dt = 1 / \"controller.rate_hz\" = 0.01 s")
etalon_hostile(disturbance_1e308 ${hostile}/disturbance_1e308.json "key \"disturbance\" must be a vector .x, y, z. of magnitude at most 1e\\+09 N m")
etalon_hostile(coning_rate_1e300 ${hostile}/coning_rate_1e300.json "key \"program.theta1\" must be coning angles .* at most 1000 rad/s")
etalon_hostile(coning_1e6 ${hostile}/coning_1e6.json "key \"program.theta1\" must be coning angles .* at most 1000 rad/s .*got .0, 0.1, 1000000")
etalon_hostile(rate_error_1e300 ${hostile}/rate_error_1e300.json "key \"rate_error\" must be a vector .x, y, z. of magnitude at most 1000 rad/s, got .1e\\+300")
etalon_hostile(gains_1e150 ${hostile}/gains_1e150.json "key \"gains.p0\" must be in \\(0, 1e\\+06., got 1e\\+150")
etalon_hostile(gains_1e6_2s ${hostile}/gains_1e6_2s.json "key \"duration\" 2 s at the loop's fastest rate 999999.* needs an estimated [0-9]+ integrator steps .*beyond the work budget of 250000 steps")
etalon_hostile(fast_mode_q0_1e6 ${hostile}/fast_mode_q0_1e6.json "key \"duration\" 3 s at the loop's fastest rate 999\\.9[0-9]* rad/s .* needs an estimated [0-9]+ integrator steps \\(0.004 rad a step\\), beyond the work budget of 250000 steps")
etalon_hostile(inertia_1e-100 ${hostile}/inertia_1e-100.json "key \"inertia\" principal moments \\(1e-100, 1e-100, 1e-100\\) kg m.2 outside the envelope \\[1e-06, 1e\\+09\\]")
etalon_hostile(reference_q_1.8e19 ${hostile}/reference_q_1.8e19.json "key \"program.q\" must be a quaternion .* of magnitude at most 1e\\+06, got .1.8e\\+19")
etalon_hostile(tracking_dev_zero ${hostile}/tracking_dev_zero.json "key \"program.csv\" '/dev/zero' is not a regular file")
etalon_hostile(axis_zero ${hostile}/axis_zero.json "key \"axis\" must be non-zero for the error angle 170 deg")
etalon_hostile(angle_1e308 ${hostile}/angle_1e308.json "key \"angle_deg\" must be in \\[-360, 360\\] deg, got 1e\\+308")
etalon_hostile(onboard_step_bound ${hostile}/onboard_step_bound.json "key \"controller.rate_hz\" \\(1 Hz, dt = 1 s\\) exceeds the onboard step bound")
# The plant's keys (actuator, gyro, model, attitude_sensor): each malformed value refused naming it.
etalon_hostile(actuator_limit_circle ${hostile}/actuator_limit_circle.json "key \"actuator.limit\" must be \"box\" \\(each axis\\) or \"norm\"")
etalon_hostile(actuator_torque_zero ${hostile}/actuator_torque_zero.json "key \"actuator.max_torque\" must be in \\(0, 1e\\+09. N m, got 0")
etalon_hostile(actuator_rate_continuous ${hostile}/actuator_rate_continuous.json "key \"actuator.max_rate\" acts between control steps: it needs the sampled controller")
etalon_hostile(gyro_noise_negative ${hostile}/gyro_noise_negative.json "key \"gyro.noise_rad_s\" must be in \\[0, 1\\] rad/s, got -1")
etalon_hostile(gyro_scale_factor_2 ${hostile}/gyro_scale_factor_2.json "key \"gyro.scale_factor\" must be a vector .x, y, z. of magnitude at most 0.5, got .2, 0, 0.")
etalon_hostile(gyro_continuous ${hostile}/gyro_continuous.json "key \"gyro\" is for the sampled controller")
etalon_hostile(model_inertia_not_pd ${hostile}/model_inertia_not_pd.json "key \"model.inertia\": inertia tensor J must be positive definite")
etalon_hostile(model_unknown_key ${hostile}/model_unknown_key.json "unknown key \"model.inertia_tensor\" \\(known: inertia, unmodelled_disturbance\\)")
etalon_hostile(unmodelled_1e300 ${hostile}/unmodelled_1e300.json "key \"model.unmodelled_disturbance.constant\" must be a vector .x, y, z. of magnitude at most 1e\\+09 N m")
etalon_hostile(attitude_sensor_rate_3 ${hostile}/attitude_sensor_rate_3.json "key \"attitude_sensor.rate_hz\" \\(3 Hz\\) must divide the controller's rate 100 Hz")
etalon_hostile(attitude_sensor_bias_gain_1 ${hostile}/attitude_sensor_bias_gain_1.json "key \"attitude_sensor.bias_gain\" \\(1\\) must be below the fix gain 1")
etalon_hostile(attitude_sensor_continuous ${hostile}/attitude_sensor_continuous.json "key \"attitude_sensor\" feeds the sampled controller's fixes")
# Classical baselines ("law": "baseline:…"): refused names, gains of the wrong form, what only the
# OnboardController has.
etalon_hostile(baseline_unknown ${hostile}/baseline_unknown.json "key \"law\" must be a baseline of quaternion_pd, hysteretic_quaternion_pd, mrp_pd_j_scaled, basilisk_mrp_pd after \"baseline:\", got \"baseline:pd\"")
etalon_hostile(baseline_mrp_pd_renamed ${hostile}/baseline_mrp_pd_renamed.json "key \"law\" must be a baseline of quaternion_pd, hysteretic_quaternion_pd, mrp_pd_j_scaled, basilisk_mrp_pd after \"baseline:\", got \"baseline:mrp_pd\"")
etalon_hostile(baseline_scalar_gains ${hostile}/baseline_scalar_gains.json "key \"gains\" of baseline:quaternion_pd must be .\"zeta\", \"omega_n\"")
etalon_hostile(baseline_hysteresis_on_pd ${hostile}/baseline_hysteresis_on_pd.json "key \"gains.hysteresis\" is the width of baseline:hysteretic_quaternion_pd's switch; baseline:quaternion_pd has none")
etalon_hostile(baseline_zeta_zero ${hostile}/baseline_zeta_zero.json "key \"gains.zeta\" must be in \\(0, 100., got 0")
etalon_hostile(baseline_hysteresis_1 ${hostile}/baseline_hysteresis_1.json "key \"gains.hysteresis\" must be in .0, 0.99., got 1")
etalon_hostile(hysteresis_on_paper_law ${hostile}/hysteresis_on_paper_law.json "key \"gains.hysteresis\" is the width of baseline:hysteretic_quaternion_pd's switch; law law_5_7_5_12 has none")
etalon_hostile(baseline_mid_interval ${hostile}/baseline_mid_interval.json "key \"controller.torque\" \"mid_interval\" is the OnboardController's predicted torque")
etalon_hostile(baseline_attitude_sensor_rate ${hostile}/baseline_attitude_sensor_rate.json "key \"attitude_sensor.rate_hz\" \\(50 Hz\\) must be the controller's rate 100 Hz for baseline:quaternion_pd")
etalon_hostile(baseline_attitude_sensor_fix_gain ${hostile}/baseline_attitude_sensor_fix_gain.json "key \"attitude_sensor\" fix_gain and bias_gain are the OnboardController's")
etalon_hostile(omega_n_1e4 ${hostile}/omega_n_1e4.json "key \"gains.omega_n\" must be in \\(0, 1000. rad/s, got 10000")
# "controller.torque": "sample" or "mid_interval", anything else refused naming it.
etalon_hostile(controller_torque_bad ${hostile}/controller_torque_bad.json "key \"controller.torque\" must be \"sample\" \\(the torque formed at each sample\\) or \"mid_interval\" .*got \"midpoint\"")
etalon_hostile(controller_torque_number ${hostile}/controller_torque_number.json "key \"controller.torque\" must be \"sample\" .*got 1")
# A campaign flies the file's held-torque form: "mid_interval" on a dispersed coning program.
etalon_cli(montecarlo_mid_interval 0 ARGS montecarlo ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/mid_interval_coning.json
           OUTPUT "mid-interval torque" JSON_CHECKS "laws/0/converged=6|laws/0/runs=6")
etalon_hostile(directory ${hostile} "${in_file}hostile': is a directory, not a file")
etalon_hostile(deep_duration ${hostile_out}/deep_duration.json "${in_file}deep_duration.json': nests arrays and objects deeper than 64 levels \\(at line 1, column 77\\)")
etalon_hostile(deep_top ${hostile_out}/deep_top.json "${in_file}deep_top.json': nests arrays and objects deeper than 64 levels \\(at line 1, column 65\\)")
foreach(deep deep_duration deep_top)
  etalon_cli(hostile_design_${deep} 2 ARGS design --zeta 1 --wn 1 --scenario ${hostile_out}/${deep}.json
             OUTPUT "${deep}.json': nests arrays and objects deeper than 64 levels")
  set_tests_properties(cli_hostile_design_${deep} PROPERTIES FIXTURES_REQUIRED hostile_inputs)
endforeach()
etalon_cli(hostile_design_matrix_law 2 ARGS design --zeta 1 --wn 1 --scenario ${hostile}/matrix_law.json
           OUTPUT "${in_file}matrix_law.json': key \"gains\": law law_2_4_2_6 \\(2.4\\)\\+\\(2.6\\) takes matrix gains, got scalar gains")
etalon_cli(hostile_design_axis_zero 2 ARGS design --zeta 1 --wn 1 --scenario ${hostile}/axis_zero.json
           OUTPUT "${in_file}axis_zero.json': key \"axis\" must be non-zero")
etalon_cli(hostile_design_wn_1e-9 2 ARGS design --zeta 1 --wn 1e-9
           OUTPUT "the specification --zeta 1, --wn 1e-9 with this scenario is beyond the work budget")
# A valid extreme value: the axis [1e200, 1e200, 0] normalized without overflow, a 170 deg start.
etalon_cli(hostile_axis_1e200 0 ARGS crosscheck ${hostile}/axis_1e200.json
           OUTPUT "every case within tolerance" JSON_CHECKS "cases/0/initial_error_deg=170.0|cases/0/status=ok|cases/0/max_mu_error=number")
etalon_cli(hostile_simulate_axis_1e200 0 ARGS simulate ${hostile}/axis_1e200.json
           OUTPUT "simulate: .*: ok" JSON_CHECKS "status=ok|max_torque=number|final_error_deg=number")
# Command-line numbers: the same envelope.
foreach(bad nan 1e20 inf)
  etalon_cli(hostile_crosscheck_duration_${bad} 2 ARGS crosscheck --duration ${bad}
             OUTPUT "--duration: must be a finite number in \\(0, 1e\\+07. s, got '${bad}'")
  etalon_cli(hostile_simulate_duration_${bad} 2 ARGS simulate ${examples}/slew_170.json --duration ${bad}
             OUTPUT "--duration: must be a finite number in \\(0, 1e\\+07. s, got '${bad}'")
endforeach()
etalon_cli(hostile_crosscheck_builtin_budget 2 ARGS crosscheck --duration 1e5 --json ${hostile_out}/budget.json
           OUTPUT "option --duration 1e\\+05 s at the loop's fastest rate .* beyond the work budget" ABSENT "${hostile_out}/budget.json")
etalon_cli(hostile_simulate_duration_budget 2 ARGS simulate ${examples}/slew_170.json --duration 1e5
           OUTPUT "${in_file}slew_170.json': option --duration 1e\\+05 s at the loop's fastest rate 0.5 rad/s")
# Terminal output: control characters escaped, a 100 kB description elided.
string(ASCII 27 7 raw_controls)
string(REPEAT "x" 300 long_run)
etalon_cli(hostile_long_description 0 ARGS simulate ${hostile_out}/long_description.json
           OUTPUT "evil.x1B.31mred.x07.nnext line x+\\.\\.\\. \\(100[0-9]+ bytes\\)" REJECT_OUTPUT "[${raw_controls}]|${long_run}")
set_tests_properties(cli_hostile_long_description PROPERTIES FIXTURES_REQUIRED hostile_inputs)
# A key twice in one object (top level, nested, in a campaign's laws[1]) is refused naming the full
# key and both places, never the last silently taken (runtime/scenario/json_document.hpp).
etalon_hostile(duplicate_key_top ${hostile}/duplicate_key_top.json "${in_file}duplicate_key_top.json': duplicate key \"duration\" at line 14, column 3 \\(first at line 11, column 3\\)")
etalon_hostile(duplicate_key_nested ${hostile}/duplicate_key_nested.json "duplicate key \"gyro.noise_rad_s\" at line 12, column 12 \\(first at line 11, column 12\\)")
etalon_cli(hostile_design_duplicate_key 2 ARGS design --zeta 1 --wn 1 --scenario ${hostile}/duplicate_key_top.json
           OUTPUT "duplicate key \"duration\" at line 14, column 3 \\(first at line 11, column 3\\)")
etalon_cli(hostile_montecarlo_duplicate_key 2 ARGS montecarlo ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/bad_duplicate_key.json
           OUTPUT "campaign file '[^']*bad_duplicate_key.json': duplicate key \"laws\\[1\\]\\.gains\\.p0\" at line 5, column 62 \\(first at line 5, column 39\\)")
# A nested unknown key (in "model", in a campaign's "criteria") is echoed escaped - an escape
# sequence and a bidi override as \x1B, \u202E - and cut at 80 characters with the original size:
# a 1 MB key gives a line, not a megabyte.
string(REPEAT "k" 300 long_key)
etalon_cli(hostile_nested_key_controls 2 ARGS simulate ${hostile_out}/nested_key_controls.json
           OUTPUT "unknown key \"model\\.evil\\\\x1B.31m\\\\u202Eyek\" \\(known: inertia, unmodelled_disturbance\\)"
           REJECT_OUTPUT "[${raw_controls}]")
etalon_cli(hostile_nested_key_1mb 2 ARGS simulate ${hostile_out}/nested_key_1mb.json
           OUTPUT "unknown key \"model\\.k+\\.\\.\\. \\(1000006 bytes\\)\" \\(known: inertia" REJECT_OUTPUT "${long_key}")
etalon_cli(hostile_campaign_key_controls 2 ARGS montecarlo ${hostile_out}/campaign_key_controls.json
           OUTPUT "unknown key \"criteria\\.evil\\\\x1B.31m\\\\u202Eyek\"" REJECT_OUTPUT "[${raw_controls}]")
etalon_cli(hostile_campaign_key_1mb 2 ARGS montecarlo ${hostile_out}/campaign_key_1mb.json
           OUTPUT "unknown key \"criteria\\.k+\\.\\.\\. \\(1000009 bytes\\)\"" REJECT_OUTPUT "${long_key}")
set_tests_properties(cli_hostile_nested_key_controls cli_hostile_nested_key_1mb cli_hostile_campaign_key_controls
                     cli_hostile_campaign_key_1mb PROPERTIES FIXTURES_REQUIRED hostile_inputs)
# Output paths: checked before any work, never an input or another output; a failed output
# leaves none of the set.
set(slew ${hostile_out}/slew.json)
etalon_cli(hostile_csv_is_scenario 2 ARGS simulate ${slew} --csv ${slew} --json ${hostile_out}/p1.json
           OUTPUT "--csv '[^']*slew.json': is also the run's scenario file" ABSENT "${hostile_out}/p1.json")
etalon_cli(hostile_json_is_scenario 2 ARGS crosscheck ${slew} --json ${hostile_out}/../hostile/slew.json
           OUTPUT "--json '[^']*slew.json': is also the run's scenario file")
etalon_cli(hostile_csv_is_stream 2 ARGS simulate ${hostile_out}/docking_tumbling_target.json --csv ${hostile_out}/tumbling_target.csv
           OUTPUT "--csv '[^']*tumbling_target.csv': is also the run's tracking stream \\(program.csv\\)")
etalon_cli(hostile_csv_is_json 2 ARGS simulate ${slew} --csv ${hostile_out}/same.out --json ${hostile_out}/same.out
           OUTPUT "--json '[^']*same.out': is also the output of --csv" ABSENT "${hostile_out}/same.out")
etalon_cli(hostile_json_is_directory 2 ARGS simulate ${slew} --csv ${hostile_out}/p2.csv --json ${hostile_out}
           OUTPUT "--json '[^']*hostile': is a directory" ABSENT "${hostile_out}/p2.csv")
etalon_cli(hostile_json_in_proc 2 ARGS simulate ${slew} --csv ${hostile_out}/p3.csv --json /proc/etalon.json
           OUTPUT "--json '/proc/etalon.json': cannot be created" ABSENT "${hostile_out}/p3.csv")
etalon_cli(hostile_crosscheck_json_is_csv_dir 2 ARGS crosscheck ${slew} --json ${hostile_out}/cc --csv ${hostile_out}/cc
           OUTPUT "--csv '[^']*cc': is also the output of --json" ABSENT "${hostile_out}/cc")
etalon_cli(hostile_verify_json_in_proc 2 ARGS verify --json /proc/etalon.json OUTPUT "--json '/proc/etalon.json': cannot be created")
etalon_cli(hostile_roots_json_is_directory 2 ARGS roots --p 1,0,0,0 --q 1,0,0,0 --json ${hostile_out}
           OUTPUT "--json '[^']*hostile': is a directory")
etalon_cli(hostile_design_json_is_scenario 2 ARGS design --zeta 1 --wn 1 --scenario ${slew} --json ${slew}
           OUTPUT "--json '[^']*slew.json': is also the run's scenario file \\(--scenario\\)")
foreach(t csv_is_scenario json_is_scenario csv_is_stream csv_is_json json_is_directory json_in_proc
          crosscheck_json_is_csv_dir roots_json_is_directory design_json_is_scenario)
  set_tests_properties(cli_hostile_${t} PROPERTIES FIXTURES_REQUIRED hostile_inputs)
endforeach()
add_test(NAME cli_hostile_non_utf8_path
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_non_utf8_path.sh $<TARGET_FILE:etalon> ${examples} ${hostile_out}/non_utf8)
set_tests_properties(cli_hostile_non_utf8_path PROPERTIES FIXTURES_REQUIRED hostile_inputs)

# The installed package (cmake/etalon_package.cmake) from another project (tests/consumer: the
# README's example): against `cmake --install`, against the extracted .deb (CPack), and with plain
# g++ and pkg-config.
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_consumer "-DGENERATOR=${CMAKE_GENERATOR}"
                 -DCXX=${CMAKE_CXX_COMPILER} -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/slew_170.json
                 "-DPYTHON=$<$<TARGET_EXISTS:etalon_python>:${ETALON_PYTHON_EXECUTABLE}>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_check.cmake)
set(package_consumer_install "install: scenario .*law_5_7_5_12.* equals etalon simulate")
set(package_consumer_pkgconfig "pkg-config: consumer: law_2_22_2_23 .*max .phi - phi_exact. .* [|] campaign: 16 runs of law_5_7_5_12, 16 converged, .* identical: yes")
set(package_consumer_pass "${package_consumer_install}.*${package_consumer_pkgconfig}")
if(TARGET etalon_python)
  # python3-etalon too: imported from the install (first) and from the extracted .deb (last).
  set(python_line "python .* law_5_7_5_12 ok [0-9]+ laws: equals etalon simulate")
  set(package_consumer_pass "install: ${python_line}.*${package_consumer_install}.*deb: ${python_line}.*${package_consumer_pkgconfig}")
endif()
set_tests_properties(package_consumer PROPERTIES PASS_REGULAR_EXPRESSION "${package_consumer_pass}")

# The Python package (python/, docs/python.md) with pytest: every function against the command or
# the runtime loop on the same input, its errors, the GIL released; PYTHONPATH=build/python, the
# package as laid out in the build. And the analysts' example (examples/python/campaign.py).
if(TARGET etalon_python)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "ETALON_COMMAND=$<TARGET_FILE:etalon>"
                 "ETALON_SOURCE=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg")
  foreach(suite package catalogue kernel design scenario campaign gil)
    add_test(NAME python_${suite}
             COMMAND ${ETALON_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT "${python_env}" LABELS python TIMEOUT 600)
  endforeach()
  # The done-when command itself with the python3 first on PATH (pyenv's here, Debian's on a fresh machine).
  add_test(NAME python_path_interpreter
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/path_interpreter_check.sh $<TARGET_FILE:etalon>
                   ${PROJECT_BINARY_DIR}/python ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python_path_interpreter
                   ${ETALON_PYTHON_VERSION})
  set_tests_properties(python_path_interpreter PROPERTIES SKIP_RETURN_CODE 77 LABELS python)
  add_test(NAME python_example
           COMMAND bash -c "set -e; rm -f \"$1\"; \"$0\" \"$2\" --runs 200 --threads 2 --out \"$1\"; head -c 8 \"$1\" | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
                   ${ETALON_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/python_example.png
                   ${PROJECT_SOURCE_DIR}/examples/python/campaign.py)
  set_tests_properties(python_example PROPERTIES ENVIRONMENT "${python_env}" LABELS python
                       PASS_REGULAR_EXPRESSION "wrote .*python_example.png.*converged")
endif()
# Each generated header compiles alone against an include root holding generated/ only (the
# etalon_generated root of cmake/etalon_stage.cmake), and the check refuses headers that are not.
add_test(NAME generated_standalone
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DGENERATED=${PROJECT_SOURCE_DIR}/generated
                 -DROOT=${CMAKE_BINARY_DIR}/include/etalon_generated -DPREFIX=etalon/
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generated_standalone
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/generated_standalone.cmake)
set(standalone_fixture ${CMAKE_CURRENT_SOURCE_DIR}/generated_standalone_fixture)
add_test(NAME generated_standalone_detects
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DGENERATED=${standalone_fixture}/generated
                 -DROOT=${standalone_fixture} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generated_standalone_detects
                 "-DEXPECT_FAIL=law_needs_eigen.hpp|law_not_self_contained.hpp"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/generated_standalone.cmake)

# Progress (app/cli/progress.hpp): none when stderr is not a terminal (ctest captures it), a log line
# per step under --verbose, the live line on a terminal (a pseudo-terminal from `script`) but not
# under --quiet.
etalon_cli(progress_not_terminal 0 ARGS verify --law "(5.7)-(5.12)" --witness-points 2
  OUTPUT "every law proved" STDERR_EMPTY)
etalon_cli(progress_not_terminal_crosscheck 0 ARGS crosscheck --law "(5.7)-(5.12)" --duration 5
  OUTPUT "every case within tolerance" STDERR_EMPTY)
etalon_cli(progress_verbose 0 ARGS --verbose verify --law "(5.7)-(5.12)" --witness-points 2
  OUTPUT "verify \\[1/2\\] law_5_7_5_12 \\(5.7\\)-\\(5.12\\): proved, witness 2/2, derivation = printed, [0-9.]+ s")
etalon_cli(progress_quiet_verbose 2 ARGS verify --quiet --verbose OUTPUT "--quiet excludes --verbose")
add_test(NAME progress_terminal
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress_terminal.sh $<TARGET_FILE:etalon>)
set_tests_properties(progress_terminal PROPERTIES SKIP_RETURN_CODE 77)
# `etalon bench` (Google Benchmark) reports every kernel and the simulators in the JSON schema;
# figures are reported, never asserted (a short run: the schema and the columns, not the speed).
if(benchmark_FOUND)
  # The example campaigns (read from examples/ under the working directory) are left to a run by hand.
  etalon_cli(bench 0 ARGS bench --no-proofs --no-campaigns --min-time 0.001 --accuracy 1e-6 OUTPUT "bench: done" STDERR_EMPTY
    JSON_CHECKS "kernels/*/lanes/0/set=scalar|kernels/*/lanes/0/ns_per_instant=number|kernels/*/lanes_limit_ns=number|kernels/*/generated_ns=number|kernels/*/naive_ns=number|kernels/*/frontend_ns=number|kernels/*/generated_ops=number|kernels/*/naive_ops=number|kernels/?/law=law_5_7_5_12|kernels/?/handwritten_ns=number|kernels/?/equations=(2.22)+(2.23)|simulator/0/accuracy=number|simulator/0/etalon_run_s=number|simulator/0/simbody_run_s=number|simulator/0/max_mu_error_etalon=number|simulator/0/max_mu_error_simbody=number|mujoco/*/timestep=number|mujoco/*/max_mu_error=number|mujoco/*/steps=number|mujoco/*/run_s=number|mujoco/1/steps=300000")
  etalon_cli(bench_bad_accuracy 2 ARGS bench --accuracy -1 OUTPUT "--accuracy: Value -1 not in range")
  # The example campaigns' files are read before any benchmark: a missing one is refused up front.
  etalon_cli(bench_missing_examples 2 ARGS bench --examples /nonexistent
    OUTPUT "campaign file '/nonexistent/montecarlo-regular.json': cannot be read")
endif()
# `etalon report`: the page rendered by headless Chromium (skipped where it is absent), its errata rows
# from cli_errata's JSON (not recomputed), with one example scenario and one Monte Carlo campaign
# (50 runs); without gnuplot it says so (exit 69); a bad errata file, scenario path or campaign file
# is named at once, before DIR is written.
set_tests_properties(cli_errata PROPERTIES FIXTURES_SETUP errata_json)
add_test(NAME report_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_render.sh $<TARGET_FILE:etalon>
                                    ${CMAKE_CURRENT_BINARY_DIR}/report_render ${CMAKE_CURRENT_BINARY_DIR}/cli_errata.json
                                    ${PROJECT_SOURCE_DIR}/examples/slew_170.json
                                    ${PROJECT_SOURCE_DIR}/examples/montecarlo-regular.json)
set_tests_properties(report_render PROPERTIES FIXTURES_REQUIRED errata_json SKIP_RETURN_CODE 77)
# Its exit status (kToolMissing, 69), its message and DIR not written, checked by etalon_cli_check.cmake
# run with PATH=/nonexistent (the check itself names etalon by its full path).
add_test(NAME report_without_gnuplot
         COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent
                 ${CMAKE_COMMAND} -DETALON=$<TARGET_FILE:etalon> "-DARGS=report|${CMAKE_CURRENT_BINARY_DIR}/report_no_gnuplot"
                 -DEXPECT_RC=69 "-DEXPECT_OUTPUT=gnuplot is not on PATH \\(Debian package gnuplot-nox"
                 -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/report_no_gnuplot -P ${CMAKE_CURRENT_SOURCE_DIR}/etalon_cli_check.cmake)
# design takes the paper's laws only: a baseline scenario is refused naming the key, whatever the mode.
set(baseline_chatter ${PROJECT_SOURCE_DIR}/examples/baselines-chatter-179.5.json)
etalon_cli(design_baseline_scalar 2 ARGS design --zeta 1 --wn 0.5 --scenario ${baseline_chatter}
           OUTPUT "key \"law\" is baseline:quaternion_pd, a classical baseline: design gives the paper's laws' gains")
etalon_cli(design_baseline_controller_rate 2 ARGS design --controller-for-mu-error 1e-3 --scenario ${baseline_chatter}
           OUTPUT "key \"law\" is baseline:quaternion_pd, a classical baseline: --controller-for-mu-error")
etalon_cli(design_baseline_quaternion 2 ARGS design --z1 -0.4,0.1,0,0 --z2 -0.7,0,0.2,0 --max-torque 1 --scenario ${baseline_chatter}
           OUTPUT "key \"law\" is baseline:quaternion_pd, a classical baseline: --z1/--z2")
# A baseline scenario in --scenario: flown beside its linearization and on Simbody against the
# runtime loop, in its own table (not among the paper's examples).
etalon_cli(report_baseline_scenario 0 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_baseline --law "(5.7)-(5.12)"
           --witness-points 2 --duration 5 --scenario ${PROJECT_SOURCE_DIR}/examples/baselines-chatter-179.5.json
           OUTPUT "0 example scenarios \\(and 1 of baselines\\)")
etalon_cli(report_bad_errata_json 2 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_bad --errata-json /nonexistent.json
  OUTPUT "--errata-json '/nonexistent.json' cannot be read")
# An errata file of an older etalon (no "printed" formula) is refused naming the key, before any work.
etalon_cli(report_errata_json_without_printed 2 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_bad
  --errata-json ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/errata_without_printed.json
  OUTPUT "errata_without_printed.json': a row's \"printed\" is missing or not a string"
  ABSENT ${CMAKE_CURRENT_BINARY_DIR}/report_bad)
etalon_cli(report_bad_scenario 2 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_bad --scenario /nonexistent.json
  OUTPUT "--scenario '/nonexistent.json': no such file or directory")
etalon_cli(report_malformed_scenario 2 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_bad
  --scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/missing_gains.json OUTPUT "missing_gains.json")
etalon_cli(report_malformed_campaign 2 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_bad_campaign
  --campaign ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/campaign_bad_runs.json
  OUTPUT "campaign_bad_runs.json': key .runs. must be in \\[1, 1e\\+12\\], got 0"
  ABSENT ${CMAKE_CURRENT_BINARY_DIR}/report_bad_campaign)
etalon_cli(report_campaign_runs_range 2 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_bad_campaign
  --campaign ${PROJECT_SOURCE_DIR}/examples/montecarlo-regular.json --campaign-runs 0
  OUTPUT "--campaign-runs: Value 0 not in range 1 to 10000000" ABSENT ${CMAKE_CURRENT_BINARY_DIR}/report_bad_campaign)
etalon_cli(report_campaign_runs_alone 2 ARGS report ${CMAKE_CURRENT_BINARY_DIR}/report_bad_campaign --campaign-runs 5
  OUTPUT "--campaign-runs requires --campaign" ABSENT ${CMAKE_CURRENT_BINARY_DIR}/report_bad_campaign)

# --- The report's safety and the scenario fuzz test ---
# `etalon report` with hostile scenario and campaign names (a newline and gnuplot's `system`, quotes,
# $(...), backquotes): no command run, the name escaped on the page only; two same-stem files in two
# folders: two figures, distinct ids; two campaigns (50 runs): their tables and figures; DIR replaced
# whole, never an input, left intact by a failed run or a malformed campaign.
add_test(NAME report_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_safety.sh $<TARGET_FILE:etalon>
                                    ${CMAKE_CURRENT_BINARY_DIR}/report_safety ${CMAKE_CURRENT_BINARY_DIR}/cli_errata.json
                                    ${PROJECT_SOURCE_DIR}/examples/slew_170.json ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/missing_gains.json
                                    ${PROJECT_SOURCE_DIR}/examples/montecarlo-regular.json
                                    ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/campaign_bad_runs.json)
set_tests_properties(report_safety PROPERTIES FIXTURES_REQUIRED errata_json)
# Outputs on every exit path: a verb stopped by SIGTERM or SIGINT mid-run (montecarlo, report) exits
# 143 / 130 and leaves no output and no temporary, an earlier output kept byte for byte; stale
# temporaries never block an output; trace never writes over a file it scans, also through a
# symbolic link, `..` or a hard link (tests/output_safety.sh).
add_test(NAME cli_output_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_safety.sh $<TARGET_FILE:etalon>
                                        ${CMAKE_CURRENT_BINARY_DIR}/output_safety ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/small.json
                                        ${PROJECT_SOURCE_DIR}/examples/slew_170.json ${CMAKE_CURRENT_BINARY_DIR}/cli_errata.json)
set_tests_properties(cli_output_safety PROPERTIES FIXTURES_REQUIRED errata_json)
# Mutated scenario files through simulate, crosscheck and design (tests/fuzz/run_fuzz.sh).
add_subdirectory(fuzz)

# A limit design on a tracking stream whose exact-transient horizon reaches past the stream's end:
# refused naming the scenario file and program.csv (the runtime's message alone named neither).
etalon_cli(design_tracking_horizon 2 ARGS design --scenario ${PROJECT_SOURCE_DIR}/examples/docking_tumbling_target.json
  --max-rate 0.3 --max-accel 0.05 --max-torque 0.5
  OUTPUT "scenario file '.*docking_tumbling_target.json': key \"program.csv\": the stream does not cover")

# Runtime hardening: unstable/marginal quaternion gains refused for (1.3) and (1.4) alike; closed
# loops that leave the finite numbers raise LoopDivergence.
etalon_test(test_runtime_quaternion_gains_refused SOURCES test_runtime_quaternion_gains_refused.cpp LIBS etalon_design)
etalon_test(test_runtime_loop_divergence SOURCES test_runtime_loop_divergence.cpp LIBS etalon_simulation)
# A run's figures from its continuous solution: the exact transient's peaks and settling, the
# saturated set from the commanded torque, the same at two output intervals.
etalon_test(test_runtime_dense_figures SOURCES test_runtime_dense_figures.cpp LIBS etalon_campaign etalon_design etalon_simulation)

# Kills of a mutation pass over the realism layer (docs/testing.md): figures, compositions and
# bookkeeping against their definitions on the cases where a plausible fault changes the answer.
etalon_test(test_runtime_mutation_kills SOURCES test_runtime_mutation_kills.cpp LIBS etalon_campaign etalon_design etalon_simulation)

# The sanitized suite (ETALON_SANITIZE=ON, scripts/quickstart test): the runtime, verify and CLI
# tests under AddressSanitizer + UndefinedBehaviorSanitizer, by the CTest label `sanitize`; the
# target `sanitized_suite` builds what they run, so the sanitized build leaves the rest out.
get_property(etalon_all_tests DIRECTORY PROPERTY TESTS)
set(etalon_sanitized_targets etalon)
# Left out: the runs of all 34 built-in cases on Simbody and MuJoCo (test_verify_simbody,
# test_verify_mujoco's closed loops, cli_crosscheck: 5 min each under the sanitizers), whose code
# paths the shorter engine tests, cli_crosscheck_one_law / _two_laws / _mujoco and the scenario
# cross-checks (cli_crosscheck_all_*) run too.
if(ETALON_SANITIZE)
  # Its conventions, failures and (L1) inside MuJoCo; the closed loops of every case, the step
  # halving and the negative controls repeat those code paths for minutes under the sanitizers.
  add_test(NAME test_verify_mujoco_short
           COMMAND test_verify_mujoco --run_test=model,frames,failures:closed_loop/mujoco_realizes_the_laws_acceleration_and_controller_rates)
  list(APPEND etalon_all_tests test_verify_mujoco_short)
endif()
foreach(t IN LISTS etalon_all_tests)
  if(t MATCHES "^(test_runtime_|test_verify_|test_probe_law_runtime$|cli_)" AND
     NOT t MATCHES "^(test_verify_simbody|test_verify_mujoco|cli_crosscheck)$")
    set_property(TEST ${t} APPEND PROPERTY LABELS sanitize)
    if(TARGET ${t})
      list(APPEND etalon_sanitized_targets ${t})
    elseif(t STREQUAL "test_verify_mujoco_short")
      list(APPEND etalon_sanitized_targets test_verify_mujoco)
    endif()
  endif()
endforeach()
add_custom_target(sanitized_suite DEPENDS ${etalon_sanitized_targets})
# `scripts/quickstart run` writes the report to build/report, a directory the report replaces whole:
# no part of the build may live there (the report library builds in build/report_library).
add_test(NAME quickstart_report_directory
         COMMAND bash -c "test ! -d '${PROJECT_BINARY_DIR}/report/CMakeFiles' || { echo '${PROJECT_BINARY_DIR}/report holds CMake objects: scripts/quickstart run cannot write the report there'; exit 1; }")
