<!-- The simulated tabletop and Kinect v2: /kinect2/qhd/* topics, tf (world, table, camera, mico_base, user_view,
     robot_view), /sim/reset_scene and /sim/get_objects. Parameters: config/world.yaml. -->
<launch>
  <arg name="seed" default="0"/>
  <arg name="num_objects" default="0"/>
  <arg name="rate" default="1.0"/>
  <arg name="depth_encoding" default="32FC1"/>
  <arg name="with_arm" default="true"/>
  <arg name="scene_spec_file" default=""/>  <!-- a scene.json (./ingress scene) to load instead of sampling -->
  <node pkg="ingress_ros1" type="kinect2_sim" name="kinect2_sim" output="screen" required="true">
    <rosparam file="$(find ingress_ros1)/config/world.yaml" command="load"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="num_objects" value="$(arg num_objects)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="depth_encoding" value="$(arg depth_encoding)"/>
    <param name="with_arm" value="$(arg with_arm)"/>
    <param name="scene_spec_file" value="$(arg scene_spec_file)"/>
  </node>
</launch>
