"""`./ingress dataset` end to end on two scenes, and one-line errors (exit 2) for bad input."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from ingress_ros1.cli.__main__ import main
from ingress_ros1.corpus import manifest


def test_two_scenes_render_into_a_valid_manifest(tmp_path):
    out = tmp_path / "ds"
    assert main(["dataset", "--scenes", "2", "--seed", "4", "--out", str(out)]) == 0
    recs = manifest.read(str(out / "manifest.jsonl"), check_files=True)
    assert recs and {r.kind for r in recs} <= {"self", "relational"}
    info = json.loads((out / "info.json").read_text())
    assert info["expressions"] == len(recs) and info["scenes"] == 2
    r = recs[0]
    objs = json.loads((out / os.path.dirname(r.image) / "objects.json").read_text())
    indexed = {o["box_index"]: o for o in objs if o["box_index"] is not None}
    assert [indexed[i]["box"] for i in range(len(r.boxes))] == r.boxes
    depth = np.load(out / r.depth)
    assert depth.dtype == np.float32 and depth.shape == (540, 960)
    assert {rec.split for rec in recs if rec.image == r.image} == {r.split}
    notes = {n["id"]: n for n in json.loads((out / os.path.dirname(r.image) / "expressions.json").read_text())}
    for rec in recs:
        if rec.image == r.image:
            n = notes[rec.id]
            assert (n["relation"] is None) == (rec.kind == "self")
            assert all(0 <= i < len(rec.boxes) and i != rec.target for i in n["landmarks"])
            assert rec.target in n["pool"] and all(0 <= i < len(rec.boxes) for i in n["pool"])
            same_kind = [i for i, o in indexed.items() if o["category"] == indexed[rec.target]["category"]]
            if "the " + indexed[rec.target]["category"] + " " in rec.expression + " " and rec.kind == "self":
                assert set(n["pool"]) <= set(same_kind)  # "the cup ..." pools only cups
    # scripts/add_pools.py regenerates the same pools for a corpus written without them
    paths = sorted(out.glob("scenes/*/expressions.json"))
    before = [json.loads(p.read_text()) for p in paths]
    for p, notes in zip(paths, before):
        p.write_text(json.dumps([{k: v for k, v in n.items() if k != "pool"} for n in notes]))
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    done = subprocess.run([sys.executable, os.path.join(root, "scripts", "add_pools.py"), "--data", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert [json.loads(p.read_text()) for p in paths] == before


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "ingress_ros1.cli", "dataset", *args], capture_output=True, text=True)


@pytest.mark.parametrize("args, message", [
    (["--scenes", "0"], "--scenes must be at least 1"),
    (["--scenes", "2", "--workers", "0"], "--workers must be at least 1"),
    ([], "give --scenes N"),
    (["--scenes", "2", "--from-refcoco", "a", "b", "c"], "not both"),
    (["--from-refcoco", "/nonexistent/refs.p", "/nonexistent/instances.json", "/nonexistent"], "does not exist"),
])
def test_bad_input_is_one_line_exit_2(tmp_path, args, message):
    p = _cli(*args, "--out", str(tmp_path / "o"))
    assert p.returncode == 2
    assert message in p.stderr and len(p.stderr.strip().splitlines()) == 1


def test_unwritable_out(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    p = _cli("--scenes", "1", "--out", str(blocker / "sub"))
    assert p.returncode == 2 and "cannot write to output folder" in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1
