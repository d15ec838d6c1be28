<!-- The simulated tabletop with the MICO: sim.launch (its kinect2_sim node hosts the arm driver:
     /mico/follow_joint_trajectory, /joint_states), robot_state_publisher (tf mico_base -> mico_* links from the URDF),
     and mico_executor (/mico/pick_up, /mico/put_it, /mico/point_at). Parameters: config/mico.yaml. -->
<launch>
  <arg name="seed" default="0"/>
  <arg name="num_objects" default="0"/>
  <arg name="rate" default="1.0"/>
  <include file="$(find ingress_ros1)/launch/sim.launch">
    <arg name="seed" value="$(arg seed)"/>
    <arg name="num_objects" value="$(arg num_objects)"/>
    <arg name="rate" value="$(arg rate)"/>
  </include>
  <param name="robot_description" textfile="$(find ingress_ros1)/urdf/mico.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="mico_state_publisher">
    <param name="publish_frequency" value="50.0"/>
  </node>
  <node pkg="ingress_ros1" type="mico_executor" name="mico_executor" output="screen" required="true"/>
</launch>
