"""echo_bridge node: the Alexa custom-skill endpoint (see ingress_ros1.dialogue.alexa_endpoint) on ROS topics:
the user's words go to /ingress/utterance, the robot's /ingress/say lines come back as outputSpeech."""
from __future__ import annotations

import rospy
from std_msgs.msg import String

from .. import config
from ..errors import InputError
from ..dialogue.alexa_endpoint import AlexaEndpoint, BridgeSettings, ReplyBox
from ..dialogue.alexa_server import BridgeServer
from ..dialogue.alexa_verify import RequestVerifier, VerifierSettings
from .node_util import node_config, publish, route_log, run_node


def _verifier(cfg: dict):
    if config.strict_bool(cfg["insecure_no_verify"], "bridge/insecure_no_verify"):  # only true turns it off
        for _ in range(3):
            rospy.logerr("echo_bridge: REQUEST VERIFICATION IS OFF (insecure_no_verify): anyone who can reach "
                         "this port can command the robot. Development only.")
        return None
    rospy.loginfo("echo_bridge: every request is verified (signature, certificate chain, timestamp, application id)")
    v = VerifierSettings.from_config(cfg["verify"])
    if not v.application_ids:
        rospy.logwarn("echo_bridge: bridge/verify/application_ids is empty: every request will be refused")
    return RequestVerifier(v)


def _build() -> BridgeServer:
    """The started server; a bad parameter, CA file or address is an InputError (OSError: the CA file)."""
    route_log("ingress.echo_bridge", info=rospy.logdebug)
    cfg = node_config("dialogue")
    topics, b = cfg["topics"], cfg["bridge"]
    settings = BridgeSettings.from_config(b)
    verifier = _verifier(b)
    replies = ReplyBox()
    pub = rospy.Publisher(topics["utterance"], String, queue_size=10)
    rospy.Subscriber(topics["say"], String, lambda m: replies.push(m.data), queue_size=20)
    rospy.Subscriber(topics["state"], String, lambda m: replies.set_state(m.data), queue_size=5)
    try:
        server = BridgeServer(settings, AlexaEndpoint(settings, verifier, lambda text: publish(pub, String(text)),
                                                      replies))
    except (OSError, ValueError) as e:
        raise InputError(f"cannot serve on {settings.host}:{settings.port}: {e}") from None
    server.start()
    rospy.loginfo("echo_bridge: Alexa endpoint at %s", server.url)
    rospy.on_shutdown(server.stop)
    return server


def main() -> None:
    # a bad parameter, CA file or address: named, and the bridge does not start
    run_node("echo_bridge", _build, fatal=(InputError, OSError))
