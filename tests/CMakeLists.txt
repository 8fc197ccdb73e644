# Boost.Test suites; one executable per concern so a failure names its stage.
function(etalon_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name})
endfunction()
etalon_test(test_verify_simbody SOURCES test_verify_simbody.cpp LIBS etalon_verify)
