# Boost.Test suites; one executable per concern so a failure names its stage.
function(etalon_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# symbolic/ and generated/
etalon_test(test_symbolic_quaternion SOURCES test_symbolic_quaternion.cpp LIBS etalon_symbolic)
etalon_test(test_symbolic_prover SOURCES test_symbolic_prover.cpp LIBS etalon_symbolic)
etalon_test(test_symbolic_codegen SOURCES test_symbolic_codegen.cpp LIBS etalon_symbolic)
etalon_test(test_generated_kernels SOURCES test_generated_kernels.cpp LIBS etalon_symbolic etalon_generated Eigen3::Eigen)
# The committed generated/ is what the generator produces now.
add_test(NAME generated_is_fresh COMMAND etalon generate --check --root ${PROJECT_SOURCE_DIR})
etalon_test(test_verify_simbody SOURCES test_verify_simbody.cpp LIBS etalon_verify)
etalon_test(test_runtime_gains_inertia SOURCES test_runtime_gains_inertia.cpp LIBS etalon_runtime)
etalon_test(test_runtime_quaternion SOURCES test_runtime_quaternion.cpp LIBS etalon_runtime)
etalon_test(test_runtime_program SOURCES test_runtime_program.cpp LIBS etalon_runtime)
etalon_test(test_runtime_transient SOURCES test_runtime_transient.cpp LIBS etalon_runtime)
etalon_test(test_runtime_law_kernel SOURCES test_runtime_law_kernel.cpp LIBS etalon_runtime)
etalon_test(test_runtime_closed_loop SOURCES test_runtime_closed_loop.cpp LIBS etalon_runtime)
etalon_test(test_runtime_onboard SOURCES test_runtime_onboard.cpp LIBS etalon_runtime)
# Gains from specifications (issue 3 item 4): damping/settling/overshoot, exact peaks, limit design.
etalon_test(test_runtime_gain_design SOURCES test_runtime_gain_design.cpp LIBS etalon_runtime)
etalon_test(test_runtime_transient_peaks SOURCES test_runtime_transient_peaks.cpp LIBS etalon_runtime)
# Quaternion gains (sec. 3.2): roots, exact transient, stability tests, modal design.
etalon_test(test_runtime_quaternion_gains_roots SOURCES test_runtime_quaternion_gains_roots.cpp LIBS etalon_runtime)
etalon_test(test_runtime_quaternion_gains_transient SOURCES test_runtime_quaternion_gains_transient.cpp LIBS etalon_runtime)
etalon_test(test_runtime_stability SOURCES test_runtime_stability.cpp LIBS etalon_runtime)
etalon_test(test_runtime_modal_design SOURCES test_runtime_modal_design.cpp LIBS etalon_runtime)
etalon_test(test_symbolic_characteristic_polynomial SOURCES test_symbolic_characteristic_polynomial.cpp LIBS etalon_symbolic)
