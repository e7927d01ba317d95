# Fuzz targets for every reader of user input (issue 15), built with
# -DHALLWAY_FUZZ=ON by clang (libFuzzer from Debian's libclang-rt-14-dev),
# every library instrumented with ASan and UBSan too (HallwayTargets.cmake).
# Each target checks fuzz_check.h's contract: read, or one short line of
# InputError. CTest: fuzz.NAME (label unit-fuzz) runs it for a few seconds,
# fuzz_long.NAME (label slow-fuzz) for HALLWAY_FUZZ_LONG_SECONDS (600).
# Seed corpora come from hallway_fuzz_seeds (files our own code writes).
add_executable(hallway_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(hallway_fuzz_seeds PRIVATE hallway::sim hallway::worlds hallway::engine hallway::flags)

set(HALLWAY_FUZZ_SECONDS 5 CACHE STRING "Seconds each fuzz target runs in the default test run")
set(HALLWAY_FUZZ_LONG_SECONDS 600 CACHE STRING "Seconds each fuzz target runs in the slow-fuzz run")
foreach(target world_spec psm aos camera truth pose_text cli_args manifest png)
  set(exe hallway_fuzz_${target})
  add_executable(${exe} fuzz_${target}.cpp)
  target_link_libraries(${exe} PRIVATE hallway::sim hallway::worlds hallway::engine hallway::flags)
  target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${target} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${exe}>
    $<TARGET_FILE:hallway_fuzz_seeds> ${CMAKE_CURRENT_BINARY_DIR}/work ${target} ${HALLWAY_FUZZ_SECONDS})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS unit-fuzz TIMEOUT 300)
  add_test(NAME fuzz_long.${target} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${exe}>
    $<TARGET_FILE:hallway_fuzz_seeds> ${CMAKE_CURRENT_BINARY_DIR}/work ${target} ${HALLWAY_FUZZ_LONG_SECONDS})
  set_tests_properties(fuzz_long.${target} PROPERTIES LABELS slow-fuzz TIMEOUT 3600)
endforeach()
# The command line's parsers live in the binary's own sources.
target_sources(hallway_fuzz_cli_args PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli_util.cpp)
target_link_libraries(hallway_fuzz_cli_args PRIVATE CLI11::CLI11)
