<?xml version="1.0"?>
<package format="2">
  <name>ingress_ros1</name>
  <version>0.1.0</version>
  <description>INGRESS on ROS 1: interactive visual grounding of referring expressions for pick-and-place with a Kinova MICO arm.</description>
  <maintainer email="maintainers@ingress-ros1.org">INGRESS ROS 1 maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>rostest</test_depend>
</package>
