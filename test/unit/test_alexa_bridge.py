"""The Echo Dot bridge's HTTP endpoint with real request verification: a CA, intermediate and signing certificate
made here, served by a local HTTP server that the certificate fetch is pointed at. Good requests are answered with
the robot's line; every bad one gets an HTTP error and nothing is published."""
import base64
import datetime as dt
import http.client
import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import urlparse
from urllib.request import urlopen

import pytest
from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import padding, rsa
from cryptography.x509.oid import NameOID

from ingress_ros1.dialogue import phrases
from ingress_ros1.dialogue.alexa import VerificationError
from ingress_ros1.dialogue.alexa_endpoint import AlexaEndpoint, BridgeSettings, ReplyBox
from ingress_ros1.dialogue.alexa_server import BridgeServer
from ingress_ros1.dialogue.alexa_verify import RequestVerifier, VerifierSettings, check_cert_url

APP = "amzn1.ask.skill.test-0001"
URL = "https://s3.amazonaws.com/echo.api/{}.pem"
NOW = dt.datetime.utcnow()


def _key():
    return rsa.generate_private_key(public_exponent=65537, key_size=2048)


def _cert(name, key, issuer_name, issuer_key, ca=False, san=None, days=(-1, 30)):
    b = (x509.CertificateBuilder().subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, name)]))
         .issuer_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, issuer_name)]))
         .public_key(key.public_key()).serial_number(x509.random_serial_number())
         .not_valid_before(NOW + dt.timedelta(days=days[0])).not_valid_after(NOW + dt.timedelta(days=days[1]))
         .add_extension(x509.BasicConstraints(ca=ca, path_length=None), critical=True))
    if san:
        b = b.add_extension(x509.SubjectAlternativeName([x509.DNSName(s) for s in san]), critical=False)
    return b.sign(issuer_key, hashes.SHA256())


def _pem(*certs):
    return b"".join(c.public_bytes(serialization.Encoding.PEM) for c in certs)


class Pki:
    """Root -> intermediate -> signing certificates (good, expired, wrong SAN) and a rogue root's signer."""

    def __init__(self):
        self.root_key, self.mid_key, self.key, rogue_key = _key(), _key(), _key(), _key()
        self.root = _cert("Test Root", self.root_key, "Test Root", self.root_key, ca=True, days=(-10, 3650))
        mid = _cert("Test Intermediate", self.mid_key, "Test Root", self.root_key, ca=True, days=(-10, 365))
        leaf = lambda san=("echo-api.amazon.com",), days=(-1, 30): _cert(
            "echo-api.amazon.com", self.key, "Test Intermediate", self.mid_key, san=san, days=days)
        rogue_root = _cert("Rogue", rogue_key, "Rogue", rogue_key, ca=True)
        self.files = {
            "/echo.api/good.pem": _pem(leaf(), mid),
            "/echo.api/expired.pem": _pem(leaf(days=(-60, -1)), mid),
            "/echo.api/wrong-san.pem": _pem(leaf(san=("www.example.com",)), mid),
            "/echo.api/rogue.pem": _pem(_cert("echo-api.amazon.com", self.key, "Rogue", rogue_key,
                                              san=("echo-api.amazon.com",)), rogue_root),
        }


@pytest.fixture(scope="module")
def pki():
    return Pki()


@pytest.fixture(scope="module")
def cert_server(pki):
    """A local HTTP server holding the certificate files at their /echo.api/ paths."""
    class H(BaseHTTPRequestHandler):
        def do_GET(self):
            data = pki.files.get(self.path)
            self.send_response(200 if data else 404)
            self.end_headers()
            self.wfile.write(data or b"")

        def log_message(self, *a):
            pass

    srv = ThreadingHTTPServer(("127.0.0.1", 0), H)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{srv.server_address[1]}"
    srv.shutdown()


class Bridge:
    """The real BridgeServer on a free port; the 'robot' answers each published line after `delay` seconds."""

    def __init__(self, pki, cert_base, reply="Do you mean the red cup on the left?", delay=0.05, verify=True,
                 **cfg):
        self.published = []
        self.replies = ReplyBox()

        def publish(text):
            self.published.append(text)
            if reply:
                threading.Timer(delay, self.replies.push, args=(reply,)).start()

        fetch = lambda url: urlopen(cert_base + urlparse(url).path, timeout=2).read()
        verifier = RequestVerifier(VerifierSettings.shipped(application_ids=[APP]), fetch=fetch, roots=[pki.root]) \
            if verify else None
        self.cfg = BridgeSettings(port=0, reply_timeout_s=cfg.pop("reply_timeout_s", 2.0), settle_s=0.1,
                                  intents={"CommandIntent": "", "CorrectionIntent": "no,"}, **cfg)
        self.server = BridgeServer(self.cfg, AlexaEndpoint(self.cfg, verifier, publish, self.replies)).start()

    def post(self, body: bytes, headers: dict):
        c = http.client.HTTPConnection("127.0.0.1", self.server.server_address[1], timeout=10)
        try:
            c.request("POST", "/alexa", body=body, headers=headers)
            r = c.getresponse()
            data = r.read()
        finally:
            c.close()
        return r.status, (json.loads(data) if data else None)


