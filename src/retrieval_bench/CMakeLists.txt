cmake_minimum_required(VERSION 3.13)
project(retrieval_bench)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS retrieval_core retrieval_planner retrieval_sim_adapters)
find_package(ompl REQUIRED)

catkin_python_setup()
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES retrieval_bench_core
  CATKIN_DEPENDS retrieval_core retrieval_planner retrieval_sim_adapters
)

# The engine of one run (a scene x method through RetrievalSession on the in-process robot): ROS-free.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(retrieval_bench_core ${CORE_SOURCES})
target_include_directories(retrieval_bench_core PUBLIC include ${retrieval_planner_INCLUDE_DIRS}
                           ${retrieval_sim_adapters_INCLUDE_DIRS})
target_link_libraries(retrieval_bench_core ${retrieval_planner_LIBRARIES} ${retrieval_sim_adapters_LIBRARIES})
retrieval_ros_free(retrieval_bench_core)

# One run per process (scripts/bench runs many side by side).
add_executable(retrieval_bench_run tools/retrieval_bench_run.cpp)
target_include_directories(retrieval_bench_run PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(retrieval_bench_run retrieval_bench_core ${OMPL_LIBRARIES})

# Where an object alone is retrievable per cabinet mount (f_orp's path replayed in the simulator).
add_executable(retrieval_reach_survey tools/retrieval_reach_survey.cpp tools/reach_survey.cpp)
target_link_libraries(retrieval_reach_survey retrieval_bench_core ${OMPL_LIBRARIES})

catkin_install_python(PROGRAMS scripts/bench DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS retrieval_bench_core retrieval_bench_run retrieval_reach_survey ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Python tests of the front (tables builder, a 3-scene run, resume, shard + merge); they run the
  # built retrieval_bench_run, so they depend on it.
  file(GLOB PY_TESTS CONFIGURE_DEPENDS test/test_*.py)
  foreach(py_test ${PY_TESTS})
    get_filename_component(name ${py_test} NAME_WE)
    catkin_run_tests_target(python ${name} rosunit-${name}.xml
      # One string: catkin's run_tests.py takes each COMMAND argument as a shell command of its own.
      COMMAND "/usr/bin/python3 ${py_test} --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-${name}.xml"
      DEPENDENCIES retrieval_bench_run)
  endforeach()
endif()
