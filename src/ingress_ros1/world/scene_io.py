"""Writes a rendered scene to a folder: rgb.png, depth.npy, camera.json, objects.json, scene.json."""
from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path
from typing import List

import cv2
import numpy as np

from ..errors import InputError
from .sim_world import Frame, ObjectTruth, SimWorld
from .scene import SceneSpec


def writable_dir(path: str) -> Path:
    """Creates `path` if needed and checks it can be written; an InputError says why not."""
    p = Path(path)
    try:
        p.mkdir(parents=True, exist_ok=True)
        probe = p / ".write_test"
        probe.write_text("")
        probe.unlink()
    except OSError as e:
        raise InputError(f"cannot write to output folder '{path}': {e.strerror or e}") from None
    return p


def write_scene(out: Path, spec: SceneSpec, frame: Frame, truth: List[ObjectTruth]) -> None:
    cv2.imwrite(str(out / "rgb.png"), frame.rgb[:, :, ::-1])
    np.save(out / "depth.npy", frame.depth.astype(np.float32))
    (out / "camera.json").write_text(json.dumps(frame.K.as_dict(), indent=1))
    objs = []
    for o in truth:
        d = asdict(o)
        d.pop("body_id")
        objs.append(d)
    (out / "objects.json").write_text(json.dumps(objs, indent=1))
    (out / "scene.json").write_text(spec.to_json())


def render_scene(world: SimWorld, spec: SceneSpec):
    world.load(spec)
    frame = world.render()
    return frame, world.ground_truth(frame)
