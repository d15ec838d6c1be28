"""From another viewpoint the boxes move, but each region's distance and metric size are read from depth where the
camera saw it: reading the camera's depth at a moved box would give another object's depth, or the table's."""
import numpy as np

from ingress_ros1 import config
from ingress_ros1.evaluation.latency import scene_request
from ingress_ros1.grounding import perspective
from ingress_ros1.grounding.context import Query
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.models import region_features as RF


def _self_stage(g, req, view):
    q = Query(req, "ingress")
    g._read(q)
    q.allowed = list(range(len(q.boxes)))
    views = perspective.viewpoints_from_world(config.load("world"))
    q.geo_boxes = perspective.apply(view, q.boxes, q.req.depth, q.req.camera, views, g.cfg["perspective"])
    g._self_stage(q)
    return q


def test_the_user_view_moves_the_boxes_but_not_their_distance_and_size():
    g, req = Grounder(), scene_request(8)
    W, H, K = req.rgb.shape[1], req.rgb.shape[0], req.camera
    q = _self_stage(g, req, "user_view")
    assert not np.allclose(q.geo_boxes, q.boxes)  # the person across the table sees them elsewhere
    np.testing.assert_allclose(q.geom[:, :5], RF.geometry(q.geo_boxes, W, H)[:, :5])
    np.testing.assert_allclose(q.geom[:, 5:], RF.geometry(q.boxes, W, H, q.req.depth, K.fx, K.fy)[:, 5:])
    assert (q.geom[:, 5] > 0).all()
    cam = _self_stage(g, scene_request(8), "camera")
    np.testing.assert_allclose(q.geom[:, 5:], cam.geom[:, 5:])  # the same distances and sizes as the camera's
