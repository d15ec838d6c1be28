<?xml version="1.0"?>
<package format="2">
  <name>control_msgs</name>
  <version>1.5.2</version>
  <description>The part of control_msgs (ROS 1, 1.5) that INGRESS drives an arm with: FollowJointTrajectory and
    JointTolerance, field for field as upstream so that the md5 sums match a real driver's.</description>
  <maintainer email="maintainers@ingress-ros1.org">INGRESS ROS 1 maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>trajectory_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
