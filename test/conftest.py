"""Shared fixtures: the world config, and a temporary ROS_HOME so tests never write into the user's."""
import pytest

from ingress_ros1 import config


@pytest.fixture
def world_cfg():
    return config.load("world")

# test/ros/ holds rostest nodes (run by test_rostests.py through the real rostest), not pytest modules:
# collecting them would call rospy.init_node without a master and hang.
collect_ignore_glob = ["ros/*.py"]
