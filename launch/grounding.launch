<!-- The grounding service alone: /ingress/ground (ingress_ros1/Ground) on the Kinect2 topics.
     Parameters: config/grounding.yaml. machine:=HOST runs it on another host (a GPU workstation): roslaunch
     starts it there over ssh with env_loader (the project's env.sh, at the same path on that host). -->
<launch>
  <arg name="respawn" default="true"/>
  <arg name="machine" default=""/>  <!-- host name or address for grounding_server; "" = this machine -->
  <arg name="env_loader" default="$(find ingress_ros1)/scripts/env_loader.sh"/>
  <arg name="user" default=""/>  <!-- ssh user on that host; "" = ssh's default -->
  <arg name="device" default="auto"/>  <!-- auto | cpu | cuda: where the networks run (auto: CUDA if torch sees it) -->
  <arg name="jemalloc" default="true"/>  <!-- true: grounding_server runs on jemalloc (preloaded); false: glibc's malloc -->
  <machine if="$(eval machine != '' and user != '')" name="grounding_host" address="$(arg machine)"
           env-loader="$(arg env_loader)" user="$(arg user)"/>
  <machine if="$(eval machine != '' and user == '')" name="grounding_host" address="$(arg machine)"
           env-loader="$(arg env_loader)"/>
  <node pkg="ingress_ros1" type="grounding_server" name="grounding_server" output="screen" respawn="$(arg respawn)"
        machine="$(eval 'grounding_host' if machine != '' else '')">
    <!-- jemalloc (Debian libjemalloc2, scripts/setup.sh) instead of glibc's malloc, for this node only: its RSS
         creep over thousands of requests is memory freed but kept by glibc's per-thread arenas (it grew less with
         malloc_trim and more with fewer arenas), not live objects -->
    <env if="$(arg jemalloc)" name="LD_PRELOAD" value="libjemalloc.so.2"/>
    <rosparam file="$(find ingress_ros1)/config/grounding.yaml" command="load"/>
    <param name="device" value="$(arg device)"/>
  </node>
</launch>
