cmake_minimum_required(VERSION 3.25)
project(flyer VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism: no fused multiply-add contraction, no host-specific instructions.
add_compile_options(-ffp-contract=off)
# -Wno-restrict: GCC 12 reports a false positive for "literal" + std::string (GCC bug 105651).
set(FLYER_WARNINGS -Wall -Wextra -Wmissing-declarations -Wno-restrict)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(cxxopts REQUIRED)

enable_testing()

add_subdirectory(src/core)
add_subdirectory(src/model)
add_subdirectory(src/recording)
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
add_subdirectory(bench)
