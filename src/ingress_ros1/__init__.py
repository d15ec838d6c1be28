"""INGRESS on ROS 1: the ROS-free core library (world, models, grounding, robot, dialogue) and thin ROS adapters."""
