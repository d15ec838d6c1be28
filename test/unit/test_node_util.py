"""ros/node_util: publishing ends quietly only while rospy shuts down, the latest-message cache keeps the last
message per key across threads, and a node whose build fails on a bad parameter logs it as fatal and exits 2."""
import threading

import pytest
import rospy

from ingress_ros1 import config
from ingress_ros1.errors import InputError
from ingress_ros1.ros import node_util


class _Pub:
    def __init__(self, fail=False):
        self.fail, self.sent = fail, []

    def publish(self, msg):
        if self.fail:
            raise rospy.ROSException("publish() to a closed topic")
        self.sent.append(msg)


@pytest.mark.parametrize("shutting_down", [True, False])
def test_publish_is_quiet_only_while_shutting_down(monkeypatch, shutting_down):
    monkeypatch.setattr(rospy.core, "is_shutdown_requested", lambda: shutting_down)
    ok = _Pub()
    assert node_util.publish(ok, "a") is True and ok.sent == ["a"]
    if shutting_down:
        assert node_util.publish(_Pub(fail=True), "b") is False
    else:
        with pytest.raises(rospy.ROSException):
            node_util.publish(_Pub(fail=True), "b")


def test_latest_keeps_the_last_message_of_each_key():
    latest = node_util.Latest()
    image, info = latest.keeper("image"), latest.keeper("info")
    assert latest.get("image", "info") == (None, None)
    threads = [threading.Thread(target=lambda k=k: [image((k, i)) for i in range(200)]) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    info("K")
    got, k = latest.get("image", "info")
    assert got[1] == 199 and k == "K"
    with pytest.raises(KeyError):
        latest.get("depth")  # a key nobody keeps is a mistake, not None


def test_run_node_names_a_bad_parameter_and_exits_2(monkeypatch):
    said = []
    monkeypatch.setattr(rospy, "init_node", lambda name: said.append(("init", name)))
    monkeypatch.setattr(rospy, "logfatal", lambda fmt, *a: said.append(("fatal", fmt % a)))

    def build():
        raise InputError("parameter ~rate must be a number")
    with pytest.raises(SystemExit) as e:
        node_util.run_node("kinect2_sim", build)
    assert e.value.code == 2
    assert said == [("init", "kinect2_sim"), ("fatal", "kinect2_sim: parameter ~rate must be a number")]
    spun = []
    node_util.run_node("x", lambda: "node", spin=spun.append)
    assert spun == ["node"]


def test_node_config_merges_the_private_parameters(monkeypatch):
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: {"manager": {"tick_s": 0.25}})
    assert node_util.node_config("dialogue")["manager"]["tick_s"] == 0.25
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: {})
    assert node_util.node_config("dialogue") == config.load("dialogue")
