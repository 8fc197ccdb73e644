# The installable package. `cmake --install` puts under <prefix>:
#   lib/       the flight, simulation, design, scenario and campaign libraries (static, or shared
#              with BUILD_SHARED_LIBS)
#   include/etalon/runtime/{flight,simulation,design,scenario,campaign}/, include/etalon/generated/: their headers,
#              spelled as inside the project: #include <etalon/runtime/flight/law.hpp>
#   include/etalon/runtime/flight/flight.hpp: the main header (the conventions, every flight header)
#   lib/cmake/etalon/: etalonConfig.cmake, its version file and the exported targets, so
#     find_package(etalon 0.1 COMPONENTS flight simulation design scenario campaign) gives etalon::flight
#     (etalon::runtime is its alias), etalon::simulation, etalon::design, etalon::scenario (scenario
#     files: load_scenario, a RunSpec, fly), etalon::campaign (the Monte
#     Carlo engine on oneTBB; its MPI front end stays in the build) and the header-only etalon::generated;
#   lib/pkgconfig/etalon-{flight,simulation,design,scenario,campaign}.pc, for Make and Meson;
#   bin/etalon, the command.
#   lib/python3/dist-packages/etalon/: the Python package (python/), where Debian keeps packaged modules.
# `cmake --build build --target package` makes the Debian packages of it (CPack): etalon (the
# command), etalon-dev (libraries, headers, CMake and pkg-config files) and python3-etalon.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(etalon_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/etalon)
set(etalon_libraries etalon_flight etalon_simulation etalon_design etalon_scenario etalon_campaign)

# The same names inside the build, for a project that adds etalon as a subdirectory.
add_library(etalon::flight ALIAS etalon_flight)
add_library(etalon::runtime ALIAS etalon_flight)
add_library(etalon::simulation ALIAS etalon_simulation)
add_library(etalon::design ALIAS etalon_design)
add_library(etalon::scenario ALIAS etalon_scenario)
add_library(etalon::campaign ALIAS etalon_campaign)
add_library(etalon::generated ALIAS etalon_generated)
foreach(component flight simulation design scenario campaign generated)
  set_target_properties(etalon_${component} PROPERTIES EXPORT_NAME ${component})
endforeach()
if(BUILD_SHARED_LIBS)
  set_target_properties(${etalon_libraries} PROPERTIES VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
endif()

install(TARGETS ${etalon_libraries} etalon_generated EXPORT etalonTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir runtime/flight runtime/simulation runtime/design runtime/scenario runtime/campaign generated)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/etalon/${dir}
          COMPONENT dev FILES_MATCHING PATTERN "*.hpp"
          PATTERN "distributed_campaign.hpp" EXCLUDE    # its MPI library is not installed
          PATTERN "run_table.hpp" EXCLUDE               # etalon_campaign_store (HDF5, libcrypto) is not installed
          PATTERN "campaign_record.hpp" EXCLUDE
          PATTERN "campaign_shard.hpp" EXCLUDE
          PATTERN "campaign_merge.hpp" EXCLUDE
          PATTERN "scratch_directory.hpp" EXCLUDE
          PATTERN "kernel_lanes_batch.hpp" EXCLUDE)     # the lanes' build-time template (xsimd)
endforeach()
install(EXPORT etalonTargets NAMESPACE etalon:: DESTINATION ${etalon_cmake_dir} COMPONENT dev)
install(TARGETS etalon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT command)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/etalonConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/etalonConfig.cmake
                              INSTALL_DESTINATION ${etalon_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/etalonConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/etalonConfig.cmake ${PROJECT_BINARY_DIR}/etalonConfigVersion.cmake
        DESTINATION ${etalon_cmake_dir} COMPONENT dev)

# One pkg-config file per library, relocatable (prefix from the file's own place).
set(pc_requires_flight "eigen3")
set(pc_requires_simulation "etalon-flight")
set(pc_requires_design "etalon-flight")
set(pc_summary_flight "etalon flight library: the generated laws, the onboard controller (Eigen only)")
set(pc_summary_simulation "etalon simulation library: the plant and closed loops (Boost.Odeint)")
set(pc_summary_design "etalon design library: exact transients, quaternion gains, gain design (sec. 3)")
set(pc_requires_scenario "etalon-simulation etalon-design nlohmann_json")
set(pc_summary_scenario "etalon scenario library: scenario files, one run as a RunSpec, fly")
set(pc_requires_campaign "etalon-scenario tbb")
set(pc_summary_campaign "etalon campaign library: Monte Carlo campaigns over threads (oneTBB)")
set(pc_libs_campaign " -lboost_context")   # the lanes' fibers (Boost ships no .pc file)
foreach(component flight simulation design scenario campaign)
  set(PC_NAME etalon-${component})
  set(PC_LIBRARY etalon_${component})
  set(PC_REQUIRES ${pc_requires_${component}})
  set(PC_DESCRIPTION ${pc_summary_${component}})
  set(PC_LIBS "${pc_libs_${component}}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/etalon.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/etalon-${component}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/etalon-${component}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
endforeach()

# Debian packages (CPack): the command and the development files, with Debian's dependencies.
set(CPACK_PACKAGE_NAME etalon)
set(CPACK_PACKAGE_VENDOR "etalon")
set(CPACK_PACKAGE_CONTACT "etalon maintainers <etalon@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Chelnokov's reference-form attitude control laws: proved, generated, flown")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL command dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_COMMAND_PACKAGE_NAME etalon)
set(CPACK_DEBIAN_COMMAND_PACKAGE_SHLIBDEPS ON)   # the command's shared libraries (GiNaC, Simbody, ...)
set(CPACK_DEBIAN_COMMAND_PACKAGE_RECOMMENDS "gnuplot-nox, openmpi-bin")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME etalon-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3), libboost-dev (>= 1.74), libboost-context-dev (>= 1.74), libtbb-dev, nlohmann-json3-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_SUGGESTS "etalon, pkg-config")
set(CPACK_COMPONENT_COMMAND_DESCRIPTION "the etalon command: derive, prove, generate, fly, cross-check, report")
set(CPACK_COMPONENT_DEV_DESCRIPTION "etalon's flight, simulation, design, scenario and campaign libraries, headers, CMake and pkg-config files")
# python3-etalon: the Python package (python/CMakeLists.txt) in Debian's module path, for the
# interpreter it was built against (its extension's ABI: python3 of that minor version).
if(TARGET etalon_python)
  list(APPEND CPACK_COMPONENTS_ALL python)
  string(REPLACE "." ";" etalon_python_version_parts "${ETALON_PYTHON_VERSION}")
  list(GET etalon_python_version_parts 0 etalon_python_major)
  list(GET etalon_python_version_parts 1 etalon_python_minor)
  math(EXPR etalon_python_next_minor "${etalon_python_minor} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-etalon)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)   # the extension's shared libraries (HDF5, oneTBB, ...)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= ${ETALON_PYTHON_VERSION}), python3 (<< ${etalon_python_major}.${etalon_python_next_minor}), python3-numpy")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "etalon, python3-matplotlib, python3-h5py")
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION "etalon for Python: the catalogue, kernels over numpy arrays, design, scenario files and campaigns (import etalon)")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
