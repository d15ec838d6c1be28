"""`ingress eval` on a manifest with a split outside the generated corpus ('test') and an expression the networks
refuse: the run finishes, the refused expression counts as wrong, its message is in its item and the count printed."""
import json

import cv2
import numpy as np

from ingress_ros1.cli.__main__ import main


def _dataset(tmp_path):
    img = np.full((120, 160, 3), 200, np.uint8)
    img[20:60, 20:60] = (0, 0, 220)  # a red square (BGR)
    img[60:100, 100:140] = (220, 0, 0)  # a blue one
    cv2.imwrite(str(tmp_path / "a.png"), img)
    boxes = [[20, 20, 60, 60], [100, 60, 140, 100]]
    lines = [dict(id=i, image="a.png", depth=None, camera=None, boxes=boxes, target=0, expression=e, split="test")
             for i, e in (("known", "the red block"), ("unknown", "zzqv blorf"))]
    (tmp_path / "manifest.jsonl").write_text("".join(json.dumps(d) + "\n" for d in lines))
    return tmp_path


def test_refused_expression_is_wrong_recorded_and_counted(tmp_path, capsys):
    ds = _dataset(tmp_path)
    out = tmp_path / "res.json"
    assert main(["eval", str(ds), "--split", "test", "--json", str(out), "--no-progress"]) == 0
    printed = capsys.readouterr().out
    res = json.loads(out.read_text())
    assert res["refused"] == 1 and res["accuracy"]["test/all"]["count"] == 2
    items = {it["id"]: it for it in res["items"]}
    assert items["unknown"]["correct"] is False and items["unknown"]["refused"]
    assert "refused" not in items["known"]
    assert "refused: 1 of 2" in printed


def test_split_not_present_names_the_ones_there(tmp_path, capsys):
    ds = _dataset(tmp_path)
    assert main(["eval", str(ds), "--split", "val", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "'val'" in err and "test" in err and len(err.strip().splitlines()) == 1
