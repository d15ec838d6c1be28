"""The control_msgs package the set-up builds (deps/control_msgs) is wire-compatible with upstream control_msgs 1.5:
a real joint_trajectory_controller or Kinova driver checks these md5 sums when the executor connects."""
import subprocess

import pytest

# Upstream control_msgs 1.5 (ROS 1), as every generated client library for it publishes them.
UPSTREAM_MD5 = {
    "FollowJointTrajectoryAction": "bc4f9b743838566551c0390c65f1a248",
    "FollowJointTrajectoryActionGoal": "cff5c1d533bf2f82dd0138d57f4304bb",
    "FollowJointTrajectoryActionResult": "c4fb3b000dc9da4fd99699380efcc5d9",
    "FollowJointTrajectoryActionFeedback": "d8920dc4eae9fc107e00999cce4be641",
    "FollowJointTrajectoryGoal": "69636787b6ecbde4d61d711979bc7ecb",
    "FollowJointTrajectoryResult": "493383b18409bfb604b4e26c676401d2",
    "FollowJointTrajectoryFeedback": "10817c60c2486ef6b33e97dcd87f4474",
    "JointTolerance": "f544fe9c16cf04547e135dd6063ff5be",
}


@pytest.mark.parametrize("name", sorted(UPSTREAM_MD5))
def test_generated_class_md5_is_upstreams(name):
    import control_msgs.msg as cm
    cls = getattr(cm, name)
    assert cls._type == f"control_msgs/{name}"
    assert cls._md5sum == UPSTREAM_MD5[name]


def test_rosmsg_prints_upstreams_md5():
    out = subprocess.run(["rosmsg", "md5", "control_msgs/FollowJointTrajectoryAction"], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == UPSTREAM_MD5["FollowJointTrajectoryAction"]


def test_the_look_alike_is_gone():
    import ingress_ros1.msg as own
    assert not hasattr(own, "FollowJointTrajectoryAction")

