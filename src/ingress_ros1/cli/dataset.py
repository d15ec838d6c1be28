"""`./ingress dataset`: render a referring-expression corpus, or convert RefCOCO annotations, into manifest.jsonl."""
from __future__ import annotations

import argparse

from .. import config
from ..errors import InputError
from ..world.scene_io import writable_dir


def add_parser(subs) -> str:
    p = subs.add_parser("dataset",
                        help="render a referring-expression corpus (or convert RefCOCO) to DIR/manifest.jsonl")
    p.add_argument("--scenes", type=int, default=None, help="number of scenes to render")
    p.add_argument("--seed", type=int, default=0, help="corpus seed (integer); decides layouts, splits and wording")
    p.add_argument("--out", required=True, help="output folder (manifest.jsonl, info.json, scenes/)")
    p.add_argument("--workers", type=int, default=1, help="rendering processes (each its own pybullet world)")
    p.add_argument("--splits", default="",
                   help="render only the scenes of these splits (comma-separated, e.g. testA,testB)")
    p.add_argument("--look", default="standard",
                   help="how scenes are drawn: a look of config/corpus.yaml (standard, varied, heldout)")
    p.add_argument("--no-depth", action="store_true", help="do not write depth.npy (depth is null in the manifest)")
    p.add_argument("--from-refcoco", nargs=3, metavar=("REFS_PICKLE", "INSTANCES_JSON", "IMAGES_DIR"), default=None,
                   help="convert RefCOCO refs(unc).p + instances.json instead of rendering")
    return "dataset"


def run(args: argparse.Namespace) -> int:
    if args.from_refcoco and args.scenes is not None:
        raise InputError("give either --scenes N (render) or --from-refcoco (convert), not both")
    if args.from_refcoco:
        from ..corpus.refcoco import convert
        out = writable_dir(args.out)
        info = convert(*args.from_refcoco, str(out))
        print(f"wrote {out}/manifest.jsonl: {info['expressions']} expressions on {info['images']} images "
              f"({', '.join(f'{k} {v}' for k, v in info['expressions_per_split'].items())})")
        return 0
    if args.scenes is None:
        raise InputError("give --scenes N (or --from-refcoco REFS_PICKLE INSTANCES_JSON IMAGES_DIR)")
    if args.scenes < 1:
        raise InputError(f"--scenes must be at least 1, got {args.scenes}")
    if args.workers < 1:
        raise InputError(f"--workers must be at least 1, got {args.workers}")
    splits = [v.strip() for v in args.splits.split(",") if v.strip()]
    from ..corpus.manifest import SPLITS
    bad = [v for v in splits if v not in SPLITS]
    if bad:
        raise InputError(f"unknown split '{bad[0]}' (use {', '.join(SPLITS)})")
    from ..world.looks import check
    look = check(args.look, config.load("corpus"))
    out = writable_dir(args.out)
    from ..corpus.dataset import Job, build
    job = Job(str(out), int(args.seed), config.load("world"), config.load("corpus"), depth=not args.no_depth, look=look)
    info = build(job, args.scenes, workers=min(args.workers, args.scenes), splits=splits)
    print(f"wrote {out}/manifest.jsonl: {info['expressions']} expressions on {info['scenes']} scenes in "
          f"{info['seconds']} s ({', '.join(f'{k} {v}' for k, v in sorted(info['expressions_per_split'].items()))}; "
          f"{', '.join(f'{k} {v}' for k, v in info['expressions_per_kind'].items())}; "
          f"{info['vocabulary_size']} distinct words)")
    return 0
