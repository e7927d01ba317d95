# The `hallway` command line: one binary, one file per subcommand (cmd_*.cpp).
# run/: the engine over a sequence and its score (hallway::run).
# sweep/: the library behind `hallway sweep` (hallway::sweep).
add_subdirectory(run)
# viz/: rows of three, videos and the report page (hallway::viz).
add_subdirectory(sweep)
add_subdirectory(viz)
file(GLOB tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT tool_sources)
add_executable(hallway ${tool_sources})
target_link_libraries(hallway PRIVATE hallway::viz hallway::sweep hallway::run hallway::sim hallway::renderer hallway::worlds hallway::engine
  CLI11::CLI11 hallway::flags)
hallway_precompile(hallway ENGINE EXTRA <CLI/CLI.hpp>)
