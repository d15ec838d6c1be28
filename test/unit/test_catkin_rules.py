"""CMakeLists.txt installs every node and the folders the nodes read, and registers the rostests for
catkin_make run_tests; setup.py ships every subpackage (an install space has no source tree to fall back on)."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CMAKE = (ROOT / "CMakeLists.txt").read_text()


def test_every_node_is_installed():
    m = re.search(r"catkin_install_python\(PROGRAMS(.*?)DESTINATION", CMAKE, re.S)
    assert m, "no catkin_install_python"
    listed = set(m.group(1).split())
    assert listed == {f"nodes/{p.name}" for p in (ROOT / "nodes").iterdir() if p.is_file()}


def test_the_folders_nodes_read_are_installed():
    m = re.search(r"install\(DIRECTORY(.*?)DESTINATION \$\{CATKIN_PACKAGE_SHARE_DESTINATION\}", CMAKE, re.S)
    assert m and {"launch", "config", "models", "urdf", "rviz"} <= set(m.group(1).split())


def test_rostests_are_registered_under_catkin_enable_testing():
    block = CMAKE[CMAKE.index("if(CATKIN_ENABLE_TESTING)"):]
    assert "find_package(rostest REQUIRED)" in block and "test/ros/*.test" in block and "add_rostest(" in block


def test_setup_py_ships_every_subpackage():
    from setuptools import find_packages
    pkgs = set(find_packages(str(ROOT / "src")))
    assert {"ingress_ros1.ros", "ingress_ros1.grounding", "ingress_ros1.robot", "ingress_ros1.world"} <= pkgs
    assert 'find_packages("src")' in (ROOT / "setup.py").read_text()
