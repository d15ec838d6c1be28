"""Each bench scene starts from the same simulator state: a scene's outcome does not depend on the scene before it."""
from ingress_ros1.cli.bench_pick import pick_scene
from ingress_ros1.robot.scenario import Scenario

SEEDS = (186, 187)  # in one shared simulator 187's top grasp missed after 186 and held when run alone


def _outcome(row):
    return {k: v for k, v in row.items() if not k.startswith("planning")}  # times vary; nothing else may


def test_two_scenes_give_the_same_outcomes_in_either_order():
    sc = Scenario()
    try:
        first = {s: _outcome(pick_scene(sc, s, put_back=False)) for s in SEEDS}
        second = {s: _outcome(pick_scene(sc, s, put_back=False)) for s in reversed(SEEDS)}
    finally:
        sc.close()
    assert first[187]["grasp"] is not None and first[186]["grasp"] is not None
    assert first == second
