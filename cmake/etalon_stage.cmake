# The pipeline's layering, enforced by the build: every target compiles against its own include root
# in the build tree, ${CMAKE_BINARY_DIR}/include/<target>/, which holds symbolic links to exactly the
# source directories the target may see (`#include "etalon/runtime/flight/x.hpp"` resolves only through a
# root that links runtime/flight there; the stages a user links, runtime/ and generated/, are spelled
# under the etalon/ prefix, as installed). A target sees its own root plus the roots of what it links
# (PUBLIC/INTERFACE roots propagate through target_link_libraries). Quoted includes also search the
# including file's own directory, so a relative "../x" include would bypass this; the `layering`
# test (tests/layering_check.sh) forbids those, and the system headers (GiNaC, Simbody) that
# /usr/include always offers.
#
# etalon_stage_include_root(<target> [PUBLIC|PRIVATE|INTERFACE] <dir>...)
#   <dir>: a directory of the source tree relative to PROJECT_SOURCE_DIR (e.g. generated,
#   runtime/flight); the link keeps that relative path, so nested dirs get real parent directories.
#   Scope defaults to INTERFACE for an INTERFACE library, PRIVATE for an executable, else PUBLIC.
#   Call once per target; re-configuring removes links a previous configure made that are no
#   longer listed.
function(etalon_stage_include_root target)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "etalon_stage_include_root: no target '${target}'")
  endif()
  get_property(done GLOBAL PROPERTY ETALON_INCLUDE_ROOT_${target})
  if(done)
    message(FATAL_ERROR "etalon_stage_include_root: '${target}' already has its root ${done}")
  endif()
  set(dirs ${ARGN})
  list(GET dirs 0 first)
  if(first MATCHES "^(PUBLIC|PRIVATE|INTERFACE)$")
    set(scope ${first})
    list(REMOVE_AT dirs 0)
  else()
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      set(scope INTERFACE)
    elseif(type STREQUAL "EXECUTABLE")
      set(scope PRIVATE)
    else()
      set(scope PUBLIC)
    endif()
  endif()
  if(NOT dirs)
    message(FATAL_ERROR "etalon_stage_include_root(${target}): no directory given")
  endif()

  # The stages a user links are spelled under the project's prefix, as installed:
  # #include "etalon/runtime/flight/law.hpp", "etalon/generated/catalogue.hpp".
  set(spelled_dirs "")
  foreach(dir IN LISTS dirs)
    if(dir MATCHES "^(runtime|generated)(/|$)")
      list(APPEND spelled_dirs "etalon/${dir}")
    else()
      list(APPEND spelled_dirs "${dir}")
    endif()
  endforeach()
  set(root "${CMAKE_BINARY_DIR}/include/${target}")
  # Links a previous configure made (the list changed since: a stale link would widen the view).
  set(manifest "${CMAKE_BINARY_DIR}/CMakeFiles/etalon_include_roots/${target}.links")
  if(EXISTS "${manifest}")
    file(STRINGS "${manifest}" previous)
    foreach(dir IN LISTS previous)
      if(NOT dir IN_LIST spelled_dirs AND IS_SYMLINK "${root}/${dir}")
        file(REMOVE "${root}/${dir}")  # removes the link, never what it points to
      endif()
    endforeach()
  endif()

  foreach(dir IN LISTS dirs)
    if(IS_ABSOLUTE "${dir}" OR dir MATCHES "(^|/)\\.\\.?(/|$)")
      message(FATAL_ERROR "etalon_stage_include_root(${target}): '${dir}' must be a plain relative path")
    endif()
    set(source "${PROJECT_SOURCE_DIR}/${dir}")
    if(NOT IS_DIRECTORY "${source}")
      message(FATAL_ERROR "etalon_stage_include_root(${target}): no directory ${source}")
    endif()
    if(dir MATCHES "^(runtime|generated)(/|$)")
      set(link "${root}/etalon/${dir}")
    else()
      set(link "${root}/${dir}")
    endif()
    get_filename_component(parent "${link}" DIRECTORY)
    file(MAKE_DIRECTORY "${parent}")
    if(IS_SYMLINK "${link}")
      file(READ_SYMLINK "${link}" current)
      if(NOT current STREQUAL source)
        file(REMOVE "${link}")
      endif()
    elseif(EXISTS "${link}")
      message(FATAL_ERROR "etalon_stage_include_root(${target}): ${link} exists and is not a link")
    endif()
    if(NOT IS_SYMLINK "${link}")
      file(CREATE_LINK "${source}" "${link}" SYMBOLIC)
    endif()
  endforeach()
  string(REPLACE ";" "\n" lines "${spelled_dirs}")
  file(WRITE "${manifest}" "${lines}\n")

  # Build tree only: an installed package has its own include root (cmake/etalon_package.cmake).
  target_include_directories(${target} ${scope} "$<BUILD_INTERFACE:${root}>")
  set_property(GLOBAL PROPERTY ETALON_INCLUDE_ROOT_${target} "${root}")
endfunction()
