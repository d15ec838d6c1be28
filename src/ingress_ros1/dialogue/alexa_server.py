"""The Echo Dot bridge's HTTP(S) endpoint, ROS-free: verifies each Alexa request, hands the user's words to
`publish`, and answers with the robot's next lines (from a ReplyBox) within Alexa's ~8 s."""
from __future__ import annotations

import io
import json
import logging
import math
import socket
import ssl
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, HTTPServer
from typing import Callable, Dict, List, Optional, Tuple

from .alexa import RequestVerifier, VerificationError, parse_json, speech_response

log = logging.getLogger("ingress.echo_bridge")
_DRAIN_LIMIT = 4 << 20  # an oversized body up to this size is read and dropped before the 413 (never kept)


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


class _DeadlineReader(io.RawIOBase):
    """The socket as a raw stream whose every read ends by `deadline` (monotonic s): a client sending one byte a
    second cannot stretch a request past its timeout the way a per-read socket timeout lets it."""

    def __init__(self, sock):
        self.sock, self.deadline, self.got = sock, math.inf, 0

    def readable(self) -> bool:
        return True

    def readinto(self, b) -> int:
        left = self.deadline - time.monotonic()
        if left <= 0:
            raise socket.timeout("request timed out")
        self.sock.settimeout(min(left, 3600.0))
        n = self.sock.recv_into(b)
        self.got += n
        return n


class _Handler(BaseHTTPRequestHandler):
    """POST to the endpoint path only (405 otherwise); request line and headers must arrive within
    header_timeout_s, the body within body_timeout_s (else 408); every request gets a status line."""
    server: "BridgeServer"
    protocol_version = "HTTP/1.1"

    def setup(self):
        super().setup()
        self._raw = _DeadlineReader(self.connection)
        self.rfile = io.BufferedReader(self._raw)
        self._answered = 0

    def log_message(self, fmt, *args):  # through logging, not stderr
        log.debug("%s " + fmt, self.address_string(), *args)

    def _send(self, status: int, body: dict, close: bool = False) -> None:
        data = json.dumps(body).encode()
        if close:
            self.close_connection = True
        self.send_response(status)
        self.send_header("Content-Type", "application/json;charset=UTF-8")
        self.send_header("Content-Length", str(len(data)))
        if status == 405:
            self.send_header("Allow", "POST")
        if self.close_connection:
            self.send_header("Connection", "close")
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(data)
        self._answered += 1

    def _timed_out(self) -> None:
        self.close_connection = True
        if self._answered and not self._raw.got:  # an idle keep-alive connection: no request, nothing to answer
            return
        self.requestline, self.request_version, self.command = "", "HTTP/1.1", "POST"
        try:
            self._send(408, {"error": "the request did not arrive in time"}, close=True)
        except OSError:
            pass

    def handle_one_request(self):
        self._raw.deadline, self._raw.got = time.monotonic() + float(self.server.cfg.header_timeout_s), 0
        try:
            self.raw_requestline = self.rfile.readline(65537)
            if not self.raw_requestline:
                self.close_connection = True
                return
            if len(self.raw_requestline) > 65536:
                self.requestline, self.request_version, self.command = "", "HTTP/1.1", "POST"
                return self._send(414, {"error": "request line too long"}, close=True)
            if not self.parse_request():  # sent its own 4xx
                return
            if self.command != "POST":
                return self._send(405, {"error": "POST only"}, close=self.command not in ("GET", "HEAD"))
            self._post()
            self.wfile.flush()
        except (socket.timeout, TimeoutError):
            self._timed_out()
        except (ConnectionError, ssl.SSLError, BrokenPipeError):
            self.close_connection = True
        except Exception:  # a bug must still answer: never a connection closed without a status line
            log.exception("echo bridge: error while handling a request")
            try:
                self._send(500, {"error": "internal error"}, close=True)
            except OSError:
                self.close_connection = True

    def _discard(self, n: int) -> None:
        while n > 0:
            chunk = self.rfile.read(min(n, 65536))
            if not chunk:
                return
            n -= len(chunk)

    def _post(self) -> None:
        cfg = self.server.cfg
        if self.path.split("?")[0] != cfg.path:
            return self._send(404, {"error": "not found"}, close=True)
        if self.headers.get("Transfer-Encoding"):
            return self._send(411, {"error": "Content-Length required (no chunked bodies)"}, close=True)
        lengths = self.headers.get_all("Content-Length") or []
        if len(lengths) != 1 or not lengths[0].strip().isdigit() or not lengths[0].strip().isascii():
            # one plain decimal only: several, signed or '1_0' lengths let a proxy and us frame the stream differently
            return self._send(411 if not lengths else 400, {"error": "one decimal Content-Length required"},
                              close=True)
        n = int(lengths[0].strip())
        self._raw.deadline = time.monotonic() + float(cfg.body_timeout_s)
        if n < 0 or n > cfg.max_body_bytes:
            try:
                self._discard(min(max(n, 0), _DRAIN_LIMIT))  # read and dropped in chunks, so the client sees the status
            except (socket.timeout, TimeoutError):
                pass
            return self._send(413, {"error": f"body over {cfg.max_body_bytes} bytes"}, close=True)
        body = self.rfile.read(n)
        if len(body) != n:
            return self._send(400, {"error": f"the body ended after {len(body)} of {n} bytes"}, close=True)
        status, reply = self.server.endpoint.handle(dict(self.headers.items()), body)
        self._raw.deadline = math.inf  # the body is in: the reply is not cut short by what was left of its deadline
        self.connection.settimeout(float(cfg.body_timeout_s))
        self._send(status, reply)


