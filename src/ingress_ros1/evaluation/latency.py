"""`ingress bench`: grounding latency per scene size, two-stage vs exhaustive pairs, offline and over ROS."""
from __future__ import annotations

import time
from collections import defaultdict
from typing import Dict, List, Sequence

import numpy as np

from ..grounding.types import GroundingRequest

EXPRESSION = "the red cup to the left of the bowl"


def scene_request(n_objects: int, seed: int = 0) -> GroundingRequest:
    """A rendered 12-object tabletop with its real boxes, padded with random boxes up to n_objects."""
    from .. import config
    from ..world.scene import sample_scene
    from ..world.sim_world import SimWorld
    wcfg = config.load("world")
    w = SimWorld(wcfg)
    w.load(sample_scene(seed, 12, wcfg))
    f = w.render()
    boxes = [o.box for o in w.ground_truth(f) if o.visible_pixels > 0]
    w.close()
    rng = np.random.default_rng(seed)
    while len(boxes) < n_objects:
        s = rng.integers(30, 80, 2)
        x, y = rng.integers(0, f.K.width - s[0]), rng.integers(0, f.K.height - s[1])
        boxes.append([int(x), int(y), int(x + s[0]), int(y + s[1])])
    return GroundingRequest(f.rgb, EXPRESSION, f.depth, f.K, np.array(boxes[:n_objects], np.float32))


def _stats(ms: Sequence[float]) -> Dict[str, float]:
    a = np.asarray(ms)
    return {"p50": float(np.percentile(a, 50)), "p95": float(np.percentile(a, 95)), "mean": float(a.mean())}


def offline(grounder, sizes: List[int], repeats: int) -> Dict:
    out = {}
    warm = scene_request(sizes[0])
    for method in ("ingress", "exhaustive"):  # first calls pay for lazy torch/NLTK set-up: not part of a query
        grounder.ground(GroundingRequest(warm.rgb, warm.expression, warm.depth, warm.camera, warm.boxes.copy()), method)
    for n in sizes:
        base = scene_request(n)
        row = {}
        for method in ("ingress", "exhaustive"):
            ms, stages = [], defaultdict(list)
            for _ in range(repeats):
                req = GroundingRequest(base.rgb, base.expression, base.depth, base.camera, base.boxes.copy())
                t0 = time.perf_counter()
                res = grounder.ground(req, method)
                ms.append(1000 * (time.perf_counter() - t0))
                for k, v in res.timings.items():
                    stages[k].append(1000 * v)
            row[method] = {**_stats(ms), "stages_ms": {k: float(np.mean(v)) for k, v in stages.items()},
                           "relevant": len(res.relevant_idxs)}
        row["speedup_p50"] = row["exhaustive"]["p50"] / row["ingress"]["p50"]
        out[str(n)] = row
    return out


def over_ros(sizes: List[int], repeats: int) -> Dict:
    """p50/p95 of /ingress/ground called with the image, depth and boxes in the request (grounding.launch), and
    `server_p50`, the pipeline's own time inside the node for the same calls: the difference is what ROS adds
    (serialisation, transport, message conversion), measured in one run."""
    import rospy
    from std_msgs.msg import Header

    from ..ros.image_msgs import camera_info_msg, to_image_msg
    from ..ros.launcher import Launch
    out = {}
    with Launch("grounding.launch", ["respawn:=false"]):
        rospy.init_node("ingress_bench", anonymous=True, disable_signals=True)
        from ingress_ros1.srv import Ground
        rospy.wait_for_service("/ingress/ground", 120)
        srv = rospy.ServiceProxy("/ingress/ground", Ground, persistent=True)
        for n in sizes:
            req = scene_request(n)
            h = Header(frame_id="kinect2_rgb_optical_frame")
            img, dep = to_image_msg(req.rgb, "rgb8", h), to_image_msg(req.depth, "32FC1", h)
            info = camera_info_msg(req.camera, h)
            flat = req.boxes.reshape(-1).tolist()
            ms, server = [], []
            srv(image=img, depth=dep, camera_info=info, expression=req.expression, boxes=flat)  # warm-up
            for _ in range(repeats):
                t0 = time.perf_counter()
                r = srv(image=img, depth=dep, camera_info=info, expression=req.expression, boxes=flat)
                ms.append(1000 * (time.perf_counter() - t0))
                server.append(1000 * r.seconds)
            out[str(n)] = {**_stats(ms), "server_p50": float(np.percentile(server, 50))}
        rospy.signal_shutdown("bench done")
    return out