@pytest.fixture
def bridge(pki, cert_server):
    b = Bridge(pki, cert_server)
    yield b
    b.server.stop()


def envelope(text="pick up the red cup", app=APP, ts=None, intent="CommandIntent"):
    ts = ts if ts is not None else dt.datetime.utcnow()
    return json.dumps({
        "version": "1.0",
        "session": {"new": True, "sessionId": "s1", "application": {"applicationId": app}},
        "context": {"System": {"application": {"applicationId": app}}},
        "request": {"type": "IntentRequest", "requestId": "r1", "timestamp": ts.strftime("%Y-%m-%dT%H:%M:%SZ"),
                    "intent": {"name": intent, "slots": {"utterance": {"name": "utterance", "value": text}}}},
    }).encode()


def signed(pki, body, cert="good", sha1=True, sha256=True, key=None):
    key = key or pki.key
    h = {"Content-Type": "application/json", "SignatureCertChainUrl": URL.format(cert)}
    if sha256:
        h["Signature-256"] = base64.b64encode(key.sign(body, padding.PKCS1v15(), hashes.SHA256())).decode()
    if sha1:
        h["Signature"] = base64.b64encode(key.sign(body, padding.PKCS1v15(), hashes.SHA1())).decode()
    return h


def test_signed_request_is_published_and_answered(pki, bridge):
    body = envelope()
    status, reply = bridge.post(body, signed(pki, body))
    assert status == 200, reply
    assert bridge.published == ["pick up the red cup"]
    assert reply["response"]["outputSpeech"] == {"type": "PlainText", "text": "Do you mean the red cup on the left?"}
    assert reply["response"]["shouldEndSession"] is False  # a question is pending
    assert reply["response"]["reprompt"]["outputSpeech"]["text"]


@pytest.mark.parametrize("sha1, sha256", [(True, False), (False, True)])
def test_either_signature_header_alone_is_enough(pki, bridge, sha1, sha256):
    body = envelope("no the blue one", intent="CorrectionIntent")
    status, _ = bridge.post(body, signed(pki, body, sha1=sha1, sha256=sha256))
    assert status == 200 and bridge.published == ["no, no the blue one"]


def _bad_signature(pki, body):
    h = signed(pki, body)
    h["Signature-256"] = signed(pki, body + b" ")["Signature-256"]
    return h


@pytest.mark.parametrize("case", ["cert_url_http", "cert_url_host", "cert_url_path", "cert_url_port", "expired",
                                  "wrong_san", "untrusted_root", "bad_signature", "signed_by_other_key",
                                  "no_signature", "stale_timestamp", "future_timestamp", "wrong_app"])
def test_bad_requests_get_an_http_error_and_nothing_is_published(pki, bridge, case):
    body = envelope()
    h = signed(pki, body)
    if case.startswith("cert_url"):
        h["SignatureCertChainUrl"] = {"cert_url_http": "http://s3.amazonaws.com/echo.api/good.pem",
                                      "cert_url_host": "https://s3.amazonaws.com.evil.com/echo.api/good.pem",
                                      "cert_url_path": "https://s3.amazonaws.com/echo.api/../evil/good.pem",
                                      "cert_url_port": "https://s3.amazonaws.com:8443/echo.api/good.pem"}[case]
    elif case in ("expired", "wrong_san", "untrusted_root"):
        h = signed(pki, body, cert={"expired": "expired", "wrong_san": "wrong-san", "untrusted_root": "rogue"}[case])
    elif case == "bad_signature":
        h = _bad_signature(pki, body)
    elif case == "signed_by_other_key":
        h = signed(pki, body, key=pki.mid_key)
    elif case == "no_signature":
        h = signed(pki, body, sha1=False, sha256=False)
    elif case in ("stale_timestamp", "future_timestamp"):
        # The envelope writes whole seconds, so 151 s ahead could arrive as 150.x s: keep well clear of the 150 s limit.
        off = dt.timedelta(seconds=160)
        body = envelope(ts=dt.datetime.utcnow() + (-off if case == "stale_timestamp" else off))
        h = signed(pki, body)
    elif case == "wrong_app":
        body = envelope(app="amzn1.ask.skill.someone-else")
        h = signed(pki, body)
    status, reply = bridge.post(body, h)
    assert status == 400, (case, reply)
    assert reply["error"]
    assert bridge.published == []


def test_one_megabyte_body_is_refused_unread(pki, bridge):
    body = b'{"request": {"type": "IntentRequest"}, "pad": "' + b"x" * (1 << 20) + b'"}'
    status, _ = bridge.post(body, signed(pki, body))
    assert status == 413 and bridge.published == []


