cmake_minimum_required(VERSION 3.10)
project(retrieval_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs trajectory_msgs actionlib_msgs)

# Globbed with CONFIGURE_DEPENDS so that a new .msg/.srv/.action re-runs CMake on the next build
# (catkin's DIRECTORY form only looks once, at the first configure).
foreach(kind msg srv action)
  file(GLOB ${kind}_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${kind} ${kind}/*.${kind})
endforeach()
add_message_files(DIRECTORY msg FILES ${msg_files})
add_service_files(DIRECTORY srv FILES ${srv_files})
add_action_files(DIRECTORY action FILES ${action_files})
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs trajectory_msgs actionlib_msgs)

# Conversions between these messages and the cores' types live in retrieval_ros.
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs trajectory_msgs actionlib_msgs)
