"""The simulated driver's message handling (no roscore): JointTrajectory -> playback trajectory, and goal checks."""
import numpy as np
import rospy
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from ingress_ros1 import config
from ingress_ros1.robot.mico_sim import MicoSim
from ingress_ros1.robot.trajectory import Trajectory
from ingress_ros1.robot.sim_arm import goal_error
from ingress_ros1.ros.mico_sim_driver import MicoSimDriver
from ingress_ros1.world.sim_world import SimWorld


def test_trajectory_from_message_holds_first_point_from_t0():
    jt = JointTrajectory(joint_names=["mico_joint_1", "mico_joint_2"])
    for t, q in ((0.5, [1.0, 3.0]), (1.0, [1.2, 3.1])):
        jt.points.append(JointTrajectoryPoint(positions=q, velocities=[0.0, 0.0], time_from_start=rospy.Duration(t)))
    tr = MicoSimDriver.to_trajectory(jt)
    assert tr.names == ["mico_joint_1", "mico_joint_2"]
    assert np.allclose(tr.t, [0.0, 0.5, 1.0]) and np.allclose(tr.q[0], tr.q[1])
    q, qd = tr.at(0.75)
    assert np.allclose(q, [1.1, 3.05])


def test_playback_reaches_goal_and_fingers_may_stall():
    wcfg, cfg = config.load("world"), config.load("mico")
    world = SimWorld(wcfg)
    try:
        sim = MicoSim(world, cfg, wcfg)
        q0 = sim.arm_q()
        goal = q0 + np.array([0.2, 0.1, -0.1, 0.0, 0.0, 0.3])
        ts = np.linspace(0, 1.5, 16)
        s = (1 - np.cos(np.pi * ts / 1.5)) / 2
        traj = Trajectory(list(sim.names[:6]), ts, q0 + s[:, None] * (goal - q0))
        sim.follow(traj)
        for _ in range(int(1.8 / sim.dt)):
            sim.tick()
            world.step()
        assert goal_error(sim, traj, cfg["goal_tolerance"]) == ""
        assert np.max(np.abs(sim.arm_q() - goal)) < 0.01
        far = Trajectory(list(sim.names[:6]), np.array([0.0]), (goal + 0.5)[None])
        assert "short of the goal" in goal_error(sim, far, cfg["goal_tolerance"])
    finally:
        world.close()
