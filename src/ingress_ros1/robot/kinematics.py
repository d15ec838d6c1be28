"""MICO kinematics: joint tables and limits, FK, IK and a batched reach check on the URDF's chain (robot/chain.py).

IK iterates pybullet's solver (one call is 1-2 cm off) and checks joints 2 and 3 against their limits itself.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from .. import paths
from ..world.bullet import connect_direct, pb
from .chain import CHAIN, TCP_LINK, rotvecs

URDF = paths.data("urdf", "mico.urdf")
ARM = [f"mico_joint_{i}" for i in range(1, 7)]
FINGERS = ["mico_joint_finger_1", "mico_joint_finger_2"]
TIPS = ["mico_joint_finger_tip_1", "mico_joint_finger_tip_2"]
LOWER = np.array([-np.inf, 0.873, 0.611, -np.inf, -np.inf, -np.inf])
UPPER = np.array([np.inf, 5.411, 5.672, np.inf, np.inf, np.inf])
CONTINUOUS = np.isinf(LOWER)
_DAMPING = 1e-4 * np.eye(6)  # damped least squares: J J^T + this


def _dls_step(Q: np.ndarray, F: np.ndarray, ep: np.ndarray, er: np.ndarray) -> np.ndarray:
    """One damped least-squares step of every row of Q (N, 6) towards its position/rotation error (ep, er), each
    joint moved at most 0.4 rad, joints 2 and 3 held inside their limits."""
    J = CHAIN.jacobian(F)
    e = np.concatenate([ep, er], axis=1)
    dq = (J.transpose(0, 2, 1) @ np.linalg.solve(J @ J.transpose(0, 2, 1) + _DAMPING, e[..., None]))[..., 0]
    Q = Q + np.clip(dq, -0.4, 0.4)
    Q[:, 1:3] = np.clip(Q[:, 1:3], LOWER[1:3], UPPER[1:3])
    return Q


def within_limits(q: Sequence[float], tol: float = 0.0) -> bool:
    q = np.asarray(q, float)[:6]
    c = ~CONTINUOUS
    return bool(np.all(q[c] >= LOWER[c] - tol) and np.all(q[c] <= UPPER[c] + tol))


def link_indices(client: int, body: int) -> Tuple[Dict[str, int], Dict[str, int]]:
    """(joint name -> index, link name -> index) of a loaded body."""
    joints, links = {}, {}
    for j in range(pb.getNumJoints(body, physicsClientId=client)):
        info = pb.getJointInfo(body, j, physicsClientId=client)
        joints[info[1].decode()] = j
        links[info[12].decode()] = j
    return joints, links


@dataclass
class IKResult:
    q: Optional[np.ndarray]  # 6 arm joint angles, or None
    error: float             # position error of the best answer (m)
    reason: str              # "" on success, else why it failed


class Kinematics:
    """FK/IK on the MICO URDF in its own headless pybullet client, in the robot base frame."""

    def __init__(self, iterations: int = 30, tol: float = 3e-4, restarts: int = 6):
        self.client = connect_direct()
        self.body = pb.loadURDF(str(URDF), [0, 0, 0], useFixedBase=True, physicsClientId=self.client)
        self.joints, self.links = link_indices(self.client, self.body)
        self.arm = [self.joints[n] for n in ARM]
        self.tcp = self.links[TCP_LINK]
        self.movable = [j for j in range(pb.getNumJoints(self.body, physicsClientId=self.client))
                        if pb.getJointInfo(self.body, j, physicsClientId=self.client)[2] != pb.JOINT_FIXED]
        self.iterations, self.tol, self.restarts = iterations, tol, restarts
        self._restart_rows: Tuple[int, List[np.ndarray]] = (-1, [])
        self._azimuths: Dict[bytes, float] = {}

    def close(self) -> None:
        if pb.isConnected(self.client):
            pb.disconnect(self.client)

    def set_q(self, q: Sequence[float]) -> None:
        for j, v in zip(self.arm, q):
            pb.resetJointState(self.body, j, float(v), physicsClientId=self.client)

    def fk(self, q: Sequence[float], link: Optional[str] = None) -> np.ndarray:
        """4x4 pose of `link` (default the TCP) in the base frame (numpy chain; arm links, end effector, TCP)."""
        return CHAIN.frames1(q)[CHAIN.link(link)]

    def fk_many(self, qs: np.ndarray, link: Optional[str] = None) -> np.ndarray:
        """(N, 4, 4) poses of `link` for N configurations at once."""
        return CHAIN.frames(np.asarray(qs, float)[:, :6])[:, CHAIN.link(link)]

    def fk_bullet(self, q: Sequence[float], link: Optional[str] = None) -> np.ndarray:
        """The same pose from pybullet's own FK of the URDF (to check the numpy chain against)."""
        self.set_q(q)
        idx = self.tcp if link is None else self.links[link]
        s = pb.getLinkState(self.body, idx, computeForwardKinematics=True, physicsClientId=self.client)
        T = np.eye(4)
        T[:3, :3] = np.array(pb.getMatrixFromQuaternion(s[5])).reshape(3, 3)
        T[:3, 3] = s[4]
        return T

    def ik(self, pos: Sequence[float], quat: Sequence[float], seeds: Sequence[Sequence[float]]) -> IKResult:
        """Arm joints putting the TCP at `pos` with orientation `quat` (xyzw, base frame), within joint limits.

        Damped least-squares Newton steps on the full 6-D pose error (numpy chain and Jacobian; joints 2 and 3 kept
        inside their limits), from all seeds and the seeds turned about joint 1 to face the target at once, then
        from deterministic random restarts; the first answer within `tol` wins, continuous joints wrapped to the 2*pi
        branch nearest the seed.
        """
        pos, Rt, first = self._setup(pos, quat, seeds)
        best_err, reason = math.inf, "no IK solution"
        for batch in (first, self._restarts()):
            if not batch:
                continue
            q, err, k = self._solve(np.array(batch), pos, Rt)
            if k >= 0:
                return IKResult(self._wrap(q, batch[k]), err, "")
            if err < best_err:
                best_err = err
                reason = f"IK did not converge ({err * 1000:.1f} mm off): pose out of reach"
        return IKResult(None, best_err, reason)

    def ik_many(self, targets: Sequence[Tuple[Sequence[float], Sequence[float]]],
                seeds: Sequence[Sequence[float]], first: bool = False) -> List[IKResult]:
        """`ik(pos, quat, seeds)` of every (pos, quat) target, the same answers, with the targets' steps batched:
        one solve per stage (seeds, then restarts) for all targets instead of one per target (grasp candidates
        whose pre-grasps are out of reach each ran every step on their own). `first`: the targets are wanted in
        order until one is reached, so as soon as the first target has its answer the rest are left off (the
        list then holds that one answer)."""
        if len(targets) < 2:
            return [self.ik(p, qt, seeds) for p, qt in targets]
        setups = [self._setup(p, qt, seeds) for p, qt in targets]
        out: List[Optional[IKResult]] = [None] * len(targets)
        best = [(math.inf, "no IK solution")] * len(targets)
        restarts = self._restarts()
        for stage in range(2):
            todo = [(i, setups[i][2] if stage == 0 else restarts) for i in range(len(targets)) if out[i] is None]
            todo = [(i, b) for i, b in todo if b]
            solved = self._solve_groups([(np.array(b), setups[i][0], setups[i][1]) for i, b in todo],
                                        first and todo[0][0] == 0)
            if first and solved[0][2] >= 0 and todo[0][0] == 0:
                return [IKResult(self._wrap(solved[0][0], todo[0][1][solved[0][2]]), solved[0][1], "")]
            for (i, batch), (q, err, k) in zip(todo, solved):
                if k >= 0:
                    out[i] = IKResult(self._wrap(q, batch[k]), err, "")
                elif err < best[i][0]:
                    best[i] = (err, f"IK did not converge ({err * 1000:.1f} mm off): pose out of reach")
        return [r if r is not None else IKResult(None, *best[i]) for i, r in enumerate(out)]

    def _setup(self, pos, quat, seeds):
        """(position, 3x3 target rotation, first seed batch: the seeds, then those turned about joint 1 to face the
        target) of one IK target."""
        pos = np.asarray(pos, float)
        Rt = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)
        seeds = [np.asarray(sd, float) for sd in seeds]
        az = math.atan2(pos[1], pos[0])
        turned = []
        for sd in seeds:  # joint 1 turns the whole arm about the base's z axis (its axis is -z: q1 up = clockwise)
            d = az - self._azimuth(sd)
            if abs((d + math.pi) % (2 * math.pi) - math.pi) > 0.05:
                t = sd.copy()
                t[0] -= d
                turned.append(t)
        return pos, Rt, seeds + turned

    def _azimuth(self, q: np.ndarray) -> float:
        """Direction of the TCP about the base's z axis at joints q, kept for the seeds every IK call is given."""
        key = q.tobytes()
        if key not in self._azimuths:
            if len(self._azimuths) > 256:
                self._azimuths.clear()
            T = self.fk(q)
            self._azimuths[key] = math.atan2(T[1, 3], T[0, 3])
        return self._azimuths[key]

    def _restarts(self) -> List[np.ndarray]:
        """The deterministic random restarts tried after the given seeds (drawn once per number of restarts)."""
        if self._restart_rows[0] != self.restarts:
            rng = np.random.default_rng(0)
            lo, hi = [0, 1.2, 0.8, -math.pi, -math.pi, -math.pi], [2 * math.pi, 5.0, 5.3, math.pi, math.pi, math.pi]
            self._restart_rows = (self.restarts, [rng.uniform(lo, hi) for _ in range(self.restarts)])
        return list(self._restart_rows[1])

    def reach_errors(self, poses: Sequence[Tuple[np.ndarray, np.ndarray]], seeds: Sequence[Sequence[float]],
                     iterations: int = 12) -> np.ndarray:
        """(N,) pose error (m; 1 degree = 0.35 mm) a few damped least-squares steps leave for each (position, 3x3
        rotation) target, all targets and seeds (turned to face each target) in one batch: a cheap reachability
        score to try likely grasps first. Joints 2 and 3 are held inside their limits."""
        if not len(poses):
            return np.zeros(0)
        seeds = np.array([np.asarray(sd, float) for sd in seeds])
        tcp = self.fk_many(seeds)
        az_seed = np.arctan2(tcp[:, 1, 3], tcp[:, 0, 3])
        P = np.array([np.asarray(p, float) for p, _ in poses])
        Rt = np.array([np.asarray(R, float) for _, R in poses])
        az = np.arctan2(P[:, 1], P[:, 0])
        n, m = len(P), len(seeds)
        Q = np.repeat(seeds[None], n, axis=0)  # (n, m, 6)
        Q[:, :, 0] -= az[:, None] - az_seed[None, :]
        Q = Q.reshape(n * m, 6)
        Q[:, 1:3] = np.clip(Q[:, 1:3] % (2 * math.pi), LOWER[1:3], UPPER[1:3])
        Pr, Rr = np.repeat(P, m, axis=0), np.repeat(Rt, m, axis=0)
        for it in range(iterations + 1):
            F = CHAIN.frames(Q)
            T = F[:, 7]
            ep = Pr - T[:, :3, 3]
            er = rotvecs(Rr @ T[:, :3, :3].transpose(0, 2, 1))
            if it == iterations:
                break
            Q = _dls_step(Q, F, ep, er)
        err = np.sqrt((ep * ep).sum(1)) + 0.02 * np.sqrt((er * er).sum(1))
        return err.reshape(n, m).min(axis=1)

    def _solve(self, Q: np.ndarray, pos: np.ndarray, Rt: np.ndarray):
        """Damped least-squares from all seeds at once (N, 6): (q, error, index of the seed) of the first seed (in
        seed order) that converged, or (None, smallest error, -1). Joints 2 and 3 are held inside their limits."""
        Q = Q.astype(float).copy()
        Q[:, 1:3] = np.clip(Q[:, 1:3] % (2 * math.pi), LOWER[1:3], UPPER[1:3])
        n = len(Q)
        err = np.full(n, np.inf)
        for it in range(self.iterations + 1):
            F = CHAIN.frames(Q)
            T = F[:, 7]
            ep = pos - T[:, :3, 3]
            er = rotvecs(Rt[None] @ T[:, :3, :3].transpose(0, 2, 1))
            npos, nrot = np.sqrt((ep * ep).sum(1)), np.sqrt((er * er).sum(1))
            err = npos + 0.02 * nrot  # 1 degree counts as 0.35 mm
            tight = (npos < 2e-5) & (nrot < 2e-4)
            stalled = it >= 20 and bool(np.all(npos > 0.03))  # no seed is getting there
            if tight.any() or it == self.iterations or stalled:
                good = np.flatnonzero(tight if tight.any() else err < self.tol)
                if len(good):
                    k = int(good[0])
                    return Q[k], float(err[k]), k
                break
            Q = _dls_step(Q, F, ep, er)
        return None, float(err.min()), -1

    def _solve_groups(self, groups: Sequence[Tuple[np.ndarray, np.ndarray, np.ndarray]],
                      first: bool = False) -> List[tuple]:
        """`_solve(Q, pos, Rt)` of each group, all groups' rows stepped in one batch (every row's arithmetic as on
        its own); a group's rows leave the batch when it is decided. A group of one row is solved alone (a single
        configuration takes the chain's one-row path). `first`: stop as soon as the first group has converged
        (the others' answers are then not complete)."""
        out: List[Optional[tuple]] = [None] * len(groups)
        if first and len(groups[0][0]) <= 1:
            first = False
        multi = [i for i, g in enumerate(groups) if len(g[0]) > 1]
        for i, g in enumerate(groups):
            if len(g[0]) <= 1:
                out[i] = self._solve(*g)
        if len(multi) < 2:
            for i in multi:
                out[i] = self._solve(*groups[i])
            return out
        Q = np.concatenate([groups[i][0] for i in multi]).astype(float)
        Q[:, 1:3] = np.clip(Q[:, 1:3] % (2 * math.pi), LOWER[1:3], UPPER[1:3])
        owner = np.repeat(np.arange(len(multi)), [len(groups[i][0]) for i in multi])
        P = np.stack([groups[i][1] for i in multi])[owner]
        R = np.stack([groups[i][2] for i in multi])[owner]
        for it in range(self.iterations + 1):
            F = CHAIN.frames(Q)
            T = F[:, 7]
            ep = P - T[:, :3, 3]
            er = rotvecs(R @ T[:, :3, :3].transpose(0, 2, 1))
            npos, nrot = np.sqrt((ep * ep).sum(1)), np.sqrt((er * er).sum(1))
            err = npos + 0.02 * nrot
            tight = (npos < 2e-5) & (nrot < 2e-4)
            keep = np.ones(len(Q), bool)
            for g in np.unique(owner):
                rows = np.flatnonzero(owner == g)
                t = tight[rows]
                if t.any() or it == self.iterations or (it >= 20 and bool(np.all(npos[rows] > 0.03))):
                    good = np.flatnonzero(t if t.any() else err[rows] < self.tol)
                    k = int(good[0]) if len(good) else -1
                    out[multi[g]] = ((Q[rows[k]], float(err[rows[k]]), k) if k >= 0
                                     else (None, float(err[rows].min()), -1))
                    keep[rows] = False
            if not keep.any() or (first and out[0] is not None and out[0][2] >= 0):
                break
            if not keep.all():
                Q, F, ep, er, P, R, owner = Q[keep], F[keep], ep[keep], er[keep], P[keep], R[keep], owner[keep]
            Q = _dls_step(Q, F, ep, er)
        return out

    @staticmethod
    def _wrap(q: np.ndarray, seed: np.ndarray) -> np.ndarray:
        q = q.copy()
        for i in range(6):
            if CONTINUOUS[i]:
                q[i] = seed[i] + (q[i] - seed[i] + math.pi) % (2 * math.pi) - math.pi
            else:
                q[i] = q[i] % (2 * math.pi)
        return q
