# hallway::sweep — sweeps of sampled worlds: the sweep file, one case's
# pipeline, child processes, the run, shrinking and the summary. Used by
# `hallway sweep` (tools/cmd_sweep.cpp); at the tools layer (uses sim).
#
# hallway::checks — the model invariants as plain functions
# (tests/testing/invariants.h, no GoogleTest): the truth checks of the sweep
# and, through hallway::testing, the Expect* checkers of the tests.
add_library(hallway_checks STATIC ${PROJECT_SOURCE_DIR}/tests/testing/invariants.cpp ${PROJECT_SOURCE_DIR}/tests/testing/free_space_reach.cpp)
add_library(hallway::checks ALIAS hallway_checks)
target_include_directories(hallway_checks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hallway_checks PUBLIC hallway::engine PRIVATE hallway::flags)

hallway_module(sweep ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS hallway::run hallway::sim hallway::renderer hallway::worlds hallway::engine hallway::checks
  TEST_LIBS hallway::testing)

# The Slurm scripts on a single-node Slurm on this machine (installs
# slurm-wlm and munge when missing; needs root). Not in the default run.
if(HALLWAY_BUILD_TESTS)
  add_test(NAME slow-slurm.local_sweep COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/slurm/test_local_slurm.sh $<TARGET_FILE:hallway>)
  set_tests_properties(slow-slurm.local_sweep PROPERTIES LABELS slow-slurm TIMEOUT 1500)
endif()
