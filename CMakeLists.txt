cmake_minimum_required(VERSION 3.25)
# The version is written once, in engine/core/version.h.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/engine/core/version.h _hallway_version REGEX "kVersion = \"[0-9.]+\"")
string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" _hallway_version "${_hallway_version}")
project(hallway VERSION ${_hallway_version} LANGUAGES CXX)

# hallway: a synthetic test bed for indoor scene understanding (worlds,
# renderer, sim) and the engine it tests (PSM + AOS). See README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HALLWAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HALLWAY_BUILD_TESTS "Build the tests" ON)
option(HALLWAY_BUILD_BENCHMARKS "Build the benchmarks" ON)
# Precompiled headers of the heavy third-party headers (nlohmann-json, Eigen,
# OpenCV core; CLI11 in the binary, GoogleTest in the tests): a fresh build
# (CI) spends about a fifth less CPU. Off by default under a compiler
# launcher such as ccache, which caches no precompiled header.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_hallway_pch_default OFF)
else()
  set(_hallway_pch_default ON)
endif()
option(HALLWAY_PCH "Precompile the heavy third-party headers" ${_hallway_pch_default})
# The engine alone (hallway::engine, installable), without the test bed:
# needs only OpenCV, Eigen and nlohmann-json; no tests, no benchmarks.
option(HALLWAY_ENGINE_ONLY "Configure and build hallway::engine alone" OFF)
# dev.sh's sanitized build (clang): the unit tests and the fuzz targets.
option(HALLWAY_FUZZ "Build the fuzz targets (tests/fuzz; clang with libFuzzer), every library and test under ASan/UBSan" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HallwayTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS ${HALLWAY_OPENCV_COMPONENTS})
if(HALLWAY_ENGINE_ONLY)
  set(HALLWAY_BUILD_TESTS OFF)
  set(HALLWAY_BUILD_BENCHMARKS OFF)
  add_subdirectory(engine)
  hallway_check_engine_isolation()
  include(HallwayInstall)
  return()
endif()
find_package(Boost 1.74 REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
if(HALLWAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  include(GoogleTest)
endif()
if(HALLWAY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Dependency direction: engine <- worlds <- renderer <- sim <- tools.
# The engine links none of the test-bed targets (checked below).
add_subdirectory(engine)
add_subdirectory(worlds)
add_subdirectory(renderer)
add_subdirectory(sim)
add_subdirectory(tools)
if(HALLWAY_BUILD_TESTS)
  add_subdirectory(tests)
endif()

hallway_check_engine_isolation()
include(HallwayInstall)
