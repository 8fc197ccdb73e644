cmake_minimum_required(VERSION 3.18)
project(etalon VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# CI builds with -Werror: a clean build prints no warning, and a new one fails the build.
option(ETALON_WERROR "treat compiler warnings as errors" OFF)
if(ETALON_WERROR)
  add_compile_options(-Werror)
endif()
option(ETALON_SANITIZE "build runtime/, verify/, app/ and tests/ with -fsanitize=address,undefined" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(xsimd 8 REQUIRED)      # header only: the generated kernels over SIMD lanes (runtime/flight)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework context)  # context: fibers of the campaign lanes
find_package(Simbody REQUIRED)
# verify/: the second rigid-body engine. Debian's mujocoConfig.cmake names /usr/include/libqhull_r/,
# which no package installs, as an include directory of mujoco::mujoco (CMake then refuses the
# target), so the library and header are found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)          # oneTBB: the campaigns over threads
set(MPI_CXX_SKIP_MPICXX ON)         # the C API only (the C++ bindings are deprecated)
find_package(MPI REQUIRED COMPONENTS CXX)   # Open MPI: the campaigns over ranks
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # libhdf5 (libhdf5-dev): a campaign's per-run tables and shards
find_package(OpenSSL REQUIRED)              # libcrypto: the SHA-256 digest a shard records
find_package(benchmark QUIET)
# The benchmarks (bench/, `etalon bench`) compile GiNaC's unsimplified kernels, megabytes of C:
# -DETALON_BENCH=OFF leaves them out (the one_file_law scratch build does).
option(ETALON_BENCH "build bench/ and etalon bench (needs Google Benchmark)" ON)
if(NOT ETALON_BENCH)
  set(benchmark_FOUND FALSE)
endif()

# The pipeline, in dependency order: each stage sees only the ones before it
# (runtime/ and generated/ never see symbolic/; runtime/ never sees verify/). Enforced by per-target
# include roots (cmake/etalon_stage.cmake) and the `layering` test (tests/layering_check.sh).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(etalon_stage)
add_subdirectory(generated)   # header-only, standard headers only
add_subdirectory(symbolic)    # GiNaC: derive, prove, emit generated/
# AddressSanitizer + UndefinedBehaviorSanitizer for the runtime, verify and CLI tests (CI's second
# build, scripts/quickstart test; the target `sanitized_suite` and the CTest label `sanitize`).
# From here on only: the computer algebra of symbolic/ is not what the sanitizers are for, and with
# its flags unchanged its objects are the Release build's (ccache), not a second compilation.
if(ETALON_SANITIZE)
  # -O1 (after the build type's -O3: the last wins): the instrumented objects compile in about half
  # the time, and -O1 is the optimization AddressSanitizer's documentation suggests.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
add_subdirectory(runtime)     # flight (Eigen, generated/), simulation and design on top of it
add_subdirectory(verify)      # Simbody and MuJoCo cross-checks
add_subdirectory(traceability)  # each equation to its code, kernel and tests, scanned from the sources
# The HTML page on top of verify/, traceability/ and the campaigns. Its objects go to build/report_library:
# build/report is where `scripts/quickstart run` writes the page, a directory the report replaces whole.
add_subdirectory(report report_library)
add_subdirectory(app)         # the etalon command
# The Python package etalon (pybind11) over the runtime libraries, beside the command (docs/python.md).
# Not in the sanitized build: an instrumented extension module needs the sanitizer runtime preloaded
# into the interpreter, and what it binds is the runtime the sanitized suite already runs.
option(ETALON_PYTHON "build the Python package etalon (needs pybind11-dev, python3-dev, python3-numpy)" ON)
if(ETALON_PYTHON AND NOT ETALON_SANITIZE)
  add_subdirectory(python)
endif()
include(etalon_package)       # cmake --install: find_package(etalon), etalon::runtime

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
