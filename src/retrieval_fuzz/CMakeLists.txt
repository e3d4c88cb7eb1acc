cmake_minimum_required(VERSION 3.10)
project(retrieval_fuzz)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS retrieval_core retrieval_ros octomap_fusion viewpoint_selection sensor_msgs)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)

catkin_package()

include_directories(fuzz ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${OCTOMAP_INCLUDE_DIRS})

# One target per input the robot side takes from outside; each is a fuzz/fuzz_<name>.cpp defining
# LLVMFuzzerTestOneInput and linked with what it exercises.
set(FUZZ_TARGETS scene_file cloud octomap)
set(FUZZ_LIBS_scene_file ${retrieval_core_LIBRARIES})
# The cloud checks are octomap_fusion's shell (a private header): the target carries its include folder.
set(FUZZ_LIBS_cloud octomap_fusion_server octomap_fusion_core ${catkin_LIBRARIES})
set(FUZZ_LIBS_octomap ${retrieval_ros_LIBRARIES} ${OCTOMAP_LIBRARIES})

# launch_scripts/fuzz.sh configures a clang build with -DRETRIEVAL_FUZZ=ON (and fuzzer-no-link +
# sanitizer flags for everything): then each target is also a libFuzzer binary fuzz_<name>.
option(RETRIEVAL_FUZZ "build the libFuzzer binaries (clang only)" OFF)
if(RETRIEVAL_FUZZ)
  foreach(name ${FUZZ_TARGETS})
    add_executable(fuzz_${name} fuzz/fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} ${FUZZ_LIBS_${name}})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# Seed corpus writer (clouds rendered by the simulator's camera): rosrun retrieval_fuzz
# retrieval_fuzz_write_seeds src/retrieval_fuzz/corpus
find_package(ur5e_bullet_sim QUIET)
if(ur5e_bullet_sim_FOUND AND NOT RETRIEVAL_FUZZ)
  add_executable(retrieval_fuzz_write_seeds tools/write_seeds.cpp)
  target_include_directories(retrieval_fuzz_write_seeds PRIVATE ${ur5e_bullet_sim_INCLUDE_DIRS})
  target_link_libraries(retrieval_fuzz_write_seeds ${ur5e_bullet_sim_LIBRARIES} ${octomap_fusion_LIBRARIES}
                        ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES})
endif()

if(CATKIN_ENABLE_TESTING)
  # Every target's seeds and found crashes replayed through it in the ordinary build (in .ci/run).
  foreach(name ${FUZZ_TARGETS})
    catkin_add_gtest(test_fuzz_replay_${name} test/replay_inputs.cpp fuzz/fuzz_${name}.cpp)
    target_compile_definitions(test_fuzz_replay_${name} PRIVATE
      FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}"
      FUZZ_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    target_link_libraries(test_fuzz_replay_${name} gtest_main ${FUZZ_LIBS_${name}})
  endforeach()
endif()
