# The Python package etalon (pybind11, Debian's pybind11-dev and python3-numpy): the compiled module
# _etalon over the runtime libraries, and the package around it, laid out in the build as it is
# installed, so that PYTHONPATH=build/python imports it in place:
#   build/python/etalon/__init__.py, __init__.pyi, py.typed, _etalon.cpython-…so
# `cmake --install` puts the package into <prefix>/lib/python3/dist-packages (Debian's path for
# packaged modules; /usr/lib/python3/dist-packages with the prefix /usr), CPack into the Debian
# package python3-etalon.
#
# The interpreter is Debian's /usr/bin/python3 where there is one (the Python the package installs
# into and python3-numpy serves), else the first python3 found; -DPython_EXECUTABLE overrides.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(etalon_python_dir ${PROJECT_BINARY_DIR}/python/etalon)
# NO_EXTRAS: no link-time optimization (its serial LTRANS note is a warning in a clean build) and no strip.
pybind11_add_module(etalon_python MODULE NO_EXTRAS
  bindings/module.cpp            # PYBIND11_MODULE(_etalon): the parts below
  bindings/errors.cpp            # exceptions with the libraries' messages
  bindings/python_values.cpp     # JSON <-> Python values, numpy rows checked for shape
  bindings/law_bindings.cpp      # catalogue, gains, inertia, kernels over rows, onboard controller
  bindings/design_bindings.cpp   # sec. 3: gains from roots, stability, exact transients
  bindings/scenario_bindings.cpp # scenario files, RunSpec, fly
  bindings/campaign_bindings.cpp # Monte Carlo campaigns, their run tables as numpy arrays
)
set_target_properties(etalon_python PROPERTIES OUTPUT_NAME _etalon LIBRARY_OUTPUT_DIRECTORY ${etalon_python_dir})
etalon_stage_include_root(etalon_python PRIVATE python)
target_link_libraries(etalon_python PRIVATE etalon_campaign_store etalon_campaign etalon_scenario etalon_design
                      etalon_simulation etalon_flight nlohmann_json::nlohmann_json)
# The module is a shared object: the static libraries it takes in are compiled position-independent.
set_target_properties(etalon_flight etalon_simulation etalon_design etalon_scenario etalon_campaign
                      etalon_campaign_store PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The package's Python files beside the module (copied at build time, so an edit is picked up).
set(etalon_python_files __init__.py __init__.pyi py.typed)
foreach(file IN LISTS etalon_python_files)
  add_custom_command(OUTPUT ${etalon_python_dir}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/etalon/${file}
                             ${etalon_python_dir}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/etalon/${file})
  list(APPEND etalon_python_outputs ${etalon_python_dir}/${file})
endforeach()
add_custom_target(etalon_python_package ALL DEPENDS ${etalon_python_outputs})
add_dependencies(etalon_python etalon_python_package)

set(ETALON_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where cmake --install puts the package etalon, relative to the prefix (Debian's path by default)")
install(TARGETS etalon_python LIBRARY DESTINATION ${ETALON_PYTHON_INSTALL_DIR}/etalon COMPONENT python)
install(FILES ${etalon_python_outputs} DESTINATION ${ETALON_PYTHON_INSTALL_DIR}/etalon COMPONENT python)
set(ETALON_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
set(ETALON_PYTHON_VERSION ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR} PARENT_SCOPE)
