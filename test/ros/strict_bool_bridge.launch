<!-- Used by test/unit/test_strict_params.py: the echo bridge started with a boolean launch arg that is not
     true or false must stop at start, naming the parameter. -->
<launch>
  <arg name="insecure_no_verify" default="false"/>
  <node pkg="ingress_ros1" type="echo_bridge" name="echo_bridge" output="screen">
    <rosparam file="$(find ingress_ros1)/config/dialogue.yaml" command="load"/>
    <param name="bridge/port" value="0"/>
    <param name="bridge/insecure_no_verify" value="$(arg insecure_no_verify)"/>
  </node>
</launch>
