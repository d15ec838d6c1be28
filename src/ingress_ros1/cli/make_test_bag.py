"""`./ingress make-test-bag OUT.bag`: writes the replay test's input bag (simulated Kinect frames and the user's
utterances, no outputs) from config/test_bag.yaml, so that it never holds answers of older models."""
from __future__ import annotations

import argparse
from pathlib import Path

from .. import paths
from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("make-test-bag", help="write the replay test's input bag (camera frames + utterances)")
    p.add_argument("bag", help="output .bag file (e.g. test/data/replay_inputs.bag)")
    return "make-test-bag"


def run(args: argparse.Namespace) -> int:
    import numpy as np
    import rosbag
    import rospy
    from std_msgs.msg import Header, String

    from .. import config
    from ..ros.image_msgs import camera_info_msg, to_image_msg
    from ..world.scene import SceneSpec
    from ..world.sim_world import SimWorld

    out = Path(args.bag)
    if out.suffix != ".bag" or not out.parent.is_dir():
        raise InputError(f"'{out}' must be a .bag file in an existing folder")
    c = config.load("test_bag")
    root = paths.ROOT
    world = SimWorld(config.load("world"))
    try:
        world.load(SceneSpec.from_json((root / c["scene_file"]).read_text()))
        frame = world.render()
    finally:
        world.close()
    depth_mm = np.clip(np.round(frame.depth * 1000.0), 0, 65535)
    t = float(c["start_s"])
    with rosbag.Bag(str(out), "w", compression="bz2") as bag:
        for _ in range(int(c["frames"])):
            stamp = rospy.Time.from_sec(t)
            h = Header(stamp=stamp, frame_id=c["frame_id"])
            bag.write("/kinect2/qhd/camera_info", camera_info_msg(frame.K, h), stamp)
            bag.write("/kinect2/qhd/image_color_rect", to_image_msg(frame.rgb[:, :, ::-1], "bgr8", h), stamp)
            bag.write("/kinect2/qhd/image_depth_rect", to_image_msg(depth_mm, "16UC1", h), stamp)
            t += float(c["frame_period_s"])
        for gap, words in c["utterances"]:
            t += float(gap)
            bag.write("/ingress/utterance", String(words), rospy.Time.from_sec(t))
    print(f"wrote {out} ({out.stat().st_size / 1e6:.1f} MB)")
    return 0
