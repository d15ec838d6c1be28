"""Offline set-up shared by `./ingress pick`, the benchmark and the tests: a seeded scene with the arm, and checks.

The PickUp goal is built the way the ROS node builds it: the object's box in the rendered image plus that frame's
depth and the camera pose in the robot base frame.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, List, Optional

import numpy as np

from .. import config
from ..world.bullet import pb
from ..world.scene import SceneSpec, sample_scene
from ..world.sim_world import Frame, ObjectTruth, SimWorld
from .executor import Executor
from .goals import ImageTarget, PickGoal, Result
from .kinematics import Kinematics
from .mico_sim import MicoSim
from .sim_arm import SimArm


def base_from_world(world_cfg: Dict[str, Any]) -> np.ndarray:
    """4x4 transform taking world points into the robot base frame."""
    T = np.eye(4)
    q = pb.getQuaternionFromEuler([0, 0, float(world_cfg["robot_base_yaw"])])
    T[:3, :3] = np.array(pb.getMatrixFromQuaternion(q)).reshape(3, 3)
    T[:3, 3] = world_cfg["robot_base_xyz"]
    return np.linalg.inv(T)


@dataclass
class Outcome:
    result: Result
    lifted: float   # rise of the object (m) after lifting
    held: bool      # still between the fingers and lifted after the hold check


class Scenario:
    """A SimWorld with the MICO, its executor, and helpers to make goals from the rendered view."""

    def __init__(self, world_cfg: Optional[Dict[str, Any]] = None, cfg: Optional[Dict[str, Any]] = None,
                 kin: Optional[Kinematics] = None):
        self.wcfg = world_cfg or config.load("world")
        self.cfg = cfg or config.load("mico")
        self.kin = kin
        self.world: Optional[SimWorld] = None
        self._build()
        self.T_base_world = base_from_world(self.wcfg)
        self.frame: Optional[Frame] = None
        self.truth: List[ObjectTruth] = []

    def _build(self) -> None:
        """A new physics client with the table and the arm, and an executor on it (the planning model is kept)."""
        if self.world is not None:
            self.world.close()
        self.world = SimWorld(self.wcfg)
        self.sim = MicoSim(self.world, self.cfg, self.wcfg)
        self.arm = SimArm(self.sim, self.world, self.cfg)
        self.executor = Executor(self.arm, self.cfg, self.kin, view=self.view)
        self.kin = self.executor.kin

    def close(self) -> None:
        self.executor.kin.close()
        self.world.close()

    def load(self, spec: SceneSpec, fresh: bool = False) -> None:
        """Arm at rest, objects loaded and settled, the camera view rendered. `fresh`: in a new physics client, so
        that nothing of an earlier scene (solver warm starts, contact caches, body ids) can change this one."""
        if fresh:
            self._build()
        self.sim.reset(self.cfg["home_q"], self.cfg["finger_open"])
        self.executor.held = None
        self.executor.tip = float(self.cfg["tip_angle"])  # the reset put the finger tips back there
        self.world.load(spec)
        self.frame = self.world.render()
        self.truth = self.world.ground_truth(self.frame)

    def load_seed(self, seed: int, n_objects: Optional[int] = None, fresh: bool = False) -> SceneSpec:
        if n_objects is None:
            lo, hi = self.wcfg["default_objects"]
            n_objects = int(np.random.default_rng(seed).integers(lo, hi + 1))
        spec = sample_scene(seed, n_objects, self.wcfg)
        self.load(spec, fresh)
        return spec

    def view(self) -> ImageTarget:
        """A fresh camera frame with the arm where it is now (PutIt's placement check); self.frame is kept."""
        return self.image_target([0, 0, 1, 1], self.world.render())

    def image_target(self, box, frame: Optional[Frame] = None) -> ImageTarget:
        f = frame or self.frame
        T_wc = np.eye(4)
        T_wc[:3, :3], T_wc[:3, 3] = f.R, f.t
        return ImageTarget(list(box), f.depth, f.K, self.T_base_world @ T_wc)

    def position(self, body: int) -> np.ndarray:
        return np.array(pb.getBasePositionAndOrientation(body, physicsClientId=self.world.client)[0])

    def pick(self, index: int, **kw) -> Outcome:
        """Picks object `index` by its box in the current view; then checks it is lifted and still held after the
        hold time."""
        o = self.truth[index]
        z0 = self.position(o.body_id)[2]
        res = self.executor.pick_up(PickGoal(image=self.image_target(o.box)), **kw)
        if not res.success:
            return Outcome(res, float(self.position(o.body_id)[2] - z0), False)
        self.arm.step(float(self.cfg["hold_check_time"]))
        lifted = float(self.position(o.body_id)[2] - z0)
        held = lifted >= float(self.cfg["lifted_min"]) and bool(self.sim.touching(o.body_id))
        return Outcome(res, lifted, held)