@pytest.mark.parametrize("body", [b"{not json", b"[1, 2]", b'{"version": "1.0"}', b"\xff\xfe"])
def test_malformed_json_even_if_signed_is_refused(pki, bridge, body):
    status, _ = bridge.post(body, signed(pki, body))
    assert status == 400 and bridge.published == []


def test_within_tolerance_is_accepted(pki, bridge):
    body = envelope(ts=dt.datetime.utcnow() - dt.timedelta(seconds=140))
    assert bridge.post(body, signed(pki, body))[0] == 200


def test_cert_url_rules():
    for ok in ("https://s3.amazonaws.com/echo.api/echo-api-cert.pem",
               "https://s3.amazonaws.com:443/echo.api/echo-api-cert.pem",
               "https://s3.amazonaws.com/echo.api/../echo.api/echo-api-cert.pem",
               "HTTPS://S3.AMAZONAWS.COM/echo.api/echo-api-cert.pem"):
        check_cert_url(ok)
    for bad in ("https://s3.amazonaws.com/EcHo.aPi/echo-api-cert.pem", "https://notamazon.com/echo.api/x.pem",
                "https://s3.amazonaws.com:563/echo.api/x.pem", "ftp://s3.amazonaws.com/echo.api/x.pem", "", "junk"):
        with pytest.raises(VerificationError):
            check_cert_url(bad)


def test_slow_robot_gets_one_moment_then_the_answer_next_turn(pki, cert_server):
    b = Bridge(pki, cert_server, reply=phrases.have_where("the red cup"), delay=1.0, reply_timeout_s=0.3)
    try:
        body = envelope()
        status, reply = b.post(body, signed(pki, body))
        assert status == 200 and reply["response"]["outputSpeech"]["text"] == "One moment."
        assert reply["response"]["shouldEndSession"] is False
        time.sleep(1.0)
        body = envelope("put it on the plate")
        status, reply = b.post(body, signed(pki, body))
        text = reply["response"]["outputSpeech"]["text"]
        assert text.startswith(phrases.have_where("the red cup")), text
        assert b.published == ["pick up the red cup", "put it on the plate"]
    finally:
        b.server.stop()


def test_stop_ends_the_session_and_launch_and_session_end_publish_nothing(pki, cert_server):
    b = Bridge(pki, cert_server, reply=phrases.STOPPED)
    try:
        body = envelope(intent="AMAZON.StopIntent")
        status, reply = b.post(body, signed(pki, body))
        assert status == 200 and b.published == ["stop"] and reply["response"]["shouldEndSession"] is True
        for kind in ("LaunchRequest", "SessionEndedRequest"):
            env = json.loads(envelope())
            env["request"] = {"type": kind, "requestId": "r2", "timestamp": env["request"]["timestamp"]}
            body = json.dumps(env).encode()
            assert b.post(body, signed(pki, body))[0] == 200
        assert b.published == ["stop"]
    finally:
        b.server.stop()


def test_development_mode_skips_verification_only_when_asked(pki, cert_server):
    b = Bridge(pki, cert_server, verify=False)
    try:
        assert b.post(envelope(app="anything"), {})[0] == 200
        assert b.post(b"{broken", {})[0] == 400
        assert b.published == ["pick up the red cup"]
    finally:
        b.server.stop()


def test_https_with_a_certificate_and_key_and_loopback_by_default(pki, cert_server, tmp_path):
    from ingress_ros1 import config
    import ssl
    assert BridgeSettings().host == "127.0.0.1" and config.load("dialogue")["bridge"]["host"] == "127.0.0.1"
    assert config.load("dialogue")["bridge"]["insecure_no_verify"] is False
    key = _key()
    cert = (x509.CertificateBuilder().subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "localhost")]))
            .issuer_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "localhost")]))
            .public_key(key.public_key()).serial_number(1).not_valid_before(NOW - dt.timedelta(days=1))
            .not_valid_after(NOW + dt.timedelta(days=1))
            .add_extension(x509.SubjectAlternativeName([x509.IPAddress(__import__("ipaddress").ip_address("127.0.0.1"))]),
                           critical=False).sign(key, hashes.SHA256()))
    (tmp_path / "c.pem").write_bytes(_pem(cert))
    (tmp_path / "k.pem").write_bytes(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                                       serialization.NoEncryption()))
    b = Bridge(pki, cert_server, certfile=str(tmp_path / "c.pem"), keyfile=str(tmp_path / "k.pem"))
    try:
        assert b.server.url.startswith("https://127.0.0.1:")
        ctx = ssl.create_default_context(cafile=str(tmp_path / "c.pem"))
        c = http.client.HTTPSConnection("127.0.0.1", b.server.server_address[1], context=ctx, timeout=10)
        body = envelope()
        c.request("POST", "/alexa", body=body, headers=signed(pki, body))
        r = c.getresponse()
        assert r.status == 200 and json.loads(r.read())["response"]["outputSpeech"]["text"].startswith("Do you mean")
        c.close()
        assert b.published == ["pick up the red cup"]
    finally:
        b.server.stop()
