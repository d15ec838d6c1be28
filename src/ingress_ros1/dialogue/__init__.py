"""The dialogue: command parsing, the disambiguation state machine, its manager and the Alexa web-service bridge.

Everything here is ROS-free; the nodes in ingress_ros1.ros wire it to topics, services and actions."""
