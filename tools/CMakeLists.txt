# The `hallway` command line: one binary, one file per subcommand (cmd_*.cpp).
# sweep/: the library behind `hallway sweep` (hallway::sweep).
# viz/: rows of three, videos and the report page (hallway::viz).
add_subdirectory(sweep)
add_subdirectory(viz)
file(GLOB tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT tool_sources)
add_executable(hallway ${tool_sources})
target_link_libraries(hallway PRIVATE hallway::viz hallway::sweep hallway::sim hallway::renderer hallway::worlds hallway::engine
  CLI11::CLI11 hallway::flags)
