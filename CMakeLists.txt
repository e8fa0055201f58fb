cmake_minimum_required(VERSION 3.25)
project(flyer VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Each target's sources compiled in batches (CMake's unity build): from a clean clone on 2 cores
# the Release build takes 147 s with Ninja instead of 350 s file by file with Makefiles
# (bench/build_bench.sh, docs/PERFORMANCE.md "build"), the same bits (a flight's recording and a
# seeded run's checkpoint compared). -DCMAKE_UNITY_BUILD=OFF builds file by file, which is
# quicker after a one-file edit and catches a source that compiles only beside its batch.
set(CMAKE_UNITY_BUILD ON CACHE BOOL "Compile each target's sources in batches")

# Determinism: no fused multiply-add contraction, no host-specific instructions.
add_compile_options(-ffp-contract=off)
set(FLYER_WARNINGS -Wall -Wextra -Wmissing-declarations)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports a false positive for "literal" + std::string (GCC bug 105651).
  list(APPEND FLYER_WARNINGS -Wno-restrict)
endif()

# Sanitizer builds (tools/test.sh --sanitize address,undefined | thread): every target of ours
# instrumented; a UBSan report aborts, so it fails the test that caused it.
set(FLYER_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread")
if(FLYER_SANITIZE)
  # -O1 and line tables only: the usual sanitizer build, half the compile time of -O2 -g.
  add_compile_options(-fsanitize=${FLYER_SANITIZE} -fno-omit-frame-pointer -O1
                      $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=${FLYER_SANITIZE})
  if(FLYER_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
# The libFuzzer targets (fuzz/, tools/fuzz.sh) need clang: the libraries get the coverage
# instrumentation, the fuzz targets libFuzzer's main.
option(FLYER_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(FLYER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLYER_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
option(FLYER_BENCH "Build the benchmarks" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(cxxopts REQUIRED)

enable_testing()

add_subdirectory(src/core)
add_subdirectory(src/model)
add_subdirectory(src/recording)
add_subdirectory(src/export)
add_subdirectory(src/sim)
add_subdirectory(src/evolve)
add_subdirectory(src/render)
add_subdirectory(src/experiments)
add_subdirectory(src/jobs)

# The MPI evaluator: on when OpenMPI is found (tools/bootstrap.sh installs it).
find_package(MPI COMPONENTS CXX QUIET)
option(FLYER_WITH_MPI "Build the MPI evaluation backend" ${MPI_CXX_FOUND})
if(FLYER_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_subdirectory(src/evolve/mpi)
endif()
add_subdirectory(apps/flyer)
add_subdirectory(tests)
if(FLYER_BENCH)
  add_subdirectory(bench)
endif()
if(FLYER_FUZZ)
  add_subdirectory(fuzz)
endif()
