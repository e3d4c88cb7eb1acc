cmake_minimum_required(VERSION 3.13)
project(retrieval_sim_adapters)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS retrieval_core ur5e_bullet_sim octomap_fusion)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES retrieval_sim_adapters
  CATKIN_DEPENDS retrieval_core ur5e_bullet_sim octomap_fusion
  DEPENDS EIGEN3
)

# ROS-free like the cores it binds: only the core targets and their include folders.
file(GLOB SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(retrieval_sim_adapters ${SOURCES})
target_include_directories(retrieval_sim_adapters PUBLIC include ${retrieval_core_INCLUDE_DIRS}
                           ${ur5e_bullet_sim_INCLUDE_DIRS} ${octomap_fusion_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
                           ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(retrieval_sim_adapters ur5e_bullet_sim_core octomap_fusion_core retrieval_core_core)
retrieval_ros_free(retrieval_sim_adapters)

install(TARGETS retrieval_sim_adapters ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
