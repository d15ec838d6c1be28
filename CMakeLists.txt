cmake_minimum_required(VERSION 3.0.2)
project(ingress_ros1)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs
  actionlib_msgs trajectory_msgs visualization_msgs)

catkin_python_setup()

add_service_files(DIRECTORY srv)
add_action_files(DIRECTORY action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs actionlib_msgs trajectory_msgs
  visualization_msgs)

# the project's venv and WordNet for whoever sources the workspace (nodes run under /usr/bin/python3)
catkin_add_env_hooks(50.ingress_ros1 SHELLS sh DIRECTORY ${PROJECT_SOURCE_DIR}/env-hooks)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs actionlib_msgs
  trajectory_msgs visualization_msgs)


# Installed: the nodes (shebang fixed by catkin), and the files they find through ingress_ros1.paths.
catkin_install_python(PROGRAMS nodes/camera_tf nodes/dialogue_manager nodes/echo_bridge nodes/grounding_server
  nodes/kinect2_sim nodes/mico_executor DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch config models urdf rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# catkin_make run_tests: every rostest launch file in test/ros/ (make test runs the same through pytest).
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB ROS_TESTS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${ROS_TESTS})
    add_rostest(${t})
  endforeach()
endif()
