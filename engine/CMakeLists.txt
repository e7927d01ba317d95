# hallway::engine — the model types (PSM, AOS), geometry, the counter-based
# RNG, AOS extraction and (later) the vision front end and Bayesian filter.
hallway_module(engine ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  TEST_LIBS hallway::testing)
target_include_directories(hallway_engine SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
