"""MICO kinematics: the DH model (FACTS section 4), and FK/IK on the URDF in a private pybullet client.

IK iterates pybullet's solver (one call is 1-2 cm off) and checks joints 2 and 3 against their limits itself.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..world.bullet import connect_direct, pb

URDF = Path(__file__).resolve().parents[3] / "urdf" / "mico.urdf"
ARM = [f"mico_joint_{i}" for i in range(1, 7)]
FINGERS = ["mico_joint_finger_1", "mico_joint_finger_2"]
TIPS = ["mico_joint_finger_tip_1", "mico_joint_finger_tip_2"]
TCP_LINK = "mico_tcp"
LOWER = np.array([-np.inf, 0.873, 0.611, -np.inf, -np.inf, -np.inf])
UPPER = np.array([np.inf, 5.411, 5.672, np.inf, np.inf, np.inf])
CONTINUOUS = np.isinf(LOWER)
DH = [(0.0, 0.2755, math.pi / 2), (0.29, 0.0, math.pi), (0.0, -0.007, math.pi / 2),
      (0.0, -0.16608, math.pi / 3), (0.0, -0.08556, math.pi / 3), (0.0, -0.20278, math.pi)]


def dh_fk(q: Sequence[float]) -> np.ndarray:
    """4x4 pose of the end effector in the base frame from Kinova's standard DH parameters."""
    th = [-q[0], q[1] - math.pi / 2, q[2] + math.pi / 2, q[3], q[4] - math.pi, q[5] + math.pi / 2]
    T = np.eye(4)
    for (a, d, al), t in zip(DH, th):
        ct, st, ca, sa = math.cos(t), math.sin(t), math.cos(al), math.sin(al)
        T = T @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])
    return T


def _rotvec(R: np.ndarray) -> np.ndarray:
    """Axis * angle of a rotation matrix."""
    ang = math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))
    if ang < 1e-9:
        return np.zeros(3)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return v * ang / (2 * math.sin(ang)) if ang < math.pi - 1e-6 else v * 0 + np.sqrt(np.maximum(np.diag(R) + 1, 0) / 2) * ang


def within_limits(q: Sequence[float], tol: float = 0.0) -> bool:
    q = np.asarray(q, float)[:6]
    return bool(np.all(q[~CONTINUOUS] >= LOWER[~CONTINUOUS] - tol) and np.all(q[~CONTINUOUS] <= UPPER[~CONTINUOUS] + tol))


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

    def close(self) -> None:
        if pb.isConnected(self.client):
            pb.disconnect(self.client)

    def set_q(self, q: Sequence[float]) -> None:
        for j, v in zip(self.arm, q):
            pb.resetJointState(self.body, j, float(v), physicsClientId=self.client)

    def fk(self, q: Sequence[float], link: Optional[str] = None) -> np.ndarray:
        """4x4 pose of `link` (default the TCP) in the base frame."""
        self.set_q(q)
        idx = self.tcp if link is None else self.links[link]
        s = pb.getLinkState(self.body, idx, computeForwardKinematics=True, physicsClientId=self.client)
        T = np.eye(4)
        T[:3, :3] = np.array(pb.getMatrixFromQuaternion(s[5])).reshape(3, 3)
        T[:3, 3] = s[4]
        return T

    def ik(self, pos: Sequence[float], quat: Sequence[float], seeds: Sequence[Sequence[float]]) -> IKResult:
        """Arm joints putting the TCP at `pos` with orientation `quat` (xyzw, base frame), within joint limits.

        Each seed is iterated (reset to the answer, solve again) until the TCP is within `tol`; the first
        answer within limits wins, with continuous joints wrapped to the 2*pi branch nearest the seed.
        """
        best, best_err, reason = None, math.inf, "no IK solution"
        rng = np.random.default_rng(0)  # deterministic restarts after the given seeds
        restarts = [rng.uniform([0, 1.2, 0.8, -math.pi, -math.pi, -math.pi], [2 * math.pi, 5.0, 5.3, math.pi, math.pi, math.pi])
                    for _ in range(self.restarts)]
        for seed in list(seeds) + restarts:
            seed = np.asarray(seed, float)
            q = seed.copy()
            err = math.inf
            for it in range(self.iterations):
                if it == 5 and err > 0.03:  # not converging from this seed: leave it to the Newton steps below
                    break
                self.set_q(q)
                sol = pb.calculateInverseKinematics(self.body, self.tcp, list(pos), list(quat), maxNumIterations=100,
                                                    residualThreshold=1e-6, physicsClientId=self.client)
                q = np.array(sol[:6])
                err = self._error(q, pos, quat)
                if err < 0.02:  # close: damped Newton steps converge faster than more pybullet rounds
                    break
            q = self._refine(q, pos, quat, rounds=15 if err < 0.02 else 40)
            err = self._error(q, pos, quat)
            q = self._wrap(q, seed)
            if err >= self.tol:
                if err < best_err:
                    best_err, reason = err, f"IK did not converge ({err * 1000:.1f} mm off): pose out of reach"
                continue
            if not within_limits(q):
                best_err, reason = min(best_err, err), "IK answer violates the limits of joint 2 or 3"
                continue
            return IKResult(q, err, "")
        return IKResult(best, best_err, reason)

    def _refine(self, q: np.ndarray, pos: Sequence[float], quat: Sequence[float], rounds: int = 15) -> np.ndarray:
        """Damped least-squares steps on the full 6-D pose error with pybullet's Jacobian."""
        Rt = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)
        zeros = [0.0] * len(self.movable)
        for _ in range(rounds):
            T = self.fk(q)
            e = np.r_[np.asarray(pos) - T[:3, 3], _rotvec(Rt @ T[:3, :3].T)]
            if np.linalg.norm(e[:3]) < 2e-5 and np.linalg.norm(e[3:]) < 2e-4:
                break
            full = [pb.getJointState(self.body, j, physicsClientId=self.client)[0] for j in self.movable]
            lin, ang = pb.calculateJacobian(self.body, self.tcp, [0, 0, 0], full, zeros, zeros, physicsClientId=self.client)
            J = np.r_[np.asarray(lin)[:, :6], np.asarray(ang)[:, :6]]
            dq = J.T @ np.linalg.solve(J @ J.T + 1e-4 * np.eye(6), e)
            q = q + np.clip(dq, -0.3, 0.3)
        return q

    def _error(self, q: np.ndarray, pos: Sequence[float], quat: Sequence[float]) -> float:
        T = self.fk(q)
        R = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)
        ang = math.acos(max(-1.0, min(1.0, (np.trace(R.T @ T[:3, :3]) - 1) / 2)))
        return float(np.linalg.norm(T[:3, 3] - np.asarray(pos)) + 0.02 * ang)  # 1 degree counts as 0.35 mm

    @staticmethod
    def _wrap(q: np.ndarray, seed: np.ndarray) -> np.ndarray:
        q = q.copy()
        for i in range(6):
            if CONTINUOUS[i]:
                q[i] = seed[i] + (q[i] - seed[i] + math.pi) % (2 * math.pi) - math.pi
            else:
                q[i] = q[i] % (2 * math.pi)
        return q
