# cmake -DSOURCE_DIR=... -DWORK_DIR=... [-DLAUNCHER=ccache] -P install_test.cmake
#
# Configures the tree with HALLWAY_ENGINE_ONLY=ON (the engine alone: OpenCV,
# Eigen, nlohmann-json), builds and installs it into WORK_DIR/prefix, then
# configures and builds tests/install/consumer against that prefix with
# find_package(hallway) and runs it. Any failing step fails the test.
foreach(v SOURCE_DIR WORK_DIR)
  if(NOT ${v})
    message(FATAL_ERROR "install_test: ${v} is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(NOT JOBS)
  set(JOBS 2)
endif()

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install_test: ${name} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "install_test: ${name}: ok")
endfunction()

step("configure the engine alone" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/engine -DHALLWAY_ENGINE_ONLY=ON
     -DCMAKE_BUILD_TYPE=Release ${launcher})
step("build the engine" ${CMAKE_COMMAND} --build ${WORK_DIR}/engine -j ${JOBS})
step("install the engine" ${CMAKE_COMMAND} --install ${WORK_DIR}/engine --prefix ${WORK_DIR}/prefix)
if(EXISTS ${WORK_DIR}/prefix/include/worlds OR EXISTS ${WORK_DIR}/prefix/include/sim)
  message(FATAL_ERROR "install_test: the test bed's headers were installed")
endif()
step("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
     -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release ${launcher})
step("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
step("run the consumer" ${WORK_DIR}/consumer/consumer)
