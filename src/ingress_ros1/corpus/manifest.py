"""The manifest contract (DIR/manifest.jsonl, one referring expression per line): record type, read, write, validate."""
from __future__ import annotations

import json
import re
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence

from ..errors import InputError

SPLITS = ("train", "val", "testA", "testB")  # the splits the generated corpus has; a manifest may name any split
SPLIT_NAME = re.compile(r"^\w[\w.-]*$")  # a split name: one word (letters, digits, _ . -), e.g. test, my_val
KINDS = ("self", "relational", "ambiguous")
FIELDS = ("id", "image", "depth", "camera", "boxes", "target", "expression", "split")  # required
OPTIONAL = ("kind", "fits")


class ManifestError(InputError):
    """A manifest line that breaks the format; the message names the file, line and field."""


@dataclass
class Record:
    """One expression: the image (and depth, camera) it is about, every annotated box, which box it refers to."""
    id: str
    image: str  # relative to the manifest's folder, RGB PNG/JPEG
    depth: Optional[str]  # relative .npy float32 metres, or None
    camera: Optional[Dict[str, float]]  # {fx, fy, cx, cy} or None
    boxes: List[List[float]]  # [[x1, y1, x2, y2], ...] pixels
    target: int  # index into boxes
    expression: str
    split: str  # any one-word name: train | val | testA | testB in the generated corpus, test in RefCOCOg
    kind: Optional[str] = None  # self | relational | ambiguous (optional)
    fits: List[int] = field(default_factory=list)  # every box the expression fits; [target] unless ambiguous

    def __post_init__(self) -> None:
        if not self.fits:
            self.fits = [self.target]

    def to_dict(self) -> Dict[str, Any]:
        d = asdict(self)
        if d["kind"] is None:
            d.pop("kind")
        return d


def validate(d: Dict[str, Any]) -> Record:
    """A Record from one parsed JSON object, or ManifestError saying which field is wrong."""
    if not isinstance(d, dict):
        raise ManifestError("a line is not a JSON object")
    missing = [k for k in FIELDS if k not in d]
    if missing:
        raise ManifestError(f"missing field(s): {', '.join(missing)}")
    extra = set(d) - set(FIELDS) - set(OPTIONAL)
    if extra:
        raise ManifestError(f"unknown field(s): {', '.join(sorted(extra))}")
    if not isinstance(d["id"], str) or not d["id"]:
        raise ManifestError("id must be a non-empty string")
    for k in ("image", "depth"):
        v = d[k]
        if v is None and k == "depth":
            continue
        if not isinstance(v, str) or not v or v.startswith("/"):
            raise ManifestError(f"{k} must be a path relative to the manifest's folder, got {v!r}")
    if d["depth"] is not None and not d["depth"].endswith(".npy"):
        raise ManifestError(f"depth must be a .npy file, got {d['depth']!r}")
    cam = d["camera"]
    if cam is not None:
        if not isinstance(cam, dict) or any(not _num(cam.get(k)) for k in ("fx", "fy", "cx", "cy")):
            raise ManifestError("camera must be null or an object with numbers fx, fy, cx, cy")
    boxes = d["boxes"]
    if not isinstance(boxes, list) or not boxes:
        raise ManifestError("boxes must be a non-empty list")
    for b in boxes:
        if not isinstance(b, list) or len(b) != 4 or not all(_num(v) for v in b) or b[2] <= b[0] or b[3] <= b[1]:
            raise ManifestError(f"box {b!r} is not [x1, y1, x2, y2] with x2 > x1 and y2 > y1")
    t = d["target"]
    if isinstance(t, bool) or not isinstance(t, int) or not 0 <= t < len(boxes):
        raise ManifestError(f"target must index boxes (0..{len(boxes) - 1}), got {t!r}")
    if not isinstance(d["expression"], str) or not d["expression"].strip():
        raise ManifestError("expression must be a non-empty string")
    if not isinstance(d["split"], str) or not SPLIT_NAME.match(d["split"]):
        raise ManifestError(f"split must be a non-empty word (letters, digits, _ . -), got {d['split']!r}")
    kind = d.get("kind")
    if kind is not None and kind not in KINDS:
        raise ManifestError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")
    if kind == "ambiguous" and "fits" not in d:
        raise ManifestError("missing field(s): fits (every ambiguous expression lists the boxes it fits)")
    fits = _fits(d.get("fits", [t]), t, len(boxes), kind)
    return Record(d["id"], d["image"], d["depth"], cam, [list(b) for b in boxes], t, d["expression"], d["split"], kind,
                  fits)


def _fits(fits: Any, target: int, n_boxes: int, kind: Optional[str]) -> List[int]:
    """The checked `fits` list: distinct box indices holding the target; several only for kind ambiguous (manifests
    written before the field existed have none: [target])."""
    if not isinstance(fits, list) or not fits or not all(isinstance(i, int) and not isinstance(i, bool) for i in fits):
        raise ManifestError(f"fits must be a non-empty list of box indices, got {fits!r}")
    bad = [i for i in fits if not 0 <= i < n_boxes]
    if bad:
        raise ManifestError(f"fits index {bad[0]} is out of range (0..{n_boxes - 1})")
    if len(set(fits)) != len(fits):
        raise ManifestError(f"fits {fits!r} repeats a box")
    if target not in fits:
        raise ManifestError(f"fits {fits!r} does not contain the target {target}")
    if kind == "ambiguous" and len(fits) < 2:
        raise ManifestError(f"an ambiguous expression must fit at least two boxes, fits is {fits!r}")
    if kind != "ambiguous" and fits != [target]:
        raise ManifestError(f"fits must be [target] ([{target}]) unless kind is ambiguous, got {fits!r}")
    return list(fits)


def _num(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and v == v


def read(path: str, check_files: bool = False) -> List[Record]:
    """All records of a manifest; ManifestError (file:line: what) on the first bad line or repeated id."""
    p = Path(path)
    try:
        lines = p.read_text().splitlines()
    except OSError as e:
        raise ManifestError(f"cannot read manifest '{path}': {e.strerror or e}") from None
    out, ids = [], set()
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            rec = validate(json.loads(line))
        except json.JSONDecodeError as e:
            raise ManifestError(f"{path}:{n}: not valid JSON ({e.msg})") from None
        except ManifestError as e:
            raise ManifestError(f"{path}:{n}: {e}") from None
        if rec.id in ids:
            raise ManifestError(f"{path}:{n}: id {rec.id!r} appears twice")
        ids.add(rec.id)
        if check_files:
            for rel in (rec.image, rec.depth):
                if rel is not None and not (p.parent / rel).exists():
                    raise ManifestError(f"{path}:{n}: file {rel!r} does not exist")
        out.append(rec)
    return out


def write(path: str, records: Iterable[Record]) -> int:
    """Writes records (validated) as JSON lines; returns how many."""
    n = 0
    with open(path, "w") as f:
        for r in records:
            validate(r.to_dict())
            f.write(json.dumps(r.to_dict()) + "\n")
            n += 1
    return n


def append(f, records: Sequence[Record]) -> None:
    """Appends validated records to an open manifest file."""
    for r in records:
        validate(r.to_dict())
        f.write(json.dumps(r.to_dict()) + "\n")
