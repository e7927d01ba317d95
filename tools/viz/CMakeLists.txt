# hallway::viz — what the engine did, for people: the row of three pictures
# per frame (the seed's figures 5 to 8), a video of a run, and the static
# report page of evaluations and sweeps. Used by `hallway viz`, `hallway
# report` and `hallway demo` (tools/cmd_*.cpp); at the tools layer (uses sim).
#
# The page's HTML, CSS and script are report_page.html, compiled into the
# binary; its chart library is Debian's libjs-chart.js, copied beside the
# page at report time (HALLWAY_CHART_JS, overridden by `--chart-js`).
set(HALLWAY_CHART_JS /usr/share/javascript/chart.js/chart.min.js CACHE FILEPATH "Chart.js (Debian libjs-chart.js) copied beside each report")
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report_page.html report_page)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report_page.html)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/report_page.inc
  CONTENT "// Generated from tools/viz/report_page.html by CMake.\nR\"hallway_page(@report_page@)hallway_page\"\n" @ONLY)

# The video writer and reader (FFmpeg backend); the engine does not need them.
find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
hallway_module(viz ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS hallway::sweep hallway::sim hallway::engine opencv_videoio)
target_include_directories(hallway_viz PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(hallway_viz PRIVATE HALLWAY_CHART_JS="${HALLWAY_CHART_JS}")
