"""The patterns every node shares: start-up (init_node, config with the node's ~ parameters, a bad parameter
logged as fatal), the latest message of a few topics, publishing that ends quietly when rospy shuts down, and the
core's logging routed to rosout."""
from __future__ import annotations

import logging
import threading
from typing import Any, Callable, Dict, Optional, Tuple, Type

import rospy

from .. import config
from ..errors import InputError


def node_config(name: str) -> Dict[str, Any]:
    """config/<name>.yaml with the node's private parameters (~) merged in as overrides (checked by config.load)."""
    return config.load(name, overrides=rospy.get_param("~", {}) or None)


def run_node(name: str, build: Callable[[], Any], fatal: Tuple[Type[BaseException], ...] = (InputError,),
             spin: Optional[Callable[[Any], None]] = None) -> None:
    """Starts node `name`: init_node, then build() the node object; an exception of `fatal` (a bad parameter or
    file) is logged as fatal with the node's name and exits 2. Then spin(node), or rospy.spin()."""
    rospy.init_node(name)
    try:
        node = build()
    except fatal as e:
        rospy.logfatal("%s: %s", name, e)
        raise SystemExit(2)
    (spin or (lambda _node: rospy.spin()))(node)


class _RosLogHandler(logging.Handler):
    def __init__(self, info: Callable[..., None]):
        super().__init__()
        self.info = info

    def emit(self, record):
        (rospy.logwarn if record.levelno >= logging.WARNING else self.info)("%s", self.format(record))


def route_log(logger: str, info: Callable[..., None] = rospy.loginfo, level: Optional[int] = None) -> None:
    """The core's logger `logger` to rosout: warnings and above as warnings, the rest through `info`."""
    log = logging.getLogger(logger)
    log.addHandler(_RosLogHandler(info))
    if level is not None:
        log.setLevel(level)


def publish(pub: rospy.Publisher, msg: Any) -> bool:
    """pub.publish(msg); False, and nothing raised, once rospy is shutting down (its topics close under a
    publish in flight). Any other failure is raised."""
    try:
        pub.publish(msg)
        return True
    except rospy.ROSException:
        if rospy.core.is_shutdown_requested():
            return False
        raise


class Latest:
    """The last message of each of a few topics, written by rospy's callback threads and read from any other."""

    def __init__(self):
        self._lock = threading.Lock()
        self._msgs: Dict[str, Any] = {}

    def subscribe(self, key: str, topic: str, msg_type: type, **kwargs) -> rospy.Subscriber:
        """Keeps the last message of `topic` under `key` (None until one arrives); queue_size 1 unless given."""
        self._msgs.setdefault(key, None)
        kwargs.setdefault("queue_size", 1)
        return rospy.Subscriber(topic, msg_type, self.keeper(key), **kwargs)

    def keeper(self, key: str) -> Callable[[Any], None]:
        """A callback that keeps its message under `key`."""
        self._msgs.setdefault(key, None)

        def keep(msg) -> None:
            with self._lock:
                self._msgs[key] = msg
        return keep

    def get(self, *keys: str) -> Tuple[Any, ...]:
        """The last messages of `keys`, read together (one moment's view of them)."""
        with self._lock:
            return tuple(self._msgs[k] for k in keys)
