# The installed package from outside, three ways, each from the installed files only:
#   1. `cmake --install` into a scratch prefix; tests/consumer configured with CMAKE_PREFIX_PATH
#      (find_package(etalon COMPONENTS flight simulation design scenario campaign)), built, run, its
#      scenario consumer's figures set beside the installed `etalon simulate`'s on the same file;
#   2. the Debian packages CPack makes (`cpack -G DEB`), extracted with dpkg-deb into a scratch root,
#      the same consumer built against root/usr; the packages' control files checked;
#   3. the same consumer.cpp built with plain g++ and `pkg-config --cflags --libs etalon-flight
#      etalon-simulation etalon-design` from the extracted package, campaign_consumer.cpp with
#      `pkg-config … etalon-campaign`.
#   4. with -DPYTHON=<interpreter>: the Python package, from the install and from the extracted
#      python3-etalon package, imported from there (not the build), its fly(load_scenario(FILE))
#      set beside the installed `etalon simulate`'s record.
#   cmake -DBUILD=<etalon build dir> -DSOURCE=<tests/consumer> -DWORK=<scratch dir>
#         -DGENERATOR=<generator> -DCXX=<compiler> -DSCENARIO=<a scenario file> [-DPYTHON=<python3>]
#         -P consumer_check.cmake
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
function(consumer what root)
  step("${what}: configure" ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/build_${what}" -G "${GENERATOR}"
       -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${root}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  step("${what}: build" ${CMAKE_COMMAND} --build "${WORK}/build_${what}")
  step("${what}: run" "${WORK}/build_${what}/consumer")
  message("${what}: ${out}")
  step("${what}: run the campaign" "${WORK}/build_${what}/campaign_consumer")
  message("${what}: ${out}")
  # etalon::fly(etalon::load_scenario(FILE)) from outside gives the figures `etalon simulate FILE`
  # gives, to the last bit (both print nlohmann's shortest round-trip form of the same doubles).
  step("${what}: fly the scenario" "${WORK}/build_${what}/scenario_consumer" "${SCENARIO}")
  string(REGEX REPLACE "^scenario: ([^\n]*)\n?$" "\\1" flown "${out}")
  step("${what}: etalon simulate" "${root}/bin/etalon" simulate "${SCENARIO}" --json "${WORK}/simulate_${what}.json")
  file(READ "${WORK}/simulate_${what}.json" simulated)
  foreach(key law samples final_error_deg max_torque max_mu_error max_mu_error_time)
    string(JSON a GET "${flown}" ${key})
    string(JSON b GET "${simulated}" ${key})
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "consumer: ${what}: fly(load_scenario) gives ${key} ${a}, etalon simulate ${b}")
    endif()
  endforeach()
  message("${what}: scenario ${flown} equals etalon simulate")
endfunction()

# The package etalon imported from `site` (an isolated interpreter, `site` first on its path): its module file must be there, and
# fly(load_scenario(SCENARIO)) must give the record the installed `etalon simulate` writes.
function(python_package what site bin)
  if(NOT PYTHON)
    return()
  endif()
  step("${what}: etalon simulate for Python" "${bin}/etalon" simulate "${SCENARIO}" --json "${WORK}/python_${what}.json")
  # A script file, not -c: step() passes its arguments through a list, which splits at semicolons.
  file(WRITE "${WORK}/python_${what}.py" [=[
import json
import sys
sys.path.insert(0, sys.argv[1])
import etalon
assert etalon.__file__.startswith(sys.argv[1]), etalon.__file__
r = etalon.fly(etalon.load_scenario(sys.argv[2]))["figures"]
with open(sys.argv[3]) as f:
    assert r == json.load(f), r
print("python", etalon.version(), r["law"], r["status"], len(etalon.laws()), "laws")
]=])
  step("${what}: import etalon" "${PYTHON}" -I "${WORK}/python_${what}.py" "${site}" "${SCENARIO}"
       "${WORK}/python_${what}.json")
  string(STRIP "${out}" out)
  message("${what}: ${out}: equals etalon simulate")
endfunction()

