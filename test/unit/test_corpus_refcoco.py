"""RefCOCO conversion on a tiny fixture in the public format (refs(unc).p pickle + COCO instances.json + images)."""
import json
import pickle

import cv2
import numpy as np
import pytest

from ingress_ros1.corpus import manifest
from ingress_ros1.corpus.refcoco import convert
from ingress_ros1.errors import InputError


@pytest.fixture
def refcoco(tmp_path):
    imgs = tmp_path / "train2014"
    imgs.mkdir()
    for n in ("COCO_train2014_000000000001.jpg", "COCO_train2014_000000000002.jpg"):
        cv2.imwrite(str(imgs / n), np.full((40, 60, 3), 128, np.uint8))
    inst = {"images": [{"id": 1, "file_name": "COCO_train2014_000000000001.jpg", "width": 60, "height": 40},
                       {"id": 2, "file_name": "COCO_train2014_000000000002.jpg", "width": 60, "height": 40},
                       {"id": 3, "file_name": "COCO_train2014_000000000003.jpg", "width": 60, "height": 40}],
            "annotations": [{"id": 12, "image_id": 1, "bbox": [30, 5, 20, 30], "category_id": 1},
                            {"id": 11, "image_id": 1, "bbox": [2, 4, 10, 12.5], "category_id": 1},
                            {"id": 21, "image_id": 2, "bbox": [0, 0, 60, 40], "category_id": 3},
                            {"id": 31, "image_id": 3, "bbox": [0, 0, 5, 5], "category_id": 3}],
            "categories": [{"id": 1, "name": "person"}, {"id": 3, "name": "car"}]}
    refs = [{"ref_id": 0, "ann_id": 12, "image_id": 1, "split": "testA", "category_id": 1,
             "sentences": [{"sent": "man on the right", "tokens": ["man", "on", "the", "right"], "sent_id": 0},
                           {"sent": "right guy", "tokens": ["right", "guy"], "sent_id": 1}]},
            {"ref_id": 1, "ann_id": 11, "image_id": 1, "split": "train", "category_id": 1,
             "sentences": [{"sent": "left person", "sent_id": 2}]},
            {"ref_id": 2, "ann_id": 21, "image_id": 2, "split": "val", "category_id": 3,
             "sentences": [{"sent": "car", "sent_id": 3}]},
            {"ref_id": 3, "ann_id": 31, "image_id": 3, "split": "train", "category_id": 3,
             "sentences": [{"sent": "no image"}]}]
    with open(tmp_path / "refs(unc).p", "wb") as f:
        pickle.dump(refs, f, protocol=2)
    (tmp_path / "instances.json").write_text(json.dumps(inst))
    return tmp_path


def test_converts_to_the_manifest(refcoco, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    info = convert(str(refcoco / "refs(unc).p"), str(refcoco / "instances.json"), str(refcoco / "train2014"), str(out))
    recs = manifest.read(str(out / "manifest.jsonl"), check_files=True)  # image paths resolve relative to out/
    assert [r.expression for r in recs] == ["man on the right", "right guy", "left person", "car"]
    r = recs[0]
    assert r.split == "testA" and r.depth is None and r.camera is None and r.kind is None
    assert r.boxes == [[2.0, 4.0, 12.0, 16.5], [30.0, 5.0, 50.0, 35.0]]  # annotations in id order, x1y1x2y2
    assert r.target == 1 and recs[2].target == 0
    assert (out / r.image).resolve() == (refcoco / "train2014" / "COCO_train2014_000000000001.jpg").resolve()
    assert info["expressions"] == 4 and info["images"] == 2
    assert info["skipped_refs"] == {"image file missing": 1}
    assert info["expressions_per_split"] == {"testA": 2, "train": 1, "val": 1}


def test_bad_inputs_are_one_line_errors(refcoco, tmp_path):
    refs, inst, imgs = str(refcoco / "refs(unc).p"), str(refcoco / "instances.json"), str(refcoco / "train2014")
    with pytest.raises(InputError, match="cannot read RefCOCO refs"):
        convert(str(tmp_path / "nope.p"), inst, imgs, str(tmp_path))
    with pytest.raises(InputError, match="not a RefCOCO refs pickle"):
        convert(inst, inst, imgs, str(tmp_path))
    with pytest.raises(InputError, match="not a COCO instances file"):
        (tmp_path / "bad.json").write_text("{}")
        convert(refs, str(tmp_path / "bad.json"), imgs, str(tmp_path))
    with pytest.raises(InputError, match="does not exist"):
        convert(refs, inst, str(tmp_path / "missing"), str(tmp_path))
