"""The launch files as roslaunch reads them (its own XML loader, no master): arguments reach the nodes' parameters,
machine:=HOST places grounding_server on that host, robot.launch starts no simulator."""
from pathlib import Path

import pytest

roslaunch = pytest.importorskip("roslaunch")
from roslaunch.config import ROSLaunchConfig  # noqa: E402
from roslaunch.xmlloader import XmlLoader  # noqa: E402

LAUNCH = Path(__file__).resolve().parents[2] / "launch"


def load(name, *args):
    cfg = ROSLaunchConfig()
    XmlLoader().load(str(LAUNCH / name), cfg, argv=list(args), verbose=False)
    return cfg


def node(cfg, name):
    return next(n for n in cfg.nodes if n.name == name)


def test_grounding_runs_here_by_default():
    cfg = load("grounding.launch")
    assert not node(cfg, "grounding_server").machine_name
    assert not [m for m in cfg.machines if m != ""]


def test_machine_places_grounding_server_on_that_host():
    cfg = load("grounding.launch", "machine:=gpu-box", "user:=ingress")
    n = node(cfg, "grounding_server")
    m = cfg.machines[n.machine_name]
    assert (m.address, m.user) == ("gpu-box", "ingress")
    assert load("grounding.launch", "device:=cuda").params["/grounding_server/device"].value == "cuda"
    assert m.env_loader.endswith("scripts/env_loader.sh") and Path(m.env_loader).is_file()


def test_robot_launch_has_no_simulator_and_passes_the_driver_args():
    cfg = load("robot.launch", "trajectory_action:=/arm/follow_joint_trajectory", "grounding_machine:=gpu-box",
               "joint_names:=a b c d e f g h", "color_topic:=/cam/rgb", "joint_states_topic:=/arm/joints")
    types = {n.type for n in cfg.nodes}
    assert "kinect2_sim" not in types and "mico_executor" in types
    p = {k: v.value for k, v in cfg.params.items()}
    assert p["/mico_executor/trajectory_action"] == "/arm/follow_joint_trajectory"
    assert p["/mico_executor/driver_joint_names"] == "a b c d e f g h"
    ex = node(cfg, "mico_executor")
    assert ["/kinect2/qhd/image_color_rect", "/cam/rgb"] in ex.remap_args
    assert ["/joint_states", "/arm/joints"] in ex.remap_args
    assert cfg.machines[node(cfg, "grounding_server").machine_name].address == "gpu-box"
    assert "robot_description" not in {k.strip("/") for k in p}  # default: the arm's bringup publishes it


def test_robot_launch_loads_a_given_urdf():
    urdf = LAUNCH.parent / "urdf" / "mico.urdf"
    cfg = load("robot.launch", f"robot_description:={urdf}")
    assert "<robot" in cfg.params["/robot_description"].value
    assert "robot_state_publisher" in {n.type for n in cfg.nodes}
