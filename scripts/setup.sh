#!/usr/bin/env bash
# One-command, idempotent set-up: Debian ROS 1 + WordNet, a venv beside ROS, the catkin build.
# Second run: seconds (each step is skipped when its stamp or result is already there).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
venv="$root/.venv"
ws="$root/build/.catkin_ws"  # a dot folder: roslaunch skips it when it searches the package (no symlink loop)
t0=$(date +%s)
say() { printf '[setup] %s\n' "$*"; }

apt_pkgs=(catkin ros-message-generation ros-std-msgs ros-geometry-msgs ros-sensor-msgs
  ros-actionlib-msgs ros-trajectory-msgs ros-visualization-msgs ros-std-srvs
  python3-rospy python3-rosmaster python3-roslaunch python3-rosservice python3-rostopic
  python3-rosnode python3-actionlib python3-actionlib-msgs python3-tf2-ros
  python3-tf2-geometry-msgs python3-sensor-msgs python3-geometry-msgs python3-trajectory-msgs
  python3-visualization-msgs python3-std-srvs python3-rosbag python3-rostest
  python3-message-filters python3-image-geometry python3-cv-bridge python3-venv
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libactionlib-msgs-dev libtrajectory-msgs-dev
  libvisualization-msgs-dev libstd-srvs-dev librostest-dev
  ros-robot-state-publisher rosbash rospack-tools wordnet-base wordnet-sense-index
  libjemalloc2)  # grounding_server's malloc (launch/grounding.launch: glibc's arenas fragment there)
missing=()
for p in "${apt_pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "apt: installing ${#missing[@]} Debian packages (ROS 1, WordNet, jemalloc)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  say "apt: all ${#apt_pkgs[@]} Debian packages present"
fi

req_hash=$(sha256sum requirements.txt | cut -c1-16)
if [ ! -f "$venv/.stamp-$req_hash" ]; then
  say "venv: creating $venv on /usr/bin/python3 (--system-site-packages) and installing requirements.txt"
  [ -x "$venv/bin/python" ] || /usr/bin/python3 -m venv --system-site-packages "$venv"
  "$venv/bin/pip" install -q -r requirements.txt
  rm -f "$venv"/.stamp-*; touch "$venv/.stamp-$req_hash"
else
  say "venv: up to date ($venv)"
fi

# WordNet for nltk's METEOR: Debian's WordNet 3.0 plus the lexnames file that Debian lacks.
wn="$root/build/nltk_data/corpora/wordnet"
if [ ! -f "$wn/lexnames" ] || [ ! -f "$wn/index.sense" ]; then
  say "wordnet: copying /usr/share/wordnet into $wn (nltk refuses symlinks that leave its data folder)"
  rm -rf "$wn"
  mkdir -p "$wn"
  cp -r /usr/share/wordnet/. "$wn/"
  cp "$root/config/wordnet_lexnames.txt" "$wn/lexnames"
else
  say "wordnet: present"
fi

src_hash=$(find CMakeLists.txt package.xml setup.py $(ls -d srv msg action nodes deps env-hooks 2>/dev/null) -type f -print0 | sort -z | xargs -0 cat | sha256sum | cut -c1-16)
if [ ! -f "$ws/.stamp-$src_hash" ]; then
  say "catkin: building the workspace in $ws"
  mkdir -p "$ws/src"
  ln -sfn "$root" "$ws/src/ingress_ros1"
  # control_msgs (FollowJointTrajectory) built from deps/: Debian ships no control_msgs package
  ln -sfn "$root/deps/control_msgs" "$ws/src/control_msgs"
  # the package's generated messages are made again: one whose .action/.srv went away must not linger
  rm -rf "$ws/devel/share/ingress_ros1/msg" "$ws/devel/lib/python3/dist-packages/ingress_ros1/msg"
  (cd "$ws" && catkin_make --force-cmake -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=OFF >"$ws/build.log" 2>&1) \
    || { tail -30 "$ws/build.log"; say "catkin build failed (log: $ws/build.log)"; exit 1; }
  rm -f "$ws"/.stamp-*; touch "$ws/.stamp-$src_hash"
else
  say "catkin: up to date ($ws)"
fi
say "done in $(( $(date +%s) - t0 )) s"