class BridgeServer(HTTPServer):
    """The HTTP server (HTTPS when the settings name a certificate and key), served from a background thread:
    a listen backlog of listen_backlog, requests handled by at most max_workers threads with max_queued more
    waiting (beyond that: 503 at once); TLS handshakes happen in the workers, under header_timeout_s."""

    def __init__(self, cfg: BridgeSettings, endpoint: AlexaEndpoint):
        self.cfg, self.endpoint = cfg, endpoint
        self.request_queue_size = int(cfg.listen_backlog)
        super().__init__((cfg.host, int(cfg.port)), _Handler)
        self.ctx = None
        if cfg.certfile:
            self.ctx = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
            self.ctx.load_cert_chain(cfg.certfile, cfg.keyfile or None)
        self.pool = ThreadPoolExecutor(int(cfg.max_workers), thread_name_prefix="echo_bridge")
        self._slots = threading.BoundedSemaphore(int(cfg.max_workers) + int(cfg.max_queued))
        self.thread: Optional[threading.Thread] = None

    def process_request(self, request, client_address):
        if not self._slots.acquire(blocking=False):
            try:
                if self.ctx is None:
                    request.settimeout(0.5)
                    request.sendall(b"HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n")
            except OSError:
                pass
            self.shutdown_request(request)
            return
        self.pool.submit(self._work, request, client_address)

    def _work(self, request, client_address) -> None:
        try:
            request.settimeout(float(self.cfg.header_timeout_s))
            if self.ctx is not None:
                request = self.ctx.wrap_socket(request, server_side=True)
            self.finish_request(request, client_address)
        except (OSError, ssl.SSLError) as e:  # handshake failures, resets: nothing HTTP to answer
            log.debug("echo bridge: connection from %s ended: %s", client_address, e)
        except Exception:
            log.exception("echo bridge: error in a worker")
        finally:
            self.shutdown_request(request)
            self._slots.release()

    @property
    def url(self) -> str:
        scheme = "https" if self.cfg.certfile else "http"
        return f"{scheme}://{self.server_address[0]}:{self.server_address[1]}{self.cfg.path}"

    def start(self) -> "BridgeServer":
        self.thread = threading.Thread(target=self.serve_forever, args=(0.05,), name="echo_bridge_http", daemon=True)
        self.thread.start()
        return self

    def stop(self) -> None:
        self.shutdown()
        self.server_close()
        self.pool.shutdown(wait=False)
