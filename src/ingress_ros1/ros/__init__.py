"""Thin ROS adapters: parse params, convert messages, call the core, publish."""
