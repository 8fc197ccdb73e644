# The installed package from outside: install this build into a scratch prefix, configure
# tests/consumer against it with CMAKE_PREFIX_PATH only, build it and run it.
#   cmake -DBUILD=<etalon build dir> -DSOURCE=<tests/consumer> -DWORK=<scratch dir>
#         -DGENERATOR=<generator> -P consumer_check.cmake
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
step("install" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
file(GLOB_RECURSE config "${prefix}/*/etalonConfig.cmake")
file(GLOB_RECURSE version "${prefix}/*/etalonConfigVersion.cmake")
foreach(f include/etalon/runtime/flight/law.hpp include/etalon/generated/catalogue.hpp)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "consumer: the install has no ${f}")
  endif()
endforeach()
if(NOT config OR NOT version)
  message(FATAL_ERROR "consumer: the install has no etalonConfig.cmake / etalonConfigVersion.cmake")
endif()
step("configure" ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/build" -G "${GENERATOR}"
     -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
step("build" ${CMAKE_COMMAND} --build "${WORK}/build")
step("run" "${WORK}/build/consumer")
message("${out}")
