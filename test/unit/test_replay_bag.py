"""The committed replay bag holds inputs only (camera and utterances, no answers of any model), stays small, and
matches config/test_bag.yaml, the recipe `./ingress make-test-bag` rebuilds it from."""
from pathlib import Path

import rosbag

from ingress_ros1 import config

BAG = Path(__file__).resolve().parents[1] / "data" / "replay_inputs.bag"
INPUTS = {"/kinect2/qhd/image_color_rect", "/kinect2/qhd/image_depth_rect", "/kinect2/qhd/camera_info",
          "/ingress/utterance"}


def test_bag_holds_inputs_only_and_is_small():
    assert BAG.stat().st_size < 20e6
    c = config.load("test_bag")
    with rosbag.Bag(str(BAG)) as bag:
        info = bag.get_type_and_topic_info()
        assert set(info.topics) == INPUTS
        said = [m.data for _, m, _ in bag.read_messages(["/ingress/utterance"])]
        depth = [m for _, m, _ in bag.read_messages(["/kinect2/qhd/image_depth_rect"])]
    assert said == [words for _, words in c["utterances"]]
    assert len(depth) == c["frames"] and all(m.encoding == "16UC1" and m.width == 960 for m in depth)
