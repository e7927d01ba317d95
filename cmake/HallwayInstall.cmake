# Install rules: hallway::engine as a CMake package.
#
#   cmake --install build --prefix /opt/hallway
#   # in a consumer:  find_package(hallway REQUIRED)  target_link_libraries(app PRIVATE hallway::engine)
#
# Installs libhallway_engine.a, the engine's headers under include/engine/
# (so that #include "engine/aos/extract_aos.h" works as in the tree) and
# lib/cmake/hallway/hallwayConfig.cmake, which finds the engine's three
# dependencies (Eigen, nlohmann-json, OpenCV). The test bed is not installed.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(hallway_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(hallway_flags PROPERTIES EXPORT_NAME flags)
target_include_directories(hallway_engine PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS hallway_engine hallway_flags EXPORT hallwayTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
set(_hallway_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hallway)
install(EXPORT hallwayTargets NAMESPACE hallway:: DESTINATION ${_hallway_cmake_dir})
list(JOIN HALLWAY_OPENCV_COMPONENTS " " HALLWAY_OPENCV_COMPONENTS_TEXT)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hallwayConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hallwayConfig.cmake INSTALL_DESTINATION ${_hallway_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hallwayConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hallwayConfig.cmake ${PROJECT_BINARY_DIR}/hallwayConfigVersion.cmake
  DESTINATION ${_hallway_cmake_dir})
