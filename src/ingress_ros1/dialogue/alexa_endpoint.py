"""The Echo Dot bridge's request logic, ROS-free: one verified Alexa request in, the user's words handed to
`publish`, and the robot's next lines (from a ReplyBox) spoken back within Alexa's ~8 s."""
from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Tuple

from .alexa import VerificationError, parse_json, speech_response
from .alexa_verify import RequestVerifier

log = logging.getLogger("ingress.echo_bridge")


@dataclass
class BridgeSettings:
    """config/dialogue.yaml `bridge` section (without `verify`)."""
    host: str = "127.0.0.1"
    port: int = 8443
    path: str = "/alexa"
    max_body_bytes: int = 65536
    header_timeout_s: float = 2.0
    body_timeout_s: float = 2.0
    listen_backlog: int = 512
    max_workers: int = 256
    max_queued: int = 256
    reply_timeout_s: float = 6.5
    settle_s: float = 0.4
    stale_line_s: float = 120.0
    certfile: str = ""
    keyfile: str = ""
    slot: str = "utterance"
    intents: Dict[str, str] = field(default_factory=lambda: {"CommandIntent": ""})
    builtin: Dict[str, str] = field(default_factory=lambda: {"AMAZON.YesIntent": "yes", "AMAZON.NoIntent": "no",
                                                             "AMAZON.StopIntent": "stop",
                                                             "AMAZON.CancelIntent": "cancel",
                                                             "AMAZON.StartOverIntent": "start over"})
    keep_open_states: List[str] = field(default_factory=lambda: ["grounding", "asking", "waiting_for_answer",
                                                                 "picking", "placing"])
    welcome: str = "Hello. What should I do?"
    help: str = "Tell me what to pick up, for example: pick up the red cup."
    one_moment: str = "One moment."
    reprompt: str = "What should I do?"

    @classmethod
    def from_config(cls, d: dict) -> "BridgeSettings":
        return cls(**{k: v for k, v in d.items() if k in cls.__dataclass_fields__})


class ReplyBox:
    """The robot's lines (from /ingress/say) and its latest dialogue state, shared between ROS and HTTP threads."""

    def __init__(self, clock: Callable[[], float] = time.monotonic):
        self.clock = clock
        self._lines: List[Tuple[float, str]] = []
        self.state = "idle"
        self.answered_at: Optional[float] = None   # when the bridge last answered Alexa (None: never)
        self._cv = threading.Condition()

    def push(self, line: str) -> None:
        with self._cv:
            self._lines.append((self.clock(), line))
            self._cv.notify_all()

    def set_state(self, state: str) -> None:
        with self._cv:
            self.state = state

    def mark_answered(self) -> None:
        with self._cv:
            self.answered_at = self.clock()

    def take_pending(self, max_age: float) -> List[str]:
        """Lines said since the last answer to Alexa (not older than max_age), removed from the box; lines of a
        typed conversation (no Alexa answer before them) are dropped."""
        with self._cv:
            now, since = self.clock(), self.answered_at
            lines = [t for s, t in self._lines if since is not None and s >= since and now - s <= max_age]
            self._lines.clear()
            return lines

    def wait(self, timeout: float, settle: float) -> List[str]:
        """The next lines: waits up to `timeout` for one, then `settle` more for any that follow it."""
        end = time.monotonic() + timeout
        with self._cv:
            while not self._lines and time.monotonic() < end:
                self._cv.wait(end - time.monotonic())
            if not self._lines:
                return []
            settle_end = min(end + settle, time.monotonic() + settle)
            n = len(self._lines)
            while time.monotonic() < settle_end:
                self._cv.wait(settle_end - time.monotonic())
                if len(self._lines) == n:
                    break
                n = len(self._lines)
            lines = [t for _, t in self._lines]
            self._lines.clear()
            return lines


class AlexaEndpoint:
    """One request in, (HTTP status, JSON body) out. verifier=None is the development mode (no checks)."""

    def __init__(self, settings: BridgeSettings, verifier: Optional[RequestVerifier],
                 publish: Callable[[str], None], replies: ReplyBox):
        self.cfg, self.verifier, self.publish, self.replies = settings, verifier, publish, replies

    def handle(self, headers: Dict[str, str], body: bytes) -> Tuple[int, dict]:
        try:
            env = self.verifier.verify(headers, body) if self.verifier else parse_json(body)
        except VerificationError as e:
            log.warning("refused an Alexa request: %s", e)
            return e.status, {"error": str(e)}
        req = env["request"]
        kind = req.get("type", "")
        if kind == "SessionEndedRequest":
            return 200, {"version": "1.0", "response": {}}
        if kind == "LaunchRequest":
            pending = self.replies.take_pending(self.cfg.stale_line_s)
            return 200, self._speak(pending or [self.cfg.welcome], keep_open=True)
        if kind != "IntentRequest":
            return 200, self._speak([self.cfg.help], keep_open=True)
        intent = req.get("intent") or {}
        name = intent.get("name", "")
        if name == "AMAZON.HelpIntent":
            return 200, self._speak([self.cfg.help], keep_open=True)
        if name in self.cfg.intents:
            slot = (intent.get("slots") or {}).get(self.cfg.slot) or {}
            text = f"{self.cfg.intents[name]} {slot.get('value') or ''}".strip()
        elif name in self.cfg.builtin:
            text = self.cfg.builtin[name]
        else:  # FallbackIntent and anything else: let the dialogue manager give its clarifying reply
            text = ""
        pending = self.replies.take_pending(self.cfg.stale_line_s)
        self.publish(text)
        lines = self.replies.wait(self.cfg.reply_timeout_s, self.cfg.settle_s)
        if not lines:
            return 200, self._speak(pending + [self.cfg.one_moment], keep_open=True)
        stop = name in ("AMAZON.StopIntent", "AMAZON.CancelIntent")
        return 200, self._speak(pending + lines, keep_open=False if stop else None)

    def _speak(self, lines: List[str], keep_open: Optional[bool]) -> dict:
        self.replies.mark_answered()
        text = " ".join(lines)
        if keep_open is None:
            keep_open = text.rstrip().endswith("?") or self.replies.state in self.cfg.keep_open_states
        return speech_response(text, end_session=not keep_open, reprompt=self.cfg.reprompt if keep_open else "")
