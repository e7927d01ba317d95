# Shared build mechanics for every hallway module.
#
# hallway_module(NAME DIR LIBS ...) builds hallway::NAME from every .cpp under
# DIR except *_test.cpp, *_slowtest.cpp and *_bench.cpp; then
#   *_test.cpp      -> hallway_NAME_tests      (CTest label "unit-NAME")
#   *_slowtest.cpp  -> hallway_NAME_slowtests  (CTest label "slow-NAME", not in the default run)
#   *_bench.cpp     -> hallway_NAME_bench      (Google Benchmark)
# Tests run with a fixed RapidCheck seed (RC_PARAMS=seed=20261213) so the
# default run is deterministic; override RC_PARAMS by hand to explore.
# Adding a file needs no CMake edit (globs are re-checked at build time).

# The OpenCV modules the engine uses (also what hallwayConfig.cmake finds).
set(HALLWAY_OPENCV_COMPONENTS core imgproc imgcodecs features2d video ximgproc)

add_library(hallway_flags INTERFACE)
add_library(hallway::flags ALIAS hallway_flags)
target_compile_options(hallway_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wno-missing-field-initializers)
if(HALLWAY_SANITIZE)
  target_compile_options(hallway_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(hallway_flags INTERFACE -fsanitize=address,undefined)
endif()
if(HALLWAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HALLWAY_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer, and the sanitizers, in every library the targets reach.
  target_compile_options(hallway_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(hallway_flags INTERFACE -fsanitize=address,undefined)
endif()

# The heavy third-party headers nearly every source includes, precompiled
# when HALLWAY_PCH is on: nlohmann-json, and Eigen and OpenCV's core for
# targets that link the engine (ENGINE), then EXTRA (CLI11, GoogleTest).
# The sources still include what they use. Each set of headers is
# precompiled once, by the first target that asks for it (hallway_engine
# for the libraries and benchmarks, hallway_engine_tests for the tests),
# and reused by the others (REUSE_FROM): 3 precompiled headers instead of
# one per target. Reuse needs the same flags, and every macro of the first
# target defined alike (gcc ignores the header otherwise, -Winvalid-pch;
# clang refuses): a target may add macros, not change one.
function(hallway_precompile target)
  cmake_parse_arguments(P "ENGINE" "" "EXTRA" ${ARGN})
  if(NOT HALLWAY_PCH)
    return()
  endif()
  set(headers <nlohmann/json.hpp>)
  if(P_ENGINE)
    list(APPEND headers <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp>)
  endif()
  list(APPEND headers ${P_EXTRA})
  string(MAKE_C_IDENTIFIER "${headers}" key)
  get_property(first GLOBAL PROPERTY HALLWAY_PCH_FROM_${key})
  if(first)
    target_precompile_headers(${target} REUSE_FROM ${first})
  else()
    target_precompile_headers(${target} PRIVATE ${headers})
    set_property(GLOBAL PROPERTY HALLWAY_PCH_FROM_${key} ${target})
  endif()
endfunction()

function(_hallway_glob out dir pattern)
  file(GLOB_RECURSE _files CONFIGURE_DEPENDS ${dir}/${pattern})
  list(SORT _files)
  set(${out} ${_files} PARENT_SCOPE)
endfunction()

function(hallway_add_tests name kind label)
  # kind: test | slowtest; remaining args: sources then LIBS ...
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT T_SOURCES)
    return()
  endif()
  set(exe hallway_${name}_${kind}s)
  add_executable(${exe} ${T_SOURCES})
  target_link_libraries(${exe} PRIVATE ${T_LIBS} hallway::flags GTest::gtest GTest::gtest_main
    rapidcheck rapidcheck_gtest)
  target_compile_definitions(${exe} PRIVATE HALLWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_LIBS MATCHES "hallway::")
    hallway_precompile(${exe} ENGINE EXTRA <gtest/gtest.h>)
  else()
    hallway_precompile(${exe} EXTRA <gtest/gtest.h>)
  endif()
  # One label per test ("unit-engine", "slow-sim", ...): ctest -L takes a
  # regex, so -L unit selects every unit test and -L 'unit-(engine|sim)' a
  # module's. (gtest_discover_tests does not forward list-valued properties.)
  gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${label}-${name}" ENVIRONMENT "RC_PARAMS=seed=20261213")
endfunction()

function(hallway_module name dir)
  cmake_parse_arguments(M "" "" "LIBS;PRIVATE_LIBS;TEST_LIBS" ${ARGN})
  _hallway_glob(all ${dir} "*.cpp")
  _hallway_glob(tests ${dir} "*_test.cpp")
  _hallway_glob(slowtests ${dir} "*_slowtest.cpp")
  _hallway_glob(benches ${dir} "*_bench.cpp")
  set(srcs ${all})
  foreach(f IN LISTS tests slowtests benches)
    list(REMOVE_ITEM srcs ${f})
  endforeach()
  if(NOT srcs)  # a module still being written: an empty library keeps the graph intact
    set(srcs ${CMAKE_CURRENT_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${srcs} "")
  endif()
  add_library(hallway_${name} STATIC ${srcs})
  add_library(hallway::${name} ALIAS hallway_${name})
  target_include_directories(hallway_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(hallway_${name} PUBLIC ${M_LIBS} PRIVATE hallway::flags ${M_PRIVATE_LIBS})
  hallway_precompile(hallway_${name} ENGINE)
  if(HALLWAY_BUILD_TESTS)
    hallway_add_tests(${name} test unit SOURCES ${tests} LIBS hallway::${name} ${M_TEST_LIBS})
    hallway_add_tests(${name} slowtest slow SOURCES ${slowtests} LIBS hallway::${name} ${M_TEST_LIBS})
  endif()
  if(HALLWAY_BUILD_BENCHMARKS AND benches)
    add_executable(hallway_${name}_bench ${benches})
    target_link_libraries(hallway_${name}_bench PRIVATE hallway::${name} ${M_TEST_LIBS} hallway::flags
      benchmark::benchmark benchmark::benchmark_main)
    hallway_precompile(hallway_${name}_bench ENGINE)
  endif()
endfunction()

# The engine consumes images, intrinsics and poses, exactly what a robot has:
# fail the configure step if it ever links a test-bed module, directly or
# through any library it links (the whole link closure), or if any engine
# source includes a test-bed header (worlds/, renderer/, sim/, tools/; only
# the engine's own tests and benchmarks may include tests/testing/).
set(_hallway_test_bed hallway::worlds hallway::renderer hallway::sim hallway::run hallway::sweep
  hallway_worlds hallway_renderer hallway_sim hallway_run hallway_sweep hallway)

function(_hallway_link_closure target out)
  set(seen ${${out}})
  foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libs ${target} ${prop})
    if(NOT libs)
      continue()
    endif()
    foreach(lib IN LISTS libs)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
      if(lib IN_LIST seen)
        continue()
      endif()
      list(APPEND seen ${lib})
      if(TARGET ${lib})
        _hallway_link_closure(${lib} seen)
      endif()
    endforeach()
  endforeach()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

function(hallway_check_engine_isolation)
  set(closure "")
  _hallway_link_closure(hallway_engine closure)
  foreach(forbidden IN LISTS _hallway_test_bed)
    if("${forbidden}" IN_LIST closure)
      message(FATAL_ERROR "hallway::engine must not link ${forbidden} (its link closure: ${closure})")
    endif()
  endforeach()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/*.h ${PROJECT_SOURCE_DIR}/engine/*.cpp)
  set(offenders "")
  foreach(f IN LISTS sources)
    file(STRINGS ${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<](worlds|renderer|sim|tools|tests)/")
    foreach(line IN LISTS includes)
      if(line MATCHES "tests/testing/" AND f MATCHES "_(test|slowtest|bench)\\.cpp$")
        continue()  # the engine's own tests use the reusable checkers
      endif()
      file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
      string(STRIP "${line}" line)
      list(APPEND offenders "${rel}: ${line}")
    endforeach()
  endforeach()
  if(offenders)
    list(JOIN offenders "\n  " text)
    message(FATAL_ERROR "engine/ must not include test-bed headers:\n  ${text}")
  endif()
endfunction()
