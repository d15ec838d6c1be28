"""Grounding input validation: intrinsics finite and positive, implausible depth treated as missing, index lists
de-duplicated and bounded, and `./ingress ground` exits 2 with one line for each of them."""
import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.errors import InputError
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.grounding.validation import check_indices, check_request
from ingress_ros1.geometry import Intrinsics

CFG = config.load("grounding")
ROOT = Path(__file__).resolve().parents[2]
K = Intrinsics(64, 48, 50.0, 50.0, 32.0, 24.0)


def req(**kw):
    base = dict(rgb=np.zeros((48, 64, 3), np.uint8), expression="the red cup", depth=np.full((48, 64), 1.0, np.float32),
                camera=K, boxes=np.array([[1, 1, 20, 20], [30, 5, 60, 40]], np.float32))
    base.update(kw)
    return GroundingRequest(**base)


@pytest.mark.parametrize("field, value, words", [
    ("fx", math.nan, "NaN or infinite"), ("fy", math.inf, "NaN or infinite"), ("cx", math.nan, "NaN or infinite"),
    ("fx", 0.0, "positive"), ("fy", -50.0, "positive"), ("fx", 1e30, "positive"), ("cy", -1e6, "principal point"),
])
def test_bad_intrinsics_are_named_input_errors(field, value, words):
    cam = Intrinsics(**{**K.__dict__, field: value})
    with pytest.raises(InputError, match=words):
        check_request(req(camera=cam), CFG)
    with pytest.raises(InputError, match=words):  # also without depth
        check_request(req(camera=cam, depth=None), CFG)


@pytest.mark.parametrize("value", [3e38, math.inf, -1.0, 0.0, math.nan, 1e-4])
def test_implausible_depth_everywhere_is_no_depth(value):
    with pytest.raises(InputError, match="no valid readings"):
        check_request(req(depth=np.full((48, 64), value, np.float32)), CFG)


def test_implausible_depth_in_places_is_missing_there():
    d = np.full((48, 64), 1.0, np.float32)
    d[:10] = 3e38
    d[10:12] = -2
    out = check_request(req(depth=d), CFG).depth
    assert np.all(out[:12] == 0) and np.all(out[12:] == 1.0)


def test_index_lists_are_deduplicated_in_order_and_bounded():
    assert check_indices("candidate", [3, 1, 3, 3, 0, 1], 5) == [3, 1, 0]
    assert check_indices("candidate", np.array([3, 1, 3]), 5) == [3, 1]  # an array, as a message field may be
    check_request(req(candidate_idxs=[0, 1] * 50), CFG)  # 100 entries: every box at most... still read
    with pytest.raises(InputError, match="6000 entries"):
        check_request(req(candidate_idxs=[0, 1, 0, 1, 0, 1] * 1000), CFG)
    with pytest.raises(InputError, match="excluded list"):
        check_request(req(excluded_idxs=[0] * 101), CFG)
    with pytest.raises(InputError, match="out of range"):
        check_indices("candidate", [0, 2], 2)


def test_ragged_boxes_are_an_input_error():
    with pytest.raises(InputError, match="boxes"):
        check_request(req(boxes=[[1, 1, 20, 20], [1, 2]]), CFG)


@pytest.mark.parametrize("camera, words", [
    ({"fx": float("nan"), "fy": 540, "cx": 480, "cy": 270}, "NaN or infinite"),
    ({"fx": 540, "fy": 0, "cx": 480, "cy": 270}, "positive"),
    ({"fx": 540, "fy": 540, "cx": 480, "cy": 270, "width": 1e400}, "needs numbers"),
])
def test_ground_cli_exits_2_with_one_line(tmp_path, camera, words):
    import cv2
    cv2.imwrite(str(tmp_path / "im.png"), np.zeros((540, 960, 3), np.uint8))
    np.save(tmp_path / "d.npy", np.full((540, 960), 1.0, np.float32))
    (tmp_path / "camera.json").write_text(json.dumps(camera).replace("Infinity", "1e400"))
    p = subprocess.run([str(ROOT / "ingress"), "ground", "--image", str(tmp_path / "im.png"), "--expression", "the cup",
                        "--depth", str(tmp_path / "d.npy"), "--camera", str(tmp_path / "camera.json")],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    lines = [l for l in (p.stdout + p.stderr).splitlines() if l.strip()]
    assert len(lines) == 1 and words in lines[0], lines
