"""`./ingress ground`: the grounding pipeline offline on an image (no roscore), printing and saving the answer."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("ground", help="ground a referring expression in an image (offline, no roscore)")
    p.add_argument("--image", required=True, help="RGB image (PNG/JPEG)")
    p.add_argument("--expression", required=True, help='e.g. "the red cup left of the bowl"')
    p.add_argument("--depth", help="depth .npy (float32 metres), same size as the image")
    p.add_argument("--camera", help="camera.json with fx, fy, cx, cy (extra keys allowed)")
    p.add_argument("--boxes", help="JSON list of [x1, y1, x2, y2] (default: automatic proposals)")
    p.add_argument("--candidates", default="", help="comma-separated box indices to choose among")
    p.add_argument("--exclude", default="", help="comma-separated box indices never to return")
    p.add_argument("--method", default="ingress", choices=["ingress", "s-ingress", "exhaustive"])
    p.add_argument("--json", help="write the result as JSON here ('-' = stdout)")
    p.add_argument("--viz", help="write the annotated picture here (PNG)")
    return "ground"


def _read_json(path: str, what: str):
    try:
        return json.loads(Path(path).read_text())
    except OSError as e:
        raise InputError(f"cannot read {what} '{path}': {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{what} '{path}' is not valid JSON: {e.msg}") from None


def _indices(text: str, name: str):
    try:
        return [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise InputError(f"--{name} must be comma-separated integers, got '{text}'") from None


def load_request(args: argparse.Namespace):
    """A GroundingRequest from the command line's files (shared with the service test, which compares the two)."""
    import cv2

    from .. import config
    from ..grounding.perspective import viewpoints_from_world
    from ..grounding.types import GroundingRequest
    from ..geometry import Intrinsics
    bgr = cv2.imread(args.image, cv2.IMREAD_COLOR)
    if bgr is None:
        raise InputError(f"cannot read image '{args.image}' (not a PNG/JPEG file?)")
    depth = cam = boxes = None
    if args.depth:
        try:
            depth = np.load(args.depth)
        except (OSError, ValueError) as e:
            raise InputError(f"cannot read depth '{args.depth}': {e}") from None
        if depth.dtype.kind not in "fiu":
            raise InputError(f"depth '{args.depth}' is not numeric")
    if args.camera:
        c = _read_json(args.camera, "camera")
        try:
            cam = Intrinsics(int(c.get("width", bgr.shape[1])), int(c.get("height", bgr.shape[0])),
                             float(c["fx"]), float(c["fy"]), float(c["cx"]), float(c["cy"]))
        except (KeyError, TypeError, ValueError, AttributeError, OverflowError):
            raise InputError(f"camera '{args.camera}' needs numbers fx, fy, cx, cy") from None
    if args.boxes:
        boxes = _read_json(args.boxes, "boxes")
        if not isinstance(boxes, list):
            raise InputError("--boxes must hold a JSON list of [x1, y1, x2, y2]")
        try:
            boxes = np.asarray(boxes, np.float64)
        except (TypeError, ValueError):
            raise InputError("--boxes must hold a JSON list of [x1, y1, x2, y2] numbers") from None
    return GroundingRequest(bgr[:, :, ::-1].copy(), args.expression, depth, cam, boxes,
                            _indices(args.candidates, "candidates"), _indices(args.exclude, "exclude"),
                            viewpoints_from_world(config.load("world")))


def _words_note(res) -> str:
    """What the grounder did with words the networks do not know: " (saucer -> plate; left out, unknown: xyzzy)"."""
    parts = [", ".join(f"{k} -> {v}" for k, v in res.words_mapped.items())] if res.words_mapped else []
    parts += [f"left out, unknown: {', '.join(res.words_unknown)}"] if res.words_unknown else []
    return f" ({'; '.join(parts)})" if parts else ""


def run(args: argparse.Namespace) -> int:
    from .. import config
    from ..grounding.validation import check_request
    req = check_request(load_request(args), config.load("grounding"))  # bad input fails before the models load
    from ..grounding.pipeline import Grounder
    from ..grounding.visualise import annotate
    res = Grounder().ground(req, args.method)
    d = res.to_dict()
    if args.json == "-":
        print(json.dumps(d, indent=1))
    else:
        if res.referred_idx < 0:
            print(f"no answer: {res.message}")
        elif res.is_ambiguous:
            print(f"ambiguous between boxes {res.candidate_idxs}: {res.question}")
        else:
            print(f"referred object: box {res.referred_idx} {[round(v) for v in res.referred_box]} "
                  f"(\"{res.captions[res.referred_idx]}\")")
        if res.expression_used != req.expression:
            print(f"read as: \"{res.expression_used}\"" + _words_note(res))
        if args.json:
            Path(args.json).write_text(json.dumps(d, indent=1))
    if args.viz:
        import cv2
        if not cv2.imwrite(args.viz, annotate(req.rgb, res, req.expression)[:, :, ::-1]):
            raise InputError(f"cannot write '{args.viz}'")
    return 0
