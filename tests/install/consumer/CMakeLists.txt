# A project outside the tree that uses the installed engine as users will:
# find_package(hallway) and link hallway::engine.
cmake_minimum_required(VERSION 3.25)
project(hallway_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(hallway 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hallway::engine)
