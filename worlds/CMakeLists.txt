# hallway::worlds — procedural corridor worlds, their exact PSM, meshes,
# materials, and assimp import/export.
hallway_module(worlds ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS hallway::engine
  TEST_LIBS hallway::testing
  PRIVATE_LIBS Boost::headers assimp::assimp opencv_imgcodecs)
