# Sourced by ./ingress, the Makefile and .ci/run: the catkin devel space, the venv, WordNet and a writable ROS_HOME.
_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
set +u
# Sourced inside a function so that the caller's arguments (e.g. `./ingress x --help`) do not reach setup.bash.
_ingress_catkin_env() { source "$_root/build/.catkin_ws/devel/setup.bash"; }
_ingress_catkin_env
export PATH="$_root/.venv/bin:$PATH"
export NLTK_DATA="$_root/build/nltk_data"
export ROS_HOME="${ROS_HOME:-$_root/build/ros_home}"
export PYTHONDONTWRITEBYTECODE=1
mkdir -p "$ROS_HOME"
# Nodes run under /usr/bin/python3 (the venv's base interpreter): let it see the venv's packages too.
export PYTHONPATH="$_root/.venv/lib/python3.11/site-packages:$PYTHONPATH"
