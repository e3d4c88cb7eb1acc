cmake_minimum_required(VERSION 3.10)
project(retrieval_bringup C)

find_package(catkin REQUIRED)
catkin_package()

# Preloaded by the launch scripts: binds every "any address" socket (roscpp's XML-RPC server) to loopback.
add_library(retrieval_loopback_bind SHARED src/loopback_bind.c)
target_compile_options(retrieval_loopback_bind PRIVATE -Wall -Wextra)
target_link_libraries(retrieval_loopback_bind ${CMAKE_DL_LIBS})

install(TARGETS retrieval_loopback_bind LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
