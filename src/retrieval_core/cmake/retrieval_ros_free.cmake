# retrieval_ros_free(TARGET): the build side of DESIGN.md §3's rule "ROS-free cores, thin ROS
# shells". Call it after the target's last target_link_libraries / include call. Configuring fails
# when the target links a ROS library (roscpp, actionlib, tf2, nodelet, ...) or a shell target of the
# workspace (*_server, *_nodelet, *_node), or sees a ROS include folder (the workspace's generated
# messages, /opt/ros); and the linker then refuses any symbol the target does not resolve itself, so
# a ROS call in a core source fails to link even though Debian's ROS headers lie in /usr/include
# (launch_scripts/check_layering.py catches the #include itself).
function(retrieval_ros_free target)
  set(ros_libs "roscpp|rosconsole|rostime|cpp_common|xmlrpcpp|roscpp_serialization|actionlib|nodelet|nodeletlib|bondcpp|class_loader|pluginlib|tf2_ros|tf2|message_filters|roslib|rospack|rosbag|image_transport|kdl_parser|urdf")
  get_target_property(libs ${target} LINK_LIBRARIES)
  if(libs)
    foreach(lib ${libs})
      if(TARGET ${lib})
        if(lib MATCHES "_(server|nodelet|node|shell)$")
          message(FATAL_ERROR "${target} is ROS-free (DESIGN.md §3) but links the shell target ${lib}")
        endif()
      elseif(lib MATCHES "(^|/)(lib)?(${ros_libs})(\\.so.*|\\.a)?$")
        message(FATAL_ERROR "${target} is ROS-free (DESIGN.md §3) but links the ROS library ${lib}")
      endif()
    endforeach()
  endif()
  get_target_property(dirs ${target} INCLUDE_DIRECTORIES)
  if(dirs)
    foreach(dir ${dirs})
      if((CATKIN_DEVEL_PREFIX AND dir STREQUAL "${CATKIN_DEVEL_PREFIX}/include") OR dir MATCHES "^/opt/ros")
        message(FATAL_ERROR "${target} is ROS-free (DESIGN.md §3) but sees the ROS include folder ${dir}")
      endif()
    endforeach()
  endif()
  get_target_property(type ${target} TYPE)
  # Sanitized shared libraries (fuzz.sh, sanitize.sh) leave the sanitizer runtime's symbols to the
  # executable that links them: there the check cannot hold.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  if(type STREQUAL "SHARED_LIBRARY" AND NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}" MATCHES "-fsanitize")
    target_link_options(${target} PRIVATE "LINKER:--no-undefined")
  endif()
endfunction()
