# Cross-module tests. Unit tests live beside the code they test; here:
#   testing/   hallway::testing, reusable invariant checkers (ExpectValidPsm, ...)
#   property/  RapidCheck properties over generated worlds (default run)
#   e2e/       render -> sim -> engine end-to-end checks (*_slowtest.cpp: label "slow")
#   cli/       the built `hallway` binary run as a child process (label "unit-cli")
# (testing/invariants.cpp and free_space_reach.cpp are hallway::checks, built in tools/sweep: no GoogleTest.)
file(GLOB_RECURSE testing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/testing/*.cpp)
list(FILTER testing_sources EXCLUDE REGEX "/testing/(invariants|free_space_reach)\\.cpp$")
add_library(hallway_testing STATIC ${testing_sources})
add_library(hallway::testing ALIAS hallway_testing)
target_include_directories(hallway_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hallway_testing PUBLIC hallway::checks hallway::engine GTest::gtest rapidcheck PRIVATE hallway::flags)

# Every .cpp under property/ (tests and their helpers, such as the expected
# AOS signatures derived from layout graphs).
file(GLOB_RECURSE property_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/property/*.cpp)
hallway_add_tests(property test unit SOURCES ${property_sources}
  LIBS hallway::sim hallway::renderer hallway::worlds hallway::engine hallway::testing)

file(GLOB_RECURSE e2e_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*_slowtest.cpp)
hallway_add_tests(e2e slowtest slow SOURCES ${e2e_sources}
  LIBS hallway::sim hallway::renderer hallway::worlds hallway::engine hallway::testing)

# The command line as users run it: the tests start the built binary.
file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
hallway_add_tests(cli test unit SOURCES ${cli_sources} LIBS nlohmann_json::nlohmann_json hallway::viz)
target_compile_definitions(hallway_cli_tests PRIVATE HALLWAY_CLI="$<TARGET_FILE:hallway>")
add_dependencies(hallway_cli_tests hallway)

# The engine's stages on rendered frames (the tests render; the engine only
# reads images, intrinsics and poses).
file(GLOB_RECURSE engine_stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
list(FILTER engine_stage_sources EXCLUDE REGEX "_slowtest\\.cpp$")
hallway_add_tests(engine_stages test unit SOURCES ${engine_stage_sources}
  LIBS hallway::sim hallway::renderer hallway::worlds hallway::engine hallway::testing)

# hallway::engine alone, installed and found by a project outside the tree
# (tests/install/consumer). Configures and builds the engine from scratch in
# a scratch folder, so it is slow (label "slow-install").
add_test(NAME install.EngineAloneInstallsAndIsFoundByAConsumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
          -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.EngineAloneInstallsAndIsFoundByAConsumer PROPERTIES LABELS slow-install TIMEOUT 900)

# Fuzz targets of every reader (-DHALLWAY_FUZZ=ON, clang; labels unit-fuzz, slow-fuzz).
if(HALLWAY_FUZZ)
  add_subdirectory(fuzz)
endif()

# The report page in headless Chromium (installs Debian's chromium when
# missing and run as root): loads without a JavaScript error, its charts
# drawn and its images loaded, and a screenshot taken.
add_test(NAME report.PageLoadsInHeadlessChromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:hallway> ${CMAKE_CURRENT_BINARY_DIR}/report_browser_test)
set_tests_properties(report.PageLoadsInHeadlessChromium PROPERTIES LABELS slow-report TIMEOUT 900)
