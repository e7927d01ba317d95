# hallway::renderer — Embree ray casting and OSMesa rasterization, headless.
hallway_module(renderer ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS hallway::worlds ${OpenCV_LIBS} Threads::Threads
  TEST_LIBS hallway::testing
  PRIVATE_LIBS embree PkgConfig::OSMESA)
