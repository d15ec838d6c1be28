"""catkin_python_setup(): exposes src/ingress_ros1 on the devel space's PYTHONPATH."""
from setuptools import find_packages, setup
from catkin_pkg.python_setup import generate_distutils_setup

# every subpackage: the install space gets them all (the devel space points at src/ anyway)
setup(**generate_distutils_setup(packages=find_packages("src"), package_dir={"": "src"}))
