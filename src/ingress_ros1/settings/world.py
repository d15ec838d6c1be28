"""Settings of config/world.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

Vec3 = Tuple[float, float, float]
Range = Tuple[float, float]  # [low, high]


@dataclass(frozen=True)
class Camera:
    """camera: the simulated Kinect v2 (the qhd stream of iai_kinect2)."""
    width: int  # image width (pixels)
    height: int  # image height (pixels)
    fx: float  # focal length along x (pixels)
    fy: float  # focal length along y (pixels)
    cx: float  # principal point x (pixels)
    cy: float  # principal point y (pixels)
    near: float  # near clip plane (m)
    far: float  # far clip plane (m)
    eye: Vec3  # camera position in world (m), behind and above the robot
    target: Vec3  # point the optical axis passes through (m)
    depth_noise_m: float  # std of Gaussian depth noise of the simulated sensor (m)


@dataclass(frozen=True)
class Viewpoint:
    """viewpoints/*: a perspective frame, as a camera pose (world frame)."""
    eye: Vec3  # where the viewer's eye is (m)
    target: Vec3  # the point the viewer looks at (m)


@dataclass(frozen=True)
class Viewpoints:
    """viewpoints: the perspective frames of "my left" / "your right"."""
    user_view: Viewpoint  # the person, across the table
    robot_view: Viewpoint  # the robot, behind the table


@dataclass(frozen=True)
class Randomise:
    """randomise: domain randomisation of dataset rendering (all zero = off)."""
    light_jitter: float  # random change of light direction (unit-vector components)
    camera_jitter_m: float  # random change of camera eye/target (m)
    table_tint: float  # random change of the table's colour (0..1)


@dataclass(frozen=True)
class WorldSettings:
    """config/world.yaml: the simulated tabletop (pybullet), frame world: origin under the table centre, z up."""
    physics_hz: int  # pybullet step rate (Hz)
    settle_steps: int  # physics steps to let a new scene come to rest
    table_urdf: str  # from pybullet_data
    table_top_z: float  # height of the table top in world (m)
    robot_base_xyz: Vec3  # MICO base on the table edge (m)
    robot_base_yaw: float  # base yaw in world (rad): arm faces +y, across the table
    workspace_x: Range  # object centres are sampled in this x range (m)
    workspace_y: Range  # ... and this y range (m)
    reach_min: float  # min horizontal distance of an object from the robot base (m)
    reach_max: float  # max horizontal distance (m), inside the MICO's ~0.7 m reach
    clearance: float  # free gap between object footprints (m): room for the fingers
    min_objects: int  # smallest scene a user may ask for
    max_objects: int  # largest scene that still fits uncluttered
    default_objects: Tuple[int, int]  # object-count range when none is given
    label_probability: float  # share of cans, boxes, bottles and jars given a brand label
    min_visible_pixels: int  # an object seen by fewer pixels makes the layout be resampled
    camera_process: bool  # render in a child process that never stalls the physics
    renderer: str  # tiny | egl | auto (tiny: identical images on every machine)
    camera: Camera  # simulated Kinect v2 (qhd stream of iai_kinect2)
    viewpoints: Viewpoints  # perspective frames used for "my left" / "your right"
    randomise: Randomise  # domain randomisation (dataset rendering); all zero = off


SCHEMA = WorldSettings
# Private parameters the kinect2_sim node takes beside world.yaml's keys (launch/sim.launch sets some).
NODE_PARAMS = {
    "seed": int,  # scene sampling seed
    "num_objects": int,  # objects in the first scene (0 = drawn from default_objects)
    "rate": float,  # camera frames published per second (Hz)
    "depth_encoding": str,  # 32FC1 (m) or 16UC1 (mm)
    "with_arm": bool,  # host the simulated MICO driver in this world
    "scene_spec_file": str,  # a scene.json to load instead of sampling ("" = sample)
    "scene_spec_json": str,  # the same as text
    "camera_frame": str,  # tf frame of the camera's optical frame
    "topic_ns": str,  # namespace of the camera topics
    "robot_base_frame": str,  # tf frame of the robot's base
}
