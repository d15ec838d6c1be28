"""The Echo bridge attacked over real HTTP(S): a burst of 200 concurrent requests, slow or short requests, other
methods, signed-but-malformed bodies and a flood of certificate URLs. Every request gets a status line in time and
nothing bad is published."""
import base64
import datetime as dt
import http.client
import ipaddress
import json
import socket
import ssl
import time
from concurrent.futures import ThreadPoolExecutor

import pytest
from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import padding
from cryptography.x509.oid import NameOID

from ingress_ros1.dialogue.alexa import json_depth
from ingress_ros1.dialogue.alexa_verify import RequestVerifier, VerifierSettings, normalise_cert_url
from test_alexa_bridge import APP, NOW, URL, Bridge, Pki, _key, _pem, cert_server, envelope, pki, signed  # noqa: F401


def raw(port, data: bytes, wait: float = 10.0, tls=None):
    """Sends `data` on a fresh connection and returns (status line, seconds until it came)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=wait)
    if tls is not None:
        s = tls.wrap_socket(s, server_hostname="127.0.0.1")
    t0 = time.monotonic()
    try:
        if data:
            s.sendall(data)
        got = s.recv(4096)
    finally:
        s.close()
    return got.split(b"\r\n", 1)[0].decode(), time.monotonic() - t0


@pytest.fixture
def bridge(pki, cert_server):
    b = Bridge(pki, cert_server, header_timeout_s=1.0, body_timeout_s=1.0)
    yield b
    b.server.stop()


def _sign_body(pki, body):
    return signed(pki, body)


def test_a_burst_of_200_concurrent_signed_requests_is_answered_within_8_s(pki, bridge):
    bodies = [envelope(f"pick up the cup {i}") for i in range(200)]
    heads = [signed(pki, b) for b in bodies]

    def one(i):
        t0 = time.monotonic()
        status, _ = bridge.post(bodies[i], heads[i])
        return status, time.monotonic() - t0

    t0 = time.monotonic()
    with ThreadPoolExecutor(200) as ex:
        out = list(ex.map(one, range(200)))
    wall = time.monotonic() - t0
    print(f"burst of 200: all answered in {wall:.2f} s, slowest {max(t for _, t in out):.2f} s")
    assert [s for s, _ in out] == [200] * 200
    assert max(t for _, t in out) < 8.0 and wall < 8.0, wall
    assert len(bridge.published) == 200


@pytest.mark.parametrize("data, status", [
    (b"", "408"),                                                              # connects, says nothing
    (b"POST /alexa HTTP/1.1\r\nHost: x\r\n", "408"),                           # headers never end
    (b"POST /alexa HTTP/1.1\r\nContent-Length: 500\r\n\r\n{\"version\"", "408"),  # body shorter than announced
])
def test_slow_or_short_requests_get_408_after_their_timeout(bridge, data, status):
    line, took = raw(bridge.server.server_address[1], data)
    assert line.split(" ")[1] == status, line
    assert 0.9 < took < 2.0


def test_headers_sent_one_byte_at_a_time_cannot_hold_a_worker(bridge):
    s = socket.create_connection(("127.0.0.1", bridge.server.server_address[1]), timeout=10)
    t0 = time.monotonic()
    try:
        for ch in b"POST /alexa HTTP/1.1\r\nX-Slow: " + b"a" * 100:
            try:
                s.send(bytes([ch]))
            except OSError:
                break
            time.sleep(0.1)
            if time.monotonic() - t0 > 3:
                break
        s.settimeout(3)
        got = s.recv(4096)
    finally:
        s.close()
    assert got.startswith(b"HTTP/1.1 408") and time.monotonic() - t0 < 2.5


def test_a_body_cut_short_by_the_client_gets_400(bridge):
    s = socket.create_connection(("127.0.0.1", bridge.server.server_address[1]), timeout=5)
    try:
        s.sendall(b"POST /alexa HTTP/1.1\r\nContent-Length: 500\r\n\r\n{}")
        s.shutdown(socket.SHUT_WR)
        got = s.recv(4096)
    finally:
        s.close()
    assert got.startswith(b"HTTP/1.1 400")


@pytest.mark.parametrize("method", ["PUT", "OPTIONS", "DELETE", "PATCH", "GET", "BREW"])
def test_other_methods_get_405(bridge, method):
    c = http.client.HTTPConnection("127.0.0.1", bridge.server.server_address[1], timeout=5)
    c.request(method, "/alexa", body=b"{}" if method in ("PUT", "PATCH") else None)
    r = c.getresponse()
    assert r.status == 405 and r.getheader("Allow") == "POST"
    c.close()
    assert bridge.published == []


def test_oversized_and_chunked_bodies_are_refused_in_time(bridge):
    line, took = raw(bridge.server.server_address[1],
                     b"POST /alexa HTTP/1.1\r\nContent-Length: 100000000\r\n\r\n" + b"x" * 1000)
    assert line.startswith("HTTP/1.1 413") and took < 2.0
    line, took = raw(bridge.server.server_address[1],
                     b"POST /alexa HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n")
    assert line.startswith("HTTP/1.1 411") and took < 2.0



@pytest.mark.parametrize("length", ["{n}\r\nContent-Length: {n}", "+{n}", " {n}_0", "0x{n}"])
def test_a_length_that_is_not_one_plain_decimal_gets_400(pki, bridge, length):
    body = envelope()  # validly signed: only its framing is wrong (int() read '+N', 'N_0', a repeated header)
    n = len(body) if "_" not in length else len(body) // 10
    head = "".join(f"{k}: {v}\r\n" for k, v in signed(pki, body).items() if k.lower() != "content-length")
    data = (f"POST /alexa HTTP/1.1\r\n{head}Content-Length: {length.format(n=n)}\r\n\r\n").encode() + body
    line, took = raw(bridge.server.server_address[1], data)
    assert line.startswith("HTTP/1.1 400") and took < 2.0, line
    assert bridge.published == []

def _env(**request):
    base = json.loads(envelope())
    base["request"].update(request)
    return base


def _signed_raw(pki, text: str):
    body = text.encode()
    return body, signed(pki, body)


DEEP = '{"request": ' + "[" * 30000 + "]" * 30000 + "}"


@pytest.mark.parametrize("case", ["deep", "intent_string", "intent_list", "slots_list", "slot_value_number",
                                  "slot_string", "timestamp_nan", "timestamp_inf", "timestamp_huge", "timestamp_bool",
                                  "timestamp_object", "type_number", "request_string", "not_utf8", "top_list",
                                  "intent_name_number"])
def test_signed_but_malformed_bodies_get_400_and_nothing_is_published(pki, bridge, case):
    ts = dt.datetime.utcnow().strftime("%Y-%m-%dT%H:%M:%SZ")
    text = {
        "deep": DEEP,
        "intent_string": json.dumps(_env(intent="CommandIntent")),
        "intent_list": json.dumps(_env(intent=["CommandIntent"])),
        "slots_list": json.dumps(_env(intent={"name": "CommandIntent", "slots": ["utterance"]})),
        "slot_value_number": json.dumps(_env(intent={"name": "CommandIntent", "slots": {"utterance": {"value": 7}}})),
        "slot_string": json.dumps(_env(intent={"name": "CommandIntent", "slots": {"utterance": "pick up"}})),
        "timestamp_nan": json.dumps(_env(timestamp=float("nan"))),  # json.dumps writes the NaN literal
        "timestamp_inf": json.dumps(_env()).replace(f'"{ts}"', "1e400"),
        "timestamp_huge": json.dumps(_env(timestamp=10 ** 400)),
        "timestamp_bool": json.dumps(_env(timestamp=True)),
        "timestamp_object": json.dumps(_env(timestamp={"t": 1})),
        "type_number": json.dumps(_env(type=5)),
        "request_string": json.dumps({"version": "1.0", "request": "IntentRequest"}),
        "not_utf8": None,
        "top_list": "[]",
        "intent_name_number": json.dumps(_env(intent={"name": 3})),
    }[case]
    if case == "not_utf8":
        body = b"\xff\xfe" + envelope()
        h = signed(pki, body)
    else:
        body, h = _signed_raw(pki, text)
    t0 = time.monotonic()
    status, reply = bridge.post(body, h)
    assert status == 400, (case, reply)
    assert reply["error"] and time.monotonic() - t0 < 2.0
    assert bridge.published == []


def test_the_depth_scan_does_not_recurse_and_ignores_brackets_in_strings():
    assert json_depth("[" * 30000) == 33
    assert json_depth('{"a": "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["}') == 1
    assert json_depth('{"a": "\\"[[["}') == 1


def test_the_certificate_cache_is_keyed_by_the_normalised_url_and_bounded(pki, cert_server):
    from urllib.parse import urlparse
    from urllib.request import urlopen
    fetched = []

    def fetch(url):
        fetched.append(url)
        return urlopen(cert_server + urlparse(url).path, timeout=2).read()

    v = RequestVerifier(VerifierSettings.shipped(application_ids=[APP], cert_cache_entries=8), fetch=fetch,
                        roots=[pki.root])
    body = envelope()
    for url in ("https://s3.amazonaws.com/echo.api/good.pem", "https://S3.AMAZONAWS.COM/echo.api/good.pem",
                "https://s3.amazonaws.com:443/echo.api/good.pem", "https://s3.amazonaws.com/echo.api/./good.pem",
                "HTTPS://s3.amazonaws.com/echo.api/../echo.api/good.pem"):
        h = signed(pki, body)
        h["SignatureCertChainUrl"] = url
        assert v.verify(h, body)["request"]["type"] == "IntentRequest"
    assert fetched == ["https://s3.amazonaws.com/echo.api/good.pem"]
    for i in range(1000):  # valid-looking URLs that all fail: the cache never holds more than its bound
        h = signed(pki, body)
        h["SignatureCertChainUrl"] = f"https://s3.amazonaws.com/echo.api/x{i}.pem"
        with pytest.raises(Exception):
            v.verify(h, body)
        assert v.cached_chains <= 8
    assert normalise_cert_url("https://s3.amazonaws.com:443/echo.api/a/../b.pem") == "https://s3.amazonaws.com/echo.api/b.pem"


def test_a_full_pool_answers_503_at_once(pki, cert_server):
    b = Bridge(pki, cert_server, header_timeout_s=3.0, max_workers=2, max_queued=0)
    held = [socket.create_connection(("127.0.0.1", b.server.server_address[1])) for _ in range(2)]
    try:
        time.sleep(0.3)
        line, took = raw(b.server.server_address[1], b"POST /alexa HTTP/1.1\r\nContent-Length: 2\r\n\r\n{}")
        assert line.startswith("HTTP/1.1 503") and took < 1.0
    finally:
        for s in held:
            s.close()
        b.server.stop()


def test_https_handshakes_happen_in_workers_so_a_stalled_client_blocks_no_one(pki, cert_server, tmp_path):
    key = _key()
    cert = (x509.CertificateBuilder().subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "localhost")]))
            .issuer_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "localhost")]))
            .public_key(key.public_key()).serial_number(2).not_valid_before(NOW - dt.timedelta(days=1))
            .not_valid_after(NOW + dt.timedelta(days=1))
            .add_extension(x509.SubjectAlternativeName([x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]),
                           critical=False).sign(key, hashes.SHA256()))
    (tmp_path / "c.pem").write_bytes(_pem(cert))
    (tmp_path / "k.pem").write_bytes(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                                       serialization.NoEncryption()))
    b = Bridge(pki, cert_server, certfile=str(tmp_path / "c.pem"), keyfile=str(tmp_path / "k.pem"),
               header_timeout_s=1.0, body_timeout_s=1.0)
    port = b.server.server_address[1]
    stalled = [socket.create_connection(("127.0.0.1", port)) for _ in range(5)]  # TCP only, no TLS hello
    try:
        ctx = ssl.create_default_context(cafile=str(tmp_path / "c.pem"))
        t0 = time.monotonic()
        c = http.client.HTTPSConnection("127.0.0.1", port, context=ctx, timeout=5)
        body = envelope()
        c.request("POST", "/alexa", body=body, headers=signed(pki, body))
        assert c.getresponse().status == 200 and time.monotonic() - t0 < 1.0
        c.close()
        bad = signed(pki, body)
        bad["Signature-256"] = base64.b64encode(pki.key.sign(body + b" ", padding.PKCS1v15(), hashes.SHA256())).decode()
        line, took = raw(port, b"POST /alexa HTTP/1.1\r\nContent-Length: %d\r\n" % len(body)
                         + b"".join(f"{k}: {v}\r\n".encode() for k, v in bad.items()) + b"\r\n" + body, tls=ctx)
        assert line.startswith("HTTP/1.1 400") and took < 2.0
        line, took = raw(port, b"POST /alexa HTTP/1.1\r\nContent-Length: 50\r\n\r\n{", tls=ctx)
        assert line.startswith("HTTP/1.1 408") and took < 2.0
        assert b.published == ["pick up the red cup"]
    finally:
        for s in stalled:
            s.close()
        b.server.stop()