step("install" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
python_package(install "${prefix}/lib/python3/dist-packages" "${prefix}/bin")
foreach(f include/etalon/runtime/flight/flight.hpp include/etalon/runtime/design/modal_design.hpp
          include/etalon/runtime/campaign/campaign_runner.hpp include/etalon/runtime/scenario/scenario.hpp
          include/etalon/runtime/simulation/rigid_body.hpp include/etalon/generated/catalogue.hpp bin/etalon)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "consumer: the install has no ${f}")
  endif()
endforeach()
# The conventions travel with the package: the installed main header states them, with the
# unit-quaternion tolerance and what a caller's integrator must do.
file(READ "${prefix}/include/etalon/runtime/flight/flight.hpp" main_header)
foreach(needle "Conventions" "scalar first" "2λ̇ = λ∘ω_X" "unit_quaternion_tolerance = 1e-9" "normalize λ after each step")
  string(FIND "${main_header}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "consumer: the installed flight.hpp does not state \"${needle}\"")
  endif()
endforeach()
consumer(install "${prefix}")

step("package" ${CMAKE_COMMAND} -E chdir "${BUILD}" cpack -G DEB -B "${WORK}/deb")
file(GLOB debs "${WORK}/deb/*.deb")
list(LENGTH debs n)
set(expected 2)
if(PYTHON)
  set(expected 3)
endif()
if(NOT n EQUAL expected)
  message(FATAL_ERROR "consumer: cpack made ${n} packages, expected etalon, etalon-dev (and python3-etalon): ${debs}")
endif()
set(root "${WORK}/root")
foreach(deb IN LISTS debs)
  step("dpkg-deb -x ${deb}" dpkg-deb -x "${deb}" "${root}")
  step("dpkg-deb -f ${deb}" dpkg-deb -f "${deb}" Package Depends)
  message("${deb}:\n${out}")
  if(out MATCHES "Package: etalon-dev" AND NOT (out MATCHES "libeigen3-dev" AND out MATCHES "libtbb-dev"))
    message(FATAL_ERROR "consumer: etalon-dev does not depend on libeigen3-dev and libtbb-dev:\n${out}")
  endif()
  if(out MATCHES "Package: etalon\n" AND NOT out MATCHES "libginac")
    message(FATAL_ERROR "consumer: the etalon package does not depend on GiNaC's library:\n${out}")
  endif()
  if(out MATCHES "Package: python3-etalon" AND NOT (out MATCHES "python3-numpy" AND out MATCHES "libhdf5"))
    message(FATAL_ERROR "consumer: python3-etalon does not depend on python3-numpy and libhdf5:\n${out}")
  endif()
endforeach()
consumer(deb "${root}/usr")
python_package(deb "${root}/usr/lib/python3/dist-packages" "${root}/usr/bin")

set(ENV{PKG_CONFIG_PATH} "${root}/usr/lib/pkgconfig")
step("pkg-config" pkg-config --cflags --libs etalon-flight etalon-simulation etalon-design)
string(STRIP "${out}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
step("g++ with pkg-config" "${CXX}" -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
     "${SOURCE}/consumer.cpp" -o "${WORK}/consumer_pkgconfig" ${flags})
step("pkg-config consumer: run" "${WORK}/consumer_pkgconfig")
set(flight_line "${out}")
step("pkg-config" pkg-config --cflags --libs etalon-campaign)
string(STRIP "${out}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
step("g++ with pkg-config, the campaign" "${CXX}" -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion
     -Werror "${SOURCE}/campaign_consumer.cpp" -o "${WORK}/campaign_consumer_pkgconfig" ${flags})
step("pkg-config campaign consumer: run" "${WORK}/campaign_consumer_pkgconfig")
set(campaign_line "${out}")
step("pkg-config" pkg-config --cflags --libs etalon-scenario)
string(STRIP "${out}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
step("g++ with pkg-config, the scenario" "${CXX}" -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion
     -Werror "${SOURCE}/scenario_consumer.cpp" -o "${WORK}/scenario_consumer_pkgconfig" ${flags})
step("pkg-config scenario consumer: run" "${WORK}/scenario_consumer_pkgconfig" "${SCENARIO}")
string(STRIP "${flight_line}" flight_line)
string(STRIP "${campaign_line}" campaign_line)
message("pkg-config: ${flight_line} | ${campaign_line} | ${out}")
