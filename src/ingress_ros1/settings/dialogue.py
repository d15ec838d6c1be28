"""Settings of config/dialogue.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Tuple


@dataclass(frozen=True)
class Topics:
    """topics: the ROS topics of the dialogue (relative names)."""
    utterance: str  # the user's words in (std_msgs/String)
    say: str  # the robot's lines out (std_msgs/String)
    state: str  # the state on every change (std_msgs/String, latched)
    image: str  # colour frame snapshotted per command (boxes refer to it)
    depth: str  # registered depth of that moment (sent in arm goals)
    camera_info: str  # intrinsics sent with depth


@dataclass(frozen=True)
class Manager:
    """manager: the dialogue_manager node's waits and choices."""
    answer_timeout_s: float  # silence after a question before it is asked again (s)
    max_reasks: int  # questions repeated after silence before giving up
    ground_timeout_s: float  # a /ingress/ground call taking longer counts as "not found"
    point_timeout_s: float  # stop waiting for a gesture (the question stands) (s)
    pick_timeout_s: float  # a longer /mico/pick_up goal is cancelled and reported (s)
    put_timeout_s: float  # a longer /mico/put_it goal is cancelled and reported (s)
    next_to_relation: str  # PutIt relation used for "next to" / "beside" / "near"
    ground_retry_wait_s: float  # after a failed /ingress/ground, wait for a respawn (s)
    server_wait_s: float  # wait for a service / action server before it is absent (s)
    fresh_frame_wait_s: float  # after an arm action, wait for a frame taken after it (s)
    max_frame_age_s: float  # an older camera frame is not snapshotted (s)
    method: str  # method for /ingress/ground ("" = the server's default)
    tick_s: float  # how often timeouts are checked (s)


@dataclass(frozen=True)
class Verify:
    """bridge/verify: the checks every Alexa request must pass."""
    application_ids: Tuple[str, ...]  # your skill's ids (amzn1.ask.skill...); [] refuses all
    timestamp_tolerance_s: float  # Alexa's limit on the request timestamp's distance from now
    trusted_ca_file: str  # roots the certificate chain must end at
    fetch_timeout_s: float  # timeout of the certificate chain download
    cert_cache_s: float  # a fetched chain is reused this long, checked each time (s)
    cert_cache_entries: int  # chains kept (least recently used dropped), keyed by normalised URL


@dataclass(frozen=True)
class Bridge:
    """bridge: the echo_bridge node, the HTTP(S) endpoint of the Alexa skill."""
    host: str  # bind address (0.0.0.0 only with TLS: cert + key)
    port: int  # TCP port of the endpoint
    path: str  # URL path the skill's endpoint points at
    max_body_bytes: int  # larger request bodies get 413 (Alexa requests are a few kB)
    header_timeout_s: float  # request line and headers must arrive within this, else 408 and closed (s)
    body_timeout_s: float  # the body must arrive within this after the headers, else 408 and closed (s)
    listen_backlog: int  # connections the kernel queues before the server accepts them
    max_workers: int  # requests handled at once (each may wait reply_timeout_s for the robot)
    max_queued: int  # accepted requests waiting for a worker; beyond this 503 at once
    reply_timeout_s: float  # wait for the robot's line, then "one moment" (s; Alexa: ~8)
    settle_s: float  # after a line, wait this long for lines that follow (s)
    stale_line_s: float  # unheard lines older than this are dropped, not spoken (s)
    certfile: str  # PEM certificate: HTTPS when set (with keyfile)
    keyfile: str  # PEM private key for certfile
    slot: str  # the free-text (AMAZON.SearchQuery) slot of the intents
    intents: Dict[str, str]  # intent -> words put before its slot value
    keep_open_states: Tuple[str, ...]  # states in which the Alexa session stays open
    insecure_no_verify: bool  # DEVELOPMENT ONLY: accept unverified requests
    verify: Verify


@dataclass(frozen=True)
class DialogueSettings:
    """config/dialogue.yaml: dialogue_manager reads topics and manager, echo_bridge topics and bridge."""
    topics: Topics
    manager: Manager
    bridge: Bridge


SCHEMA = DialogueSettings
