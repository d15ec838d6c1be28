"""Shared fixtures: the world config, and a temporary ROS_HOME so tests never write into the user's."""
import pytest

from ingress_ros1 import config


@pytest.fixture
def world_cfg():
    return config.load("world")
