<!-- Used by test/unit/test_strict_params.py and test_settings.py: the echo bridge started with a boolean launch
     arg that is not true or false, or with a parameter that is no key of config/dialogue.yaml (extra_param), must
     stop at start, naming the parameter. -->
<launch>
  <arg name="insecure_no_verify" default="false"/>
  <arg name="extra_param" default=""/>  <!-- a parameter name to set to 1 ("" = none) -->
  <node pkg="ingress_ros1" type="echo_bridge" name="echo_bridge" output="screen">
    <rosparam file="$(find ingress_ros1)/config/dialogue.yaml" command="load"/>
    <param name="bridge/port" value="0"/>
    <param name="bridge/insecure_no_verify" value="$(arg insecure_no_verify)"/>
    <param if="$(eval extra_param != '')" name="$(arg extra_param)" value="1"/>
  </node>
</launch>
