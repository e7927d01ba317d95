# hallway::sim — trajectories, camera rig, sequences on disk, truth under
# incomplete knowledge, scoring. libpng directly for the sequence writer's
# PNG encoder (sim/png_writer.h: a fixed row filter halves encoding time).
find_package(PNG REQUIRED)
hallway_module(sim ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS hallway::renderer hallway::worlds hallway::engine
  PRIVATE_LIBS PNG::PNG
  TEST_LIBS hallway::testing)
