<!-- The whole stack: simulated world + camera + MICO driver (sim:=true), robot_state_publisher, grounding_server,
     mico_executor, dialogue_manager, echo_bridge (echo:=true), RViz (rviz:=true).
     Real hardware: sim:=false and the iai_kinect2 driver publishing /kinect2/qhd/*; a real arm driver serving
     arm_action (control_msgs/FollowJointTrajectory) and /joint_states; launch/robot.launch is made for that. -->
<launch>
  <arg name="sim" default="true"/>
  <arg name="seed" default="0"/>
  <arg name="num_objects" default="0"/>
  <arg name="scene_spec_file" default=""/>
  <arg name="rate" default="2.0"/>
  <arg name="echo" default="true"/>
  <arg name="rviz" default="false"/>
  <arg name="arm_action" default="/mico/follow_joint_trajectory"/>
  <arg name="answer_timeout_s" default="15.0"/>

  <group if="$(arg sim)">
    <include file="$(find ingress_ros1)/launch/sim.launch">
      <arg name="seed" value="$(arg seed)"/>
      <arg name="num_objects" value="$(arg num_objects)"/>
      <arg name="rate" value="$(arg rate)"/>
      <arg name="with_arm" value="true"/>
      <arg name="scene_spec_file" value="$(arg scene_spec_file)"/>
    </include>
  </group>

  <param name="robot_description" textfile="$(find ingress_ros1)/urdf/mico.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="mico_state_publisher" respawn="true">
    <param name="publish_frequency" value="50.0"/>
  </node>
  <node pkg="ingress_ros1" type="mico_executor" name="mico_executor" output="screen" respawn="true">
    <param name="trajectory_action" value="$(arg arm_action)"/>
  </node>
  <include file="$(find ingress_ros1)/launch/grounding.launch"/>
  <include file="$(find ingress_ros1)/launch/dialogue.launch">
    <arg name="echo" value="$(arg echo)"/>
    <arg name="answer_timeout_s" value="$(arg answer_timeout_s)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find ingress_ros1)/rviz/ingress.rviz"/>
</launch>
