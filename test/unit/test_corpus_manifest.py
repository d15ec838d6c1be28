"""The manifest contract: round trip, and one clear error per kind of bad line."""
import json

import pytest

from ingress_ros1.corpus import manifest
from ingress_ros1.corpus.manifest import ManifestError, Record


def _rec(**kw):
    d = dict(id="a", image="scenes/0/rgb.png", depth="scenes/0/depth.npy",
             camera={"fx": 540.0, "fy": 540.0, "cx": 480.0, "cy": 270.0},
             boxes=[[1, 2, 30, 40], [50, 60, 70, 80]], target=1, expression="the red mug", split="testB", kind="self")
    d.update(kw)
    return d


def test_round_trip(tmp_path):
    recs = [Record(**_rec()), Record(**_rec(id="b", depth=None, camera=None, kind=None, split="train"))]
    p = tmp_path / "manifest.jsonl"
    assert manifest.write(str(p), recs) == 2
    back = manifest.read(str(p))
    assert back == recs
    assert "kind" not in json.loads(p.read_text().splitlines()[1])  # kind is optional and left out when unknown


@pytest.mark.parametrize("change, message", [
    ({"target": 2}, "target must index boxes"),
    ({"target": True}, "target must index boxes"),
    ({"boxes": [[10, 10, 5, 20]]}, "is not \\[x1, y1, x2, y2\\]"),
    ({"boxes": []}, "non-empty list"),
    ({"split": ""}, "split must be a non-empty word"),
    ({"split": 3}, "split must be a non-empty word"),
    ({"split": None}, "split must be a non-empty word"),
    ({"split": "my split"}, "split must be a non-empty word"),
    ({"kind": "spatial"}, "kind must be one of"),
    ({"image": "/abs/rgb.png"}, "relative"),
    ({"depth": "scenes/0/depth.png"}, ".npy"),
    ({"camera": {"fx": 1}}, "camera must be null"),
    ({"expression": "  "}, "expression must be"),
    ({"colour": "red"}, "unknown field"),
])
def test_validation_errors(tmp_path, change, message):
    p = tmp_path / "m.jsonl"
    p.write_text(json.dumps(_rec()) + "\n" + json.dumps(_rec(id="b", **change)) + "\n")
    with pytest.raises(ManifestError, match=message) as e:
        manifest.read(str(p))
    assert f"{p}:2:" in str(e.value) and "\n" not in str(e.value)


@pytest.mark.parametrize("split", ["test", "my_val", "fold-3", "v1.2"])
def test_any_split_word_is_read(tmp_path, split):
    p = tmp_path / "m.jsonl"
    p.write_text(json.dumps(_rec(split=split)) + "\n")
    assert [r.split for r in manifest.read(str(p))] == [split]


def test_missing_field_duplicate_id_bad_json_and_missing_files(tmp_path):
    p = tmp_path / "m.jsonl"
    d = _rec()
    del d["target"]
    p.write_text(json.dumps(d) + "\n")
    with pytest.raises(ManifestError, match="missing field"):
        manifest.read(str(p))
    p.write_text(json.dumps(_rec()) + "\n" + json.dumps(_rec()) + "\n")
    with pytest.raises(ManifestError, match="appears twice"):
        manifest.read(str(p))
    p.write_text("{not json\n")
    with pytest.raises(ManifestError, match="not valid JSON"):
        manifest.read(str(p))
    p.write_text(json.dumps(_rec()) + "\n")
    assert len(manifest.read(str(p))) == 1
    with pytest.raises(ManifestError, match="does not exist"):
        manifest.read(str(p), check_files=True)


def test_fits_round_trip_and_old_manifests(tmp_path):
    """Plain items fit their target alone; ambiguous ones list every box; a line written before `fits` existed loads."""
    p = tmp_path / "m.jsonl"
    old = _rec()  # no fits field, as every manifest written before it
    amb = _rec(id="b", kind="ambiguous", target=0, fits=[0, 1], expression="the mug")
    p.write_text(json.dumps(old) + "\n" + json.dumps(amb) + "\n")
    a, b = manifest.read(str(p))
    assert a.fits == [1] and b.fits == [0, 1] and b.kind == "ambiguous"
    assert Record(**_rec()).to_dict()["fits"] == [1]
    q = tmp_path / "n.jsonl"
    manifest.write(str(q), [a, b])
    assert manifest.read(str(q)) == [a, b]


@pytest.mark.parametrize("change, message", [
    ({"kind": "ambiguous", "target": 0, "fits": [0]}, "at least two"),
    ({"kind": "ambiguous", "target": 1, "fits": [0, 2]}, "out of range"),
    ({"kind": "ambiguous", "target": 1, "fits": [0, 0]}, "does not contain the target|repeats"),
    ({"kind": "ambiguous", "target": 1, "fits": [0]}, "does not contain the target"),
    ({"kind": "ambiguous"}, "missing field.*fits"),
    ({"kind": "self", "fits": [0, 1]}, "unless kind is ambiguous"),
    ({"fits": "0"}, "non-empty list"),
    ({"fits": [True]}, "non-empty list"),
])
def test_bad_fits_is_one_line_with_file_and_line(tmp_path, change, message):
    p = tmp_path / "m.jsonl"
    p.write_text(json.dumps(_rec()) + "\n" + json.dumps(_rec(id="b", **change)) + "\n")
    with pytest.raises(ManifestError, match=message) as e:
        manifest.read(str(p))
    assert str(e.value).startswith(f"{p}:2:") and "\n" not in str(e.value)
