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
    """p50/p95 of /ingress/ground (grounding.launch) with the boxes in the request, two ways: the image, depth and
    intrinsics in the request too, and (`frame_*`) the node's latest frame from the camera topics, as the stack calls
    it. `server_p50` / `frame_server_p50` are the pipeline's own time inside the node for the same calls: the
    difference is what ROS adds (serialisation, transport, message conversion), measured in one run."""
    import rospy
    from sensor_msgs.msg import CameraInfo, Image
    from std_msgs.msg import Header

    from .. import config
    from ..ros.image_msgs import camera_info_msg, to_image_msg
    from ..ros.launcher import Launch
    topics = config.load("grounding")["ros"]
    out = {}
    with Launch("grounding.launch", ["respawn:=false"]):
        rospy.init_node("ingress_bench", anonymous=True, disable_signals=True)
        from ingress_ros1.srv import Ground
        pubs = [rospy.Publisher(topics[k], m, queue_size=1, latch=True)
                for k, m in (("image_topic", Image), ("depth_topic", Image), ("info_topic", CameraInfo))]
        rospy.wait_for_service("/ingress/ground", 120)
        srv = rospy.ServiceProxy("/ingress/ground", Ground, persistent=True)
        for n in sizes:
            req = scene_request(n)
            h = Header(frame_id="kinect2_rgb_optical_frame", stamp=rospy.Time.now())
            img, dep = to_image_msg(req.rgb, "rgb8", h), to_image_msg(req.depth, "32FC1", h)
            info = camera_info_msg(req.camera, h)
            flat = req.boxes.reshape(-1).tolist()
            row = _timed(lambda: srv(image=img, depth=dep, camera_info=info, expression=req.expression, boxes=flat),
                         repeats)

            def publish_frame() -> None:
                h.stamp = rospy.Time.now()
                for pub, msg in zip(pubs, (img, dep, info)):
                    pub.publish(msg)
                time.sleep(0.2)  # let it arrive before a timed call
            publish_frame()
            deadline = time.monotonic() + 10  # the node's subscriptions connect asynchronously
            while not srv(expression=req.expression, boxes=flat).success and time.monotonic() < deadline:
                time.sleep(0.1)
            # a frame is refused when older than the node's max_image_age_s; a 100-object run takes longer than that
            frame = _timed(lambda: srv(expression=req.expression, boxes=flat), repeats,
                           lambda: (rospy.Time.now() - h.stamp).to_sec() > 5.0 and publish_frame())
            out[str(n)] = {**row, **{f"frame_{k}": v for k, v in frame.items()}}
        rospy.signal_shutdown("bench done")
    return out


def _timed(call, repeats: int, before=lambda: None) -> Dict[str, float]:
    """Round-trip p50/p95 of `call` (a Ground service call) and the p50 of the pipeline time it reports, after one
    warm-up call; `before` runs ahead of each timed call, outside the timing."""
    call()
    ms, server = [], []
    for _ in range(repeats):
        before()
        t0 = time.perf_counter()
        r = call()
        ms.append(1000 * (time.perf_counter() - t0))
        if not r.success:
            raise RuntimeError(f"/ingress/ground failed during the benchmark: {r.message}")
        server.append(1000 * r.seconds)
    return {**_stats(ms), "server_p50": float(np.percentile(server, 50))}
