"""The Echo Dot bridge's HTTP(S) server: a bounded worker pool, header and body deadlines, POST only, body cap
and framing checks; each request's body goes to an AlexaEndpoint (alexa_endpoint.py)."""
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
from http.server import BaseHTTPRequestHandler, HTTPServer
from typing import Optional

from .alexa_endpoint import AlexaEndpoint, BridgeSettings

log = logging.getLogger("ingress.echo_bridge")
_DRAIN_LIMIT = 4 << 20  # an oversized body up to this size is read and dropped before the 413 (never kept)
_BUSY = b"HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n"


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
                    request.sendall(_BUSY)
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
