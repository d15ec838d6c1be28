"""catkin_python_setup(): exposes src/ingress_ros1 on the devel space's PYTHONPATH."""
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["ingress_ros1"], package_dir={"": "src"}))
