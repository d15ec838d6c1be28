"""`./ingress scene`: build a seeded (or given) tabletop scene, render the Kinect view, write it to a folder."""
from __future__ import annotations

import argparse
from pathlib import Path

from .. import config
from ..errors import InputError
from ..world.scene import SceneSpec, sample_scene
from ..world.scene_io import render_scene, writable_dir, write_scene
from ..world.sim_world import SimWorld


def add_parser(subs) -> str:
    p = subs.add_parser("scene",
                        help="render a simulated tabletop scene to rgb.png, depth.npy, camera.json, objects.json")
    p.add_argument("--seed", type=int, default=0, help="layout seed (integer)")
    p.add_argument("--objects", type=int, default=None, help="number of objects (default: random from config)")
    p.add_argument("--categories", default=None, help="comma-separated categories to draw from (default: all)")
    p.add_argument("--spec", default=None, help="scene.json to reproduce instead of sampling")
    p.add_argument("--out", required=True, help="output folder")
    return "scene"


def run(args: argparse.Namespace) -> int:
    cfg = config.load("world")
    out = writable_dir(args.out)
    if args.spec:
        try:
            spec = SceneSpec.from_json(Path(args.spec).read_text())
        except OSError as e:
            raise InputError(f"cannot read scene spec '{args.spec}': {e.strerror}") from None
    else:
        n = args.objects
        if n is None:
            import numpy as np
            lo, hi = cfg["default_objects"]
            n = int(np.random.default_rng(args.seed).integers(lo, hi + 1))
        cats = [c.strip() for c in args.categories.split(",")] if args.categories else None
        spec = sample_scene(args.seed, n, cfg, cats)
    world = SimWorld(cfg)
    try:
        frame, truth = render_scene(world, spec)
    finally:
        world.close()
    write_scene(out, spec, frame, truth)
    names = ", ".join(f"{o.colour} {o.category}" for o in truth)
    print(f"wrote {out}/rgb.png, depth.npy, camera.json, objects.json, scene.json: {len(truth)} objects ({names})")
    return 0
