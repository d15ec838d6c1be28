<!-- The dialogue: dialogue_manager (/ingress/utterance -> /ingress/ground, /mico/* -> /ingress/say,
     /ingress/dialogue_state) and, with echo:=true, the Echo Dot bridge. Parameters: config/dialogue.yaml.
     Needs grounding.launch and mico.launch (or fakes) for the services and actions it calls. -->
<launch>
  <arg name="echo" default="true"/>
  <arg name="port" default="8443"/>
  <arg name="answer_timeout_s" default="15.0"/>
  <arg name="insecure_no_verify" default="false"/>  <!-- DEVELOPMENT ONLY: unsigned Alexa requests accepted -->
  <node pkg="ingress_ros1" type="dialogue_manager" name="dialogue_manager" output="screen" respawn="true">
    <rosparam file="$(find ingress_ros1)/config/dialogue.yaml" command="load"/>
    <param name="manager/answer_timeout_s" value="$(arg answer_timeout_s)"/>
  </node>
  <node if="$(arg echo)" pkg="ingress_ros1" type="echo_bridge" name="echo_bridge" output="screen" respawn="true">
    <rosparam file="$(find ingress_ros1)/config/dialogue.yaml" command="load"/>
    <param name="bridge/port" value="$(arg port)"/>
    <param name="bridge/insecure_no_verify" value="$(arg insecure_no_verify)"/>
  </node>
</launch>
