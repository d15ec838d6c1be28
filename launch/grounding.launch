<!-- The grounding service alone: /ingress/ground (ingress_ros1/Ground) on the Kinect2 topics.
     Parameters: config/grounding.yaml. -->
<launch>
  <arg name="respawn" default="true"/>
  <node pkg="ingress_ros1" type="grounding_server" name="grounding_server" output="screen" respawn="$(arg respawn)">
    <rosparam file="$(find ingress_ros1)/config/grounding.yaml" command="load"/>
  </node>
</launch>
