# hallway::sim — trajectories, camera rig, sequences on disk, truth under
# incomplete knowledge, scoring.
hallway_module(sim ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS hallway::renderer hallway::worlds hallway::engine
  TEST_LIBS hallway::testing)
