"""Camera-view facts from a real render: image-left is lateral-negative, nearer the camera is depth-smaller."""
from ingress_ros1 import config
from ingress_ros1.corpus.facts import facts_from_spec, facts_from_truth
from ingress_ros1.corpus.relations import behind, in_front_of, left_of, right_of
from ingress_ros1.world.scene import ObjectSpec, SceneSpec
from ingress_ros1.world.scene_io import render_scene
from ingress_ros1.world.sim_world import SimWorld


def test_rendered_layout_matches_the_words(world_cfg):
    spec = SceneSpec(seed=0, objects=[ObjectSpec("block", "red", "medium", -0.2, 0.0, 0.0),   # world -x
                                      ObjectSpec("block", "blue", "medium", 0.2, 0.0, 0.0),   # world +x
                                      # farther from the robot/camera
                                      ObjectSpec("block", "green", "medium", 0.0, 0.14, 0.0),
                                      ObjectSpec("block", "yellow", "medium", 0.0, -0.12, 0.0)])  # nearer
    world = SimWorld(world_cfg)
    try:
        frame, truth = render_scene(world, spec)
    finally:
        world.close()
    red, blue, green, yellow = facts_from_truth(truth, frame.R, frame.t)
    cfg = config.settings("corpus").relations
    assert red.u < blue.u and red.lateral < blue.lateral
    assert left_of(red, blue, cfg) is True and right_of(blue, red, cfg) is True and left_of(blue, red, cfg) is False
    assert yellow.depth < green.depth and truth[3].box[3] > truth[2].box[3]  # nearer = lower in the image
    assert in_front_of(yellow, green, cfg) is True and behind(green, yellow, cfg) is True
    # the no-render approximation used by the language tests agrees on the layout
    approx = facts_from_spec(spec, world_cfg)
    for a, b in zip(approx, (red, blue, green, yellow)):
        assert abs(a.lateral - b.lateral) < 0.02 and abs(a.depth - b.depth) < 0.02
