cmake_minimum_required(VERSION 3.10)
project(retrieval_bringup)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
