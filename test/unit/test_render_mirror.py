"""The camera process: renders what the physics world shows, with the physics world's body ids, after moves."""
import numpy as np

from ingress_ros1 import config
from ingress_ros1.robot import kinematics
from ingress_ros1.robot.mico_sim import MicoSim
from ingress_ros1.world.bullet import pb
from ingress_ros1.world.render_mirror import ArmModel, RenderMirror, snapshot
from ingress_ros1.world.scene import sample_scene
from ingress_ros1.world.sim_world import SimWorld


def test_mirror_frame_matches_the_physics_world_after_moving_objects_and_arm():
    cfg = config.load("world")
    world = SimWorld(cfg)
    world.load(sample_scene(3, 5, cfg))
    sim = MicoSim(world, config.load("mico"), cfg)
    orn = pb.getQuaternionFromEuler([0, 0, float(cfg["robot_base_yaw"])])
    arm = ArmModel(str(kinematics.URDF), cfg["robot_base_xyz"], orn, sim.body)
    mirror = RenderMirror(cfg)
    try:
        mirror.load(world, arm)
        # move an object and the arm in the physics world only: the mirror must follow from the pose snapshot
        b = world.bodies[0]
        p, o = pb.getBasePositionAndOrientation(b, physicsClientId=world.client)
        pb.resetBasePositionAndOrientation(b, [p[0] + 0.05, p[1] - 0.03, p[2]], o, physicsClientId=world.client)
        sim.reset([0.0, 3.6, 1.2, 4.0, 1.0, 0.0], 0.3)
        local = world.render()
        remote = mirror.render(world, snapshot(world, arm))
        assert remote.rgb.shape == local.rgb.shape
        assert np.mean(np.abs(remote.rgb.astype(int) - local.rgb.astype(int))) < 1.0
        np.testing.assert_allclose(remote.depth, local.depth, atol=1e-3)
        assert np.mean(remote.seg == local.seg) > 0.999  # the parent's ids, not the child's
        assert (local.seg == sim.body).sum() > 500  # the arm is in view, so the check above covers it
        truth = world.ground_truth(remote)
        assert truth[0].visible_pixels > 0
        # a new scene in the parent is rebuilt in the child
        world.load(sample_scene(4, 3, cfg))
        mirror.load(world, arm)
        local, remote = world.render(), mirror.render(world, snapshot(world, arm))
        np.testing.assert_allclose(remote.depth, local.depth, atol=1e-3)
    finally:
        mirror.close()
        world.close()
