cmake_minimum_required(VERSION 3.0.2)
project(ingress_ros1)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs
  actionlib_msgs trajectory_msgs visualization_msgs)

catkin_python_setup()

add_service_files(DIRECTORY srv)
add_action_files(DIRECTORY action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs actionlib_msgs trajectory_msgs
  visualization_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs actionlib_msgs
  trajectory_msgs visualization_msgs)

