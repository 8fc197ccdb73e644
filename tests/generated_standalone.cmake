# Each generated header compiles on its own with only standard headers: one translation unit per
# header of the generated/ directory (globbed, so a new law is covered without a list here),
# compiled with -fsyntax-only against an include root that holds generated/ and nothing else.
#   cmake -DCXX=<compiler> -DGENERATED=<dir of *.hpp> -DROOT=<include root with only generated/>
#         -DWORK=<scratch dir> [-DPREFIX=etalon/] [-DEXPECT_FAIL=<h1|h2...>] -P generated_standalone.cmake
# PREFIX: how the root spells the directory (the build tree's roots: etalon/generated/).
# EXPECT_FAIL: exactly these headers must be refused (the check can fail: tests/
# generated_standalone_fixture has a header needing Eigen and one not self-contained).
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
file(GLOB headers RELATIVE "${GENERATED}" "${GENERATED}/*.hpp")
if(NOT headers)
  message(FATAL_ERROR "generated_standalone: no headers in ${GENERATED}")
endif()
# The catalogue names every law header; each must be among those compiled.
if(EXISTS "${GENERATED}/catalogue.hpp")
  file(STRINGS "${GENERATED}/catalogue.hpp" lines REGEX "^#include \"(etalon/)?generated/")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^#include \"(etalon/)?generated/([^\"]+)\".*" "\\2" h "${line}")
    if(NOT h IN_LIST headers)
      message(FATAL_ERROR "generated_standalone: catalogue.hpp includes ${h}, not in ${GENERATED}")
    endif()
  endforeach()
endif()
file(MAKE_DIRECTORY "${WORK}")
set(failed "")
set(passed 0)
foreach(h IN LISTS headers)
  string(MAKE_C_IDENTIFIER "${h}" tu)
  file(WRITE "${WORK}/${tu}.cpp" "#include \"${PREFIX}generated/${h}\"\n")
  execute_process(COMMAND "${CXX}" -std=c++17 -fsyntax-only -Wall -Wextra -Werror -pedantic
                          -I "${ROOT}" "${WORK}/${tu}.cpp"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    math(EXPR passed "${passed} + 1")
  else()
    list(APPEND failed "${h}")
    if(NOT EXPECT_FAIL)
      message("generated_standalone: ${h} does not compile on its own:\n${err}")
    endif()
  endif()
endforeach()
if(EXPECT_FAIL)
  string(REPLACE "|" ";" expected "${EXPECT_FAIL}")
  list(SORT expected)
  list(SORT failed)
  if(NOT failed STREQUAL expected)
    message(FATAL_ERROR "generated_standalone: expected only ${EXPECT_FAIL} refused, got '${failed}'")
  endif()
  message("generated_standalone: ${EXPECT_FAIL} refused, ${passed} others compile")
elseif(failed)
  message(FATAL_ERROR "generated_standalone: ${failed} do not compile on their own")
else()
  message("generated_standalone: ${passed} headers compile on their own")
endif()
