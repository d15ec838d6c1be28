<!-- The stack on a real robot, no simulator: grounding_server, mico_executor, dialogue_manager (+ echo_bridge),
     the camera's static tf and, given a URDF, robot_state_publisher. Start the Kinect2 driver (iai_kinect2
     kinect2_bridge) and the arm's driver first: mico_executor waits for the trajectory action and the joint states
     and says which it is still waiting for. Defaults: iai_kinect2's qhd topics, Kinova's m1n6s200 driver. -->
<launch>
  <!-- camera (iai_kinect2 kinect2_bridge) -->
  <arg name="color_topic" default="/kinect2/qhd/image_color_rect"/>
  <arg name="depth_topic" default="/kinect2/qhd/image_depth_rect"/>
  <arg name="info_topic" default="/kinect2/qhd/camera_info"/>
  <!-- the camera's pose: its optical frame at camera_xyz looking at camera_target, both in camera_parent (m) -->
  <arg name="camera_tf" default="true"/>  <!-- false: something else publishes camera_parent -> camera_frame -->
  <arg name="camera_parent" default="mico_base"/>
  <arg name="camera_frame" default="kinect2_rgb_optical_frame"/>
  <arg name="camera_xyz" default="-0.24 0.0 0.595"/>
  <arg name="camera_target" default="0.40 0.0 0.0"/>
  <!-- arm (Kinova's kinova_driver for the m1n6s200: control_msgs/FollowJointTrajectory, 6 arm joints) -->
  <arg name="trajectory_action" default="/m1n6s200/follow_joint_trajectory"/>
  <arg name="gripper_action" default=""/>  <!-- the fingers' FollowJointTrajectory server; "" = trajectory_action -->
  <arg name="joint_names" default="m1n6s200_joint_1 m1n6s200_joint_2 m1n6s200_joint_3 m1n6s200_joint_4 m1n6s200_joint_5 m1n6s200_joint_6 m1n6s200_joint_finger_1 m1n6s200_joint_finger_2"/>
  <arg name="joint_states_topic" default="/m1n6s200_driver/out/joint_state"/>
  <!-- a URDF file: loaded as robot_description with robot_state_publisher on joint_states_topic;
       "" = the arm's bringup publishes them (kinova_bringup does) -->
  <arg name="robot_description" default=""/>
  <arg name="wait_for_driver" default="30.0"/>
  <!-- the rest of the stack -->
  <arg name="grounding" default="true"/>
  <arg name="dialogue" default="true"/>
  <arg name="echo" default="true"/>
  <arg name="answer_timeout_s" default="15.0"/>
  <arg name="grounding_machine" default=""/>  <!-- host for grounding_server ("" = this one); see grounding.launch -->
  <arg name="grounding_env_loader" default="$(find ingress_ros1)/scripts/env_loader.sh"/>
  <arg name="grounding_user" default=""/>
  <arg name="device" default="auto"/>  <!-- the grounder's: auto | cpu | cuda -->

  <!-- every node below reads the camera and the joints under these names -->
  <remap from="/kinect2/qhd/image_color_rect" to="$(arg color_topic)"/>
  <remap from="/kinect2/qhd/image_depth_rect" to="$(arg depth_topic)"/>
  <remap from="/kinect2/qhd/camera_info" to="$(arg info_topic)"/>
  <remap from="/joint_states" to="$(arg joint_states_topic)"/>

  <node if="$(arg camera_tf)" pkg="ingress_ros1" type="camera_tf" name="camera_tf" output="screen">
    <param name="parent" value="$(arg camera_parent)"/>
    <param name="child" value="$(arg camera_frame)"/>
    <param name="xyz" value="$(arg camera_xyz)"/>
    <param name="target" value="$(arg camera_target)"/>
  </node>

  <group unless="$(eval robot_description == '')">
    <param name="robot_description" textfile="$(arg robot_description)"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="mico_state_publisher" respawn="true">
      <param name="publish_frequency" value="50.0"/>
    </node>
  </group>

  <node pkg="ingress_ros1" type="mico_executor" name="mico_executor" output="screen" respawn="true">
    <param name="trajectory_action" value="$(arg trajectory_action)"/>
    <param name="gripper_action" value="$(arg gripper_action)"/>
    <param name="driver_joint_names" value="$(arg joint_names)"/>
    <param name="wait_for_driver" value="$(arg wait_for_driver)"/>
  </node>

  <include if="$(arg grounding)" file="$(find ingress_ros1)/launch/grounding.launch">
    <arg name="machine" value="$(arg grounding_machine)"/>
    <arg name="env_loader" value="$(arg grounding_env_loader)"/>
    <arg name="user" value="$(arg grounding_user)"/>
    <arg name="device" value="$(arg device)"/>
  </include>
  <include if="$(arg dialogue)" file="$(find ingress_ros1)/launch/dialogue.launch">
    <arg name="echo" value="$(arg echo)"/>
    <arg name="answer_timeout_s" value="$(arg answer_timeout_s)"/>
  </include>
</launch>
