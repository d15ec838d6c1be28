"""A 20-object latency scene's query, read and through the self stage, for tests of what comes after it."""
from ingress_ros1.evaluation.latency import scene_request
from ingress_ros1.grounding import perspective
from ingress_ros1.grounding.context import Query


def self_staged(g) -> Query:
    """The query of scene_request(20) with every region allowed, its boxes, features, CEL and captions filled in."""
    q = Query(scene_request(20), "ingress")
    g._read(q)
    q.allowed = list(range(len(q.boxes)))
    q.geo_boxes = perspective.apply(q.view, q.boxes, q.req.depth, q.req.camera, q.req.viewpoints, g.cfg["perspective"])
    g._self_stage(q)
    return q
