"""Renders a SimWorld's camera in a child process that mirrors the world's poses.

pybullet's CPU renderer needs about a second for a 960x540 frame and holds the GIL while it works, so a camera
rendering inside the physics process stalls the arm's physics thread. The child holds a copy of the scene (same
spec, same arm URDF); each frame the parent sends only the body poses and joint angles, which costs microseconds
under the world lock, and the child renders while physics goes on."""
from __future__ import annotations

import multiprocessing as mp
import threading
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .bullet import pb

SEG_BODY_BITS = (1 << 24) - 1  # pybullet packs body id | (link + 1) << 24 into the segmentation mask


@dataclass
class ArmModel:
    """A jointed body to mirror: its URDF, fixed base pose and the parent's body id."""
    urdf: str
    base: Sequence[float]
    orn: Sequence[float]
    body: int


@dataclass
class Pose:
    """What the child needs for one frame: object poses (in world.bodies order) and the arm's joint angles."""
    objects: List[Tuple[Tuple[float, ...], Tuple[float, ...]]]
    arm_q: Optional[List[float]]


def snapshot(world: Any, arm: Optional[ArmModel]) -> Pose:
    """Reads the parent world's poses (call under the world lock)."""
    objs = [pb.getBasePositionAndOrientation(b, physicsClientId=world.client) for b in world.bodies]
    q = None
    if arm is not None:
        n = pb.getNumJoints(arm.body, physicsClientId=world.client)
        q = [s[0] for s in pb.getJointStates(arm.body, range(n), physicsClientId=world.client)]
    return Pose(objs, q)


def _serve(conn, cfg: Dict[str, Any]) -> None:
    """Child process: a SimWorld copy answering ("load", spec_json, arm) and ("render", pose, seed)."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C / roslaunch's SIGINT is the parent's to handle; we end at EOF
    from .scene import SceneSpec
    from .sim_world import SimWorld
    world = SimWorld(dict(cfg, settle_steps=0))
    arm_body = -1
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        try:
            if msg[0] == "load":
                world.load(SceneSpec.from_json(msg[1]))
                if msg[2] is not None and arm_body < 0:
                    a = msg[2]
                    arm_body = pb.loadURDF(a.urdf, list(a.base), list(a.orn), useFixedBase=True,
                                           physicsClientId=world.client)
                ids = {"plane": world.plane, "table": world.table, "objects": list(world.bodies), "arm": arm_body}
                conn.send(("ok", ids))
            elif msg[0] == "render":
                pose: Pose = msg[1]
                for b, (p, o) in zip(world.bodies, pose.objects):
                    pb.resetBasePositionAndOrientation(b, p, o, physicsClientId=world.client)
                if pose.arm_q is not None and arm_body >= 0:
                    for j, v in enumerate(pose.arm_q):
                        pb.resetJointState(arm_body, j, v, physicsClientId=world.client)
                rng = np.random.default_rng(msg[2]) if msg[2] is not None else None
                f = world.render(rng)
                conn.send(("ok", (f.rgb, f.depth, f.seg)))
            else:
                conn.send(("error", f"unknown request {msg[0]!r}"))
        except (BrokenPipeError, EOFError, OSError) as e:
            if isinstance(e, (BrokenPipeError, EOFError)) or conn.closed:
                return  # the parent is gone (shut down): nothing to answer
            conn.send(("error", f"{type(e).__name__}: {e}"))
        except Exception as e:  # report to the parent, keep serving
            conn.send(("error", f"{type(e).__name__}: {e}"))


class RenderMirror:
    """The parent's handle: `load` after every world.load, then `render(pose)` outside the world lock."""

    def __init__(self, cfg: Dict[str, Any], timeout_s: float = 60.0):
        ctx = mp.get_context("spawn")  # never fork a process that runs rospy and pybullet threads
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_serve, args=(child, cfg), name="render_mirror", daemon=True)
        self.proc.start()
        child.close()
        self.timeout_s = timeout_s
        self._pipe_lock = threading.Lock()  # the camera timer and the get_objects service both render
        self._lut: Optional[np.ndarray] = None

    def _ask(self, *msg):
        with self._pipe_lock:
            self.conn.send(msg)
            if not self.conn.poll(self.timeout_s):
                raise RuntimeError(f"the render process did not answer within {self.timeout_s:.0f} s")
            status, value = self.conn.recv()
        if status != "ok":
            raise RuntimeError(f"the render process failed: {value}")
        return value

    def load(self, world: Any, arm: Optional[ArmModel]) -> None:
        """Builds the same scene in the child and maps its body ids to the parent's (for the segmentation)."""
        ids = self._ask("load", world.spec.to_json(), arm)
        pairs = [(ids["plane"], world.plane), (ids["table"], world.table)] + list(zip(ids["objects"], world.bodies))
        if arm is not None:
            pairs.append((ids["arm"], arm.body))
        lut = np.full(max(c for c, _ in pairs) + 2, -1, np.int64)
        for c, p in pairs:
            lut[c] = p
        self._lut = lut

    def render(self, world: Any, pose: Pose, seed: Optional[int] = None):
        """A Frame like world.render(), with the parent's body ids in its segmentation mask."""
        from .sim_world import Frame
        rgb, depth, seg = self._ask("render", pose, seed)
        body = seg & SEG_BODY_BITS
        mapped = np.where(seg >= 0, self._lut[np.clip(body, 0, len(self._lut) - 1)] | (seg & ~SEG_BODY_BITS), seg)
        R, t = world.camera_pose()
        return Frame(rgb, depth, mapped.astype(np.int32), world.intrinsics(), R, t)

    def close(self) -> None:
        self.conn.close()
        self.proc.join(timeout=2.0)
        if self.proc.is_alive():
            self.proc.terminate()
