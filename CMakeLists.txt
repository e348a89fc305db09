# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(meniscus VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Explicit coupled thermo-mechanical FE of solidifying steel in continuous-casting molds")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(MENISCUS_BUILD_TESTS "Build the ctest suite" ON)
option(MENISCUS_BUILD_BENCHMARKS "Build Google Benchmark micro-benchmarks" ON)
# The portable default targets the x86-64 baseline (SSE2: 2 lanes, no FMA), so a binary runs anywhere and gives
# the bits of the fingerprint gold files. ON (the `native` preset) compiles for the building machine's CPU: AVX2
# gives 4 lanes and FMA contracts a·b + c, which moves results at round-off (docs/performance.md gives the figures).
option(MENISCUS_NATIVE "Compile for this machine's instruction set (-march=native)" OFF)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(METIS REQUIRED)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Meniscus needs a parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(Gmsh REQUIRED)
find_package(GSL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 QUIET)
find_package(fmt REQUIRED)
find_package(SuiteSparse REQUIRED)  # CHOLMOD and UMFPACK: the implicit direct solvers (docs/implicit.md)

if(MENISCUS_NATIVE)
  add_compile_options(-march=native)
endif()

# Warnings as errors on our own code only (imported targets are SYSTEM includes).
add_library(meniscus_warnings INTERFACE)
target_compile_options(meniscus_warnings INTERFACE -Wall -Wextra -Werror)

# Every area is its own small static library so that a broken area never blocks the build of another;
# `meniscus::meniscus` links them all.
add_subdirectory(src)
add_subdirectory(apps)

if(MENISCUS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MENISCUS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
