"""echo_bridge node: the Alexa custom-skill endpoint (see ingress_ros1.dialogue.alexa_endpoint) on ROS topics:
the user's words go to /ingress/utterance, the robot's /ingress/say lines come back as outputSpeech."""
from __future__ import annotations

import logging

import rospy
from std_msgs.msg import String

from .. import config
from ..errors import InputError
from ..dialogue.alexa_endpoint import AlexaEndpoint, BridgeSettings, ReplyBox
from ..dialogue.alexa_server import BridgeServer
from ..dialogue.alexa_verify import RequestVerifier, VerifierSettings


class _RosLogHandler(logging.Handler):
    def emit(self, record):
        (rospy.logwarn if record.levelno >= logging.WARNING else rospy.logdebug)("%s", self.format(record))


def _verifier(cfg: dict):
    if config.strict_bool(cfg.get("insecure_no_verify", False), "bridge/insecure_no_verify"):  # only true turns it off
        for _ in range(3):
            rospy.logerr("echo_bridge: REQUEST VERIFICATION IS OFF (insecure_no_verify): anyone who can reach "
                         "this port can command the robot. Development only.")
        return None
    rospy.loginfo("echo_bridge: every request is verified (signature, certificate chain, timestamp, application id)")
    v = VerifierSettings.from_config(cfg.get("verify") or {})
    if not v.application_ids:
        rospy.logwarn("echo_bridge: bridge/verify/application_ids is empty: every request will be refused")
    return RequestVerifier(v)


def _publisher(pub):
    def publish(text: str) -> None:
        try:
            pub.publish(String(text))
        except rospy.ROSException:  # shutting down: the topic is closed
            pass
    return publish


def main() -> None:
    rospy.init_node("echo_bridge")
    logging.getLogger("ingress.echo_bridge").addHandler(_RosLogHandler())
    try:
        cfg = config.load("dialogue", overrides=rospy.get_param("~", {}))
        topics, b = cfg["topics"], cfg["bridge"]
        settings = BridgeSettings.from_config(b)
        verifier = _verifier(b)
    except (InputError, OSError) as e:  # a bad parameter or CA file: named, and the bridge does not start
        rospy.logfatal("echo_bridge: %s", e)
        raise SystemExit(2)
    replies = ReplyBox()
    pub = rospy.Publisher(topics["utterance"], String, queue_size=10)
    rospy.Subscriber(topics["say"], String, lambda m: replies.push(m.data), queue_size=20)
    rospy.Subscriber(topics["state"], String, lambda m: replies.set_state(m.data), queue_size=5)
    try:
        server = BridgeServer(settings, AlexaEndpoint(settings, verifier, _publisher(pub), replies))
    except (OSError, ValueError) as e:
        rospy.logfatal("echo_bridge: cannot serve on %s:%s: %s", settings.host, settings.port, e)
        raise SystemExit(2)
    server.start()
    rospy.loginfo("echo_bridge: Alexa endpoint at %s", server.url)
    rospy.on_shutdown(server.stop)
    rospy.spin()
