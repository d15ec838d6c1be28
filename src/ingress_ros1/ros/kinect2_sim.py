"""kinect2_sim node: hosts the pybullet tabletop, publishes the iai_kinect2 qhd topics, tf frames and scene services."""
from __future__ import annotations

import json
import threading
from dataclasses import asdict

import numpy as np
import rospy
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header

from .. import config
from ..errors import InputError
from ..geometry import look_at
from ..world.scene import SceneSpec, sample_scene
from ..world.sim_world import SimWorld
from .image_msgs import camera_info_msg, to_image_msg
from .node_util import node_config, publish, run_node
from .tf_frames import transform, yaw_matrix


class Kinect2SimNode:
    """Owns the SimWorld (guarded by `lock`: the arm driver steps the same world) and its camera publishers."""

    def __init__(self):
        self.cfg = node_config("world")
        self.lock = threading.RLock()
        self.world = SimWorld(self.cfg)
        self.frame_id = rospy.get_param("~camera_frame", "kinect2_rgb_optical_frame")
        self.depth_encoding = rospy.get_param("~depth_encoding", "32FC1")
        if self.depth_encoding not in ("32FC1", "16UC1"):
            raise InputError(f"~depth_encoding must be 32FC1 or 16UC1, got {self.depth_encoding}")
        ns = rospy.get_param("~topic_ns", "kinect2/qhd")
        self.pub_rgb = rospy.Publisher(f"{ns}/image_color_rect", Image, queue_size=1)
        self.pub_depth = rospy.Publisher(f"{ns}/image_depth_rect", Image, queue_size=1)
        self.pub_info = rospy.Publisher(f"{ns}/camera_info", CameraInfo, queue_size=1, latch=True)
        seed = int(rospy.get_param("~seed", 0))
        n = int(rospy.get_param("~num_objects", 0)) or self._default_count(seed)
        spec_json = rospy.get_param("~scene_spec_json", "")
        spec_file = rospy.get_param("~scene_spec_file", "")
        if spec_file and not spec_json:
            try:
                spec_json = open(spec_file).read()
            except OSError as e:
                raise InputError(f"cannot read ~scene_spec_file '{spec_file}': {e.strerror}") from None
        with self.lock:
            self.world.load(SceneSpec.from_json(spec_json) if spec_json else sample_scene(seed, n, self.cfg))
        self.arm = None
        # the simulated MICO driver steps this world's physics under self.lock
        if config.strict_bool(rospy.get_param("~with_arm", True), "~with_arm"):
            from .mico_sim_driver import MicoSimDriver
            self.arm = MicoSimDriver(self.world, self.lock, self.cfg)
        self.mirror, self.arm_model = None, None
        if self.cfg["camera_process"]:
            self._start_mirror()
        self.tf_static = tf2_ros.StaticTransformBroadcaster()
        self._publish_static_frames()
        from ingress_ros1.srv import GetObjects, GetObjectsResponse, ResetScene, ResetSceneResponse
        self._reset_resp, self._objects_resp = ResetSceneResponse, GetObjectsResponse
        rospy.Service("sim/reset_scene", ResetScene, self.on_reset)
        rospy.Service("sim/get_objects", GetObjects, self.on_get_objects)
        self.rate = float(rospy.get_param("~rate", 1.0))
        self.timer = rospy.Timer(rospy.Duration(1.0 / self.rate), self.publish_frame)
        rospy.loginfo("kinect2_sim: %d objects, publishing %s at %.1f Hz", len(self.world.bodies), ns, self.rate)

    def _default_count(self, seed: int) -> int:
        lo, hi = self.cfg["default_objects"]
        return int(np.random.default_rng(seed).integers(lo, hi + 1))

    def _publish_static_frames(self) -> None:
        stamp = rospy.Time.now()
        c = self.cfg
        I = np.eye(3)
        tfs = [transform("world", "table", I, [0, 0, c["table_top_z"]], stamp),
               transform("world", rospy.get_param("~robot_base_frame", "mico_base"), yaw_matrix(c["robot_base_yaw"]),
                         c["robot_base_xyz"], stamp)]
        R, t = self.world.camera_pose()
        tfs.append(transform("world", self.frame_id, R, t, stamp))
        for name, vp in c["viewpoints"].items():
            Rv, tv = look_at(vp["eye"], vp["target"])
            tfs.append(transform("world", name, Rv, tv, stamp))
        self.tf_static.sendTransform(tfs)

    def _start_mirror(self) -> None:
        from ..robot import kinematics
        from ..world.bullet import pb
        from ..world.render_mirror import ArmModel, RenderMirror
        if self.arm is not None:
            orn = pb.getQuaternionFromEuler([0, 0, float(self.cfg["robot_base_yaw"])])
            self.arm_model = ArmModel(str(kinematics.URDF), list(self.cfg["robot_base_xyz"]), list(orn),
                                      self.arm.sim.body)
        self.mirror = RenderMirror(self.cfg)
        rospy.on_shutdown(self.mirror.close)
        with self.lock:
            self.mirror.load(self.world, self.arm_model)

    def _render(self):
        """(frame, stamp): the camera frame and the moment the world looked like it (before the ~1 s render, so
        tf at that stamp shows the arm where the image does); only the pose snapshot holds the world lock."""
        if self.mirror is None:
            with self.lock:
                return self.world.render(), rospy.Time.now()
        from ..world.render_mirror import snapshot
        with self.lock:
            pose, stamp = snapshot(self.world, self.arm_model), rospy.Time.now()
        return self.mirror.render(self.world, pose), stamp

    def publish_frame(self, _event=None) -> None:
        if rospy.is_shutdown():
            return
        try:
            frame, stamp = self._render()
        except (OSError, RuntimeError, EOFError):
            if rospy.core.is_shutdown_requested():  # the render process was closed under a frame in flight
                return
            raise
        header = Header(stamp=stamp, frame_id=self.frame_id)
        depth = frame.depth
        if self.depth_encoding == "16UC1":
            depth = np.clip(np.round(depth * 1000.0), 0, 65535)
        for pub, msg in ((self.pub_info, camera_info_msg(frame.K, header)),
                         (self.pub_rgb, to_image_msg(frame.rgb[:, :, ::-1], "bgr8", header)),
                         (self.pub_depth, to_image_msg(depth, self.depth_encoding, header))):
            if not publish(pub, msg):
                return

    def on_reset(self, req):
        try:
            if req.scene_spec_json.strip():
                spec = SceneSpec.from_json(req.scene_spec_json)
            else:
                spec = sample_scene(int(req.seed), int(req.num_objects) or self._default_count(req.seed), self.cfg)
            if self.arm is not None:  # whatever the arm went through, it comes back home with finite joints
                self.arm.reset_arm()
                if self.arm_model is not None:
                    self.arm_model.body = self.arm.sim.body
            with self.lock:
                self.world.load(spec)
                if self.mirror is not None:
                    self.mirror.load(self.world, self.arm_model)
        except InputError as e:
            return self._reset_resp(False, str(e), "")
        self.publish_frame()
        return self._reset_resp(True, f"scene with {len(spec.objects)} objects", spec.to_json())

    def on_get_objects(self, _req):
        frame, _ = self._render()
        with self.lock:
            truth = self.world.ground_truth(frame)
        objs = [{k: v for k, v in asdict(o).items() if k != "body_id"} for o in truth]
        return self._objects_resp(True, f"{len(objs)} objects", json.dumps(objs))


def main() -> None:
    run_node("kinect2_sim", Kinect2SimNode)
