# The installable package: `cmake --install` puts the flight library, its headers and the generated
# headers under <prefix>, with etalonConfig.cmake and its version file, so another project can
#   find_package(etalon)  and  target_link_libraries(app PRIVATE etalon::runtime)
# etalon::runtime is the flight library (etalon_flight) alone: simulation and design stay in the
# project. Headers keep the project's include lines ("runtime/flight/law.hpp",
# "generated/catalogue.hpp") under one root, <prefix>/include/etalon.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(etalon_include_root ${CMAKE_INSTALL_INCLUDEDIR}/etalon)
set(etalon_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/etalon)

# The same names inside the build, for a project that adds etalon as a subdirectory.
add_library(etalon::runtime ALIAS etalon_flight)
add_library(etalon::generated ALIAS etalon_generated)
set_target_properties(etalon_flight PROPERTIES EXPORT_NAME runtime)
set_target_properties(etalon_generated PROPERTIES EXPORT_NAME generated)

install(TARGETS etalon_flight etalon_generated EXPORT etalonTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${etalon_include_root})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/flight/ DESTINATION ${etalon_include_root}/runtime/flight
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/generated/ DESTINATION ${etalon_include_root}/generated
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT etalonTargets NAMESPACE etalon:: DESTINATION ${etalon_cmake_dir})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/etalonConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/etalonConfig.cmake
                              INSTALL_DESTINATION ${etalon_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/etalonConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/etalonConfig.cmake ${PROJECT_BINARY_DIR}/etalonConfigVersion.cmake
        DESTINATION ${etalon_cmake_dir})
